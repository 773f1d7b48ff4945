# Thesis 4.5, Fig. 4.19: states by eq. 4.4 and, from t = 2 s, the global angle and its velocity
# in the sensory input replaced by their mean per state (thesis 4.5's constants).
#   build/taga run params/thesis/no-global-angle.yaml
global_states:
  source: "thesis 4.5, eq. 4.4"
  definition: eq4.4
global_angle:
  source: {sensed: "thesis 4.5 (per-state constants)", per_state_from: "thesis 4.5 (from t = 2 s)"}
  sensed: per_state
  per_state_from: 2.0
run:
  source: "thesis 4.5 (Fig. 4.19: 10 s)"
  duration: 10.0
  trace_every: 0.01
