# Taga 1995 Part II (Biol. Cybern. 73:113-121, abstract): "the step cycle could be entrained by a
# rhythmic input to the neural oscillators". A layer for the 14-neuron 1995 walkers (Taga's
# neuron order, odd flexors: trunk, R hip, L hip, R knee, L knee, R ankle, L ankle) that adds
# neurons.rhythmic_input, off (amplitude 0): neuron i gets
#     u0 + w_i A sin(2 pi t / T + phase),   t the run's time,
# held over each physics step as the sensory input is (c/README.md, "The rhythmic input").
# Part II's figures and numbers are not in params/sources: which neurons Taga drove, and how,
# is not given, so the weights are a choice: the hip oscillators, the flexor and extensor of a
# hip in opposite sign and the left hip in antiphase to the right, so that one period of the drive
# is one stride and it pushes each hip toward flexion once a stride (the right's at phase 90 deg).
# A run switches it on by a scheduled `set` of amplitude, or where it goes on from a state:
#     build/taga run MODEL params/inputs/rhythmic-input.yaml --load-state CYCLE \
#         --set neurons.rhythmic_input.amplitude=0.5 --set neurons.rhythmic_input.period=1.1
# (pipeline/taga/sweeps/entrain.py measures the periods the step cycle locks to).
neurons:
  rhythmic_input:
    source:
      amplitude: "choice: 0, off; the entrainment measure sets it (units of u0)"
      period: "choice: 1.11 s, the report's walker's stride (README); the entrainment measure sets it"
      phase: "choice: 0 rad at t = 0"
      weights: "choice: the hip oscillators only: R hip flexor +1, extensor -1; L hip flexor -1, extensor +1 (left and right in antiphase); trunk, knees, ankles 0 (Taga 1995 Part II does not say which neurons)"
    amplitude: 0.0
    period: 1.11
    phase: 0.0
    weights: [0.0, 0.0, 1.0, -1.0, -1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
