# The human-gait search's third structure (the human gait card; params/HISTORY.md "Toward a human
# gait"): taga1995-human-2.yaml (a stiff-legged compass gait, 11 of 19 checks) with the knee
# muscles given, beside human-2's fixed gain (which also acts when no state holds, e.g. in the
# start-up), one term per phase of their leg, gated by the global states (terms 1-4: stance,
# pre-swing, early swing, late swing; for the right leg sg1-3, sg4, sg5, sg6, the left's mirrored),
# so that the search can switch the knee extensor off in pre-swing and early swing and drive the
# knee flexor there (thesis 2.5: the rhythmic force
# controller is a polynomial in the neuron outputs *for each state*; MODEL.md: which muscles act
# in which state is our reconstruction). The knee flexor gets a second term driven by the hip
# flexor neuron (a state-gated product term of the same polynomial), the coupling of hip and
# knee flexion in pre-swing that human walking shows (NORMS.md: the knee flexes 0 -> 35-40 deg
# from mid stance to toe off while the hip flexes). The start values reproduce human-2 exactly
# (the phase terms 0; terms 5-6 of the flexors: the hip flexor neuron in pre-swing and early swing); params/archive/calibration/taga1995-human-3.free.yaml
# searches them.
extends: taga1995-human-2.yaml

muscles:
  source:
    m07_r_knee_flexor: "choice: a per-state term (thesis 2.5) beside human-2's gain, and a hip-flexor-driven term in pre-swing and early swing (for the human gait card); start values: taga1995-human-2.yaml (calibrated), the new term 0"
    m08_r_knee_extensor: "choice: a per-state term (thesis 2.5; for the human gait card) beside human-2's gain; start values: taga1995-human-2.yaml (calibrated)"
    m09_l_knee_flexor: "choice: a per-state term (thesis 2.5) beside human-2's gain, and a hip-flexor-driven term in pre-swing and early swing (for the human gait card); start values: taga1995-human-2.yaml (calibrated), the new term 0"
    m10_l_knee_extensor: "choice: a per-state term (thesis 2.5; for the human gait card) beside human-2's gain; start values: taga1995-human-2.yaml (calibrated)"
  m07_r_knee_flexor:
    joints: {r_knee: -1}
    terms:
      - {neuron: rknee_f, gain: 0.5651040460243287}
      - {neuron: rknee_f, gain: 0.0, gate: {states: [1, 2, 3]}}
      - {neuron: rknee_f, gain: 0.0, gate: {states: [4]}}
      - {neuron: rknee_f, gain: 0.0, gate: {states: [5]}}
      - {neuron: rknee_f, gain: 0.0, gate: {states: [6]}}
      - {neuron: rhip_f, gain: 0.0, gate: {states: [4]}}
      - {neuron: rhip_f, gain: 0.0, gate: {states: [5]}}
  m08_r_knee_extensor:
    joints: {r_knee: 1}
    terms:
      - {neuron: rknee_e, gain: 299.5910986861107}
      - {neuron: rknee_e, gain: 0.0, gate: {states: [1, 2, 3]}}
      - {neuron: rknee_e, gain: 0.0, gate: {states: [4]}}
      - {neuron: rknee_e, gain: 0.0, gate: {states: [5]}}
      - {neuron: rknee_e, gain: 0.0, gate: {states: [6]}}
  m09_l_knee_flexor:
    joints: {l_knee: -1}
    terms:
      - {neuron: lknee_f, gain: 0.5651040460243287}
      - {neuron: lknee_f, gain: 0.0, gate: {states: [4, 5, 6]}}
      - {neuron: lknee_f, gain: 0.0, gate: {states: [1]}}
      - {neuron: lknee_f, gain: 0.0, gate: {states: [2]}}
      - {neuron: lknee_f, gain: 0.0, gate: {states: [3]}}
      - {neuron: lhip_f, gain: 0.0, gate: {states: [1]}}
      - {neuron: lhip_f, gain: 0.0, gate: {states: [2]}}
  m10_l_knee_extensor:
    joints: {l_knee: 1}
    terms:
      - {neuron: lknee_e, gain: 299.5910986861107}
      - {neuron: lknee_e, gain: 0.0, gate: {states: [4, 5, 6]}}
      - {neuron: lknee_e, gain: 0.0, gate: {states: [1]}}
      - {neuron: lknee_e, gain: 0.0, gate: {states: [2]}}
      - {neuron: lknee_e, gain: 0.0, gate: {states: [3]}}
