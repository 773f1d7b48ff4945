# After thesis 4.5, Fig. 4.19, from the converged cycle (the thesis's protocol, from the start, is
# params/thesis/no-global-angle.yaml): the walk saved on its limit cycle goes on with the states of eq. 4.4 and
# the global angle and its velocity in the sensory input replaced by their mean per state (the
# model's global_angle.per_state constants), from the state's time.
#   build/taga run params/scenarios/no-global-angle-cycle.yaml --load-state results/cycle/cycle.state
global_states:
  source: "thesis 4.5, eq. 4.4"
  definition: eq4.4
global_angle:
  source: {sensed: "thesis 4.5 (per-state constants)", per_state_from: "choice: from the start of the run, so from the cycle state's time"}
  sensed: per_state
  per_state_from: 0.0
run:
  source: {duration: "choice: the cycle state (20 s, pipeline config cycle.at) and outcome.measure.horizon (30 s) after it", trace_every: "choice"}
  duration: 50.0
  trace_every: 0.01
