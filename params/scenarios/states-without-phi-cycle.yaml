# After thesis 4.5, Fig. 4.18, from the converged cycle (the thesis's protocol, from the start, is
# params/thesis/states-without-phi.yaml): the walk saved on its limit cycle goes on with the global states of
# eq. 4.4, by the feet alone; the sensory input still uses the measured global angle.
#   build/taga run params/scenarios/states-without-phi-cycle.yaml --load-state results/cycle/cycle.state
global_states:
  source: "thesis 4.5, eq. 4.4"
  definition: eq4.4
run:
  source: {duration: "choice: the cycle state (20 s, pipeline config cycle.at) and outcome.measure.horizon (30 s) after it", trace_every: "choice"}
  duration: 50.0
  trace_every: 0.01
