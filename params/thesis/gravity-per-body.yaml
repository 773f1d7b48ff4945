# Thesis 3.6.1, Fig. 3.6: gravity as a force m g on every body every step (the thesis's fix) instead of ODE's world
# gravity. The time step is the parameter; compare with gravity-world.yaml:
#   build/taga run params/thesis/gravity-per-body.yaml --set numerics.dt=0.001
world:
  source: {gravity: "thesis 3.6.1 (per-body forces)"}
  gravity: per_body
run:
  source: "choice: 10 s, as the steady run"
  duration: 10.0
  trace_every: 0.01
