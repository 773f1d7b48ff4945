# After thesis 4.6 and 3.6.1, from the converged cycle (not the thesis's protocol, which is
# params/thesis/timestep.yaml: the same start with another time step): the walk saved on its
# limit cycle goes on at another time step. The step is the parameter; the pipeline's cycle state
# is the start (config `cycle`):
#   build/taga run params/scenarios/timestep-cycle.yaml --load-state results/cycle/cycle.state --set numerics.dt=0.0005
numerics:
  source: "thesis 4.6 (the time step varied; 0.13 ms here)"
  dt: 1.3e-4
run:
  source: {duration: "choice: the cycle state (20 s, pipeline config cycle.at) and outcome.measure.horizon (30 s) after it", trace_every: "choice"}
  duration: 50.0
  trace_every: 0.01
