# Thesis 4.1, Figs. 4.1-4.7: steady walking on flat ground, 10 s from the thesis's start-up.
#   build/taga run params/thesis/steady.yaml --out runs/steady
#   make stick RUN=runs/steady EVERY=0.09        (Figs. 4.1-4.2: traced every 0.09 s)
run:
  source: {duration: "thesis 4.1 (10 s runs)", trace_every: "choice: fine enough for one stride of Figs. 4.4-4.7"}
  duration: 10.0
  trace_every: 0.005
