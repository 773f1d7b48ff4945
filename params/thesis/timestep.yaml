# Thesis 4.6, Fig. 4.20: the same start with another time step. The step is the parameter:
#   build/taga run params/thesis/timestep.yaml --set numerics.dt=0.0002
numerics:
  source: "thesis 4.6 (the time step varied; 0.13 ms here)"
  dt: 1.3e-4
run:
  source: "thesis 4.6 (10 s, as Fig. 4.20's runs)"
  duration: 10.0
  trace_every: 0.01
