# Thesis 4.5, Fig. 4.18: global states defined by the feet alone (eq. 4.4), without the global
# angle; the sensory input still uses the measured global angle.
#   build/taga run params/thesis/states-without-phi.yaml
global_states:
  source: "thesis 4.5, eq. 4.4"
  definition: eq4.4
run:
  source: "thesis 4.5 (Fig. 4.18: steady walking, 10 s)"
  duration: 10.0
  trace_every: 0.01
