# Thesis 3.6.1, Fig. 3.6: gravity by ODE's world gravity (setGravity) instead of per-body
# forces. The time step is the parameter; compare with gravity-per-body.yaml:
#   build/taga run params/thesis/gravity-world.yaml --set numerics.dt=0.001
world:
  source: {gravity: "thesis 3.6.1 (dWorldSetGravity)"}
  gravity: world
run:
  source: "choice: 10 s, as the steady run"
  duration: 10.0
  trace_every: 0.01
