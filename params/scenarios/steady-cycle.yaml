# After thesis 3.3 and 4.1, from the converged cycle (the thesis's protocol, from the start, is
# params/thesis/steady.yaml): the walk saved on its limit cycle goes on unchanged, or with another integrator of
# the rhythm generator (the pipeline's integrator study: CVODE, Euler's sub-steps beside a CVODE
# shadow). The pipeline's cycle state is the start (config `cycle`):
#   build/taga run params/scenarios/steady-cycle.yaml --load-state results/cycle/cycle.state --set numerics.cpg_integrator=cvode
run:
  source: {duration: "choice: the cycle state (20 s, pipeline config cycle.at) and outcome.measure.horizon (30 s) after it", trace_every: "choice"}
  duration: 50.0
  trace_every: 0.01
