# Free coefficients of the 1995 walker and how `make calibrate` searches them (CMA-ES).
#
# Each parameter is one searched number that sets every path it lists (times the path's
# factor, so that mirror-image rows share one value): left and right share their
# coefficients. Bounds are in the parameter's units; `log: true` searches on a log scale;
# `start` is where the search starts when it is not the model's value.
# Paths with list indices (feedback.18.gain, impedance.1.k) refer to the rows of
# params/archive/models/taga1995-uncalibrated.yaml in the order they are written there.
#
# The objective (pipeline/taga/calibration/objective.py, pipeline/README.md "Calibration") is the mean over the
# conditions of the weighted terms; a fall dominates every other term.

source: "choice: the first calibration's set-up"
model: ../models/taga1995-uncalibrated.yaml
seed: 1
population: 24

# The search runs in stages; each stage starts from the best candidate of the one before.
# A condition sets or scales values of the candidate (`set`, `scale`) and may add scenario
# files (`files`, relative to this file); the objective is the mean over the conditions.
# The first stages are a curriculum built on the thesis's own start-up aid (3.7.2): the force
# that keeps the stance foot on the ground is left on for the whole run, then for 5 s, and
# from the third stage on it stops at 1.3 s as in the thesis (and in the model file).
stages:
  - name: assisted         # walk with the stance foot held down all along (10 s)
    duration: 10.0
    generations: 100
    sigma0: 0.3
    conditions:
      - {name: held, set: {corrections.stance_hold.until: 1000.0}}
  - name: held-5s          # the hold stops at 5 s
    duration: 12.0
    generations: 80
    sigma0: 0.15
    conditions:
      - {name: held-5s, set: {corrections.stance_hold.until: 5.0}}
  - name: robust           # the thesis's 1.3 s hold, the perturbations it must survive, human joints
    duration: 14.0
    generations: 60
    sigma0: 0.12
    objective:
      weights: {survival: 1.0, stalled: 1.0, speed: 20.0, period: 20.0, states: 2.0, upright: 10.0,
                joints: 10.0, torque: 1.0, flight: 500.0}
      # human sagittal walking (Winter 2009): the bands each joint's minimum and maximum fall in
      joint_extremes:
        r_hip: {min: [-0.65, -0.25], max: [0.05, 0.35]}
        l_hip: {min: [-0.65, -0.25], max: [0.05, 0.35]}
        r_knee: {min: [-1.3, -0.7], max: [-0.25, 0.05]}
        l_knee: {min: [-1.3, -0.7], max: [-0.25, 0.05]}
        r_ankle: {min: [0.35, 0.6], max: [0.75, 1.1]}
        l_ankle: {min: [0.35, 0.6], max: [0.75, 1.1]}
    conditions:
      - {name: nominal}
      - {name: u0-5%-dt0.16ms, scale: {neurons.u0: 0.95}, set: {numerics.dt: 1.6e-4}}
      - {name: u0+5%-dt0.10ms, scale: {neurons.u0: 1.05}, set: {numerics.dt: 1.0e-4}}
      - {name: push-forward, files: [../scenarios/push-forward.yaml]}
  - name: loaded           # each perturbation it must survive, at one of the time steps or u0s it names
    duration: 20.0
    generations: 25
    sigma0: 0.08
    objective:
      weights: {survival: 1.0, stalled: 1.0, speed: 20.0, period: 20.0, states: 2.0, upright: 10.0,
                joints: 10.0, torque: 1.0, flight: 500.0}
      joint_extremes:
        r_hip: {min: [-0.65, -0.25], max: [0.05, 0.35]}
        l_hip: {min: [-0.65, -0.25], max: [0.05, 0.35]}
        r_knee: {min: [-1.3, -0.7], max: [-0.25, 0.05]}
        l_knee: {min: [-1.3, -0.7], max: [-0.25, 0.05]}
        r_ankle: {min: [0.35, 0.6], max: [0.75, 1.1]}
        l_ankle: {min: [0.35, 0.6], max: [0.75, 1.1]}
    conditions:
      - {name: dt0.16ms-push-forward, set: {numerics.dt: 1.6e-4}, files: [../scenarios/push-forward.yaml]}
      - {name: dt0.10ms-push-backward, set: {numerics.dt: 1.0e-4}, files: [../scenarios/push-backward.yaml]}
      - {name: u0-5%-added-weight, scale: {neurons.u0: 0.95}, files: [../scenarios/added-weight.yaml]}
      - {name: u0+5%, scale: {neurons.u0: 1.05}}

objective:
  speed: [1.0, 1.6]       # m/s, inside the 0.9-1.8 the calibration must reach
  period: [0.9, 1.3]      # s, inside 0.8-1.4
  joint_ranges:           # rad, the model's joint angles in human walking (thesis Fig. 4.6, Winter)
    r_hip: [-0.7, 0.4]
    l_hip: [-0.7, 0.4]
    r_knee: [-1.3, 0.05]
    l_knee: [-1.3, 0.05]
    r_ankle: [0.3, 1.15]
    l_ankle: [0.3, 1.15]
    abdomen: [-0.3, 0.3]
  weights: {survival: 1.0, stalled: 1.0, speed: 20.0, period: 20.0, states: 1.0, upright: 10.0,
            joints: 5.0, torque: 1.0, flight: 500.0}

parameters:
  - {name: u0, path: neurons.u0, lower: 2.0, upper: 10.0}
  - {name: hip_flexor_gain, paths: [muscles.m03_r_hip_flexor.terms.0.gain, muscles.m05_l_hip_flexor.terms.0.gain], lower: 2.0, upper: 300.0, log: true}
  - {name: hip_extensor_gain, paths: [muscles.m04_r_hip_extensor.terms.0.gain, muscles.m06_l_hip_extensor.terms.0.gain], lower: 5.0, upper: 400.0, log: true}
  - {name: knee_flexor_gain, paths: [muscles.m07_r_knee_flexor.terms.0.gain, muscles.m09_l_knee_flexor.terms.0.gain], lower: 1.0, upper: 200.0, log: true}
  - {name: knee_extensor_gain, paths: [muscles.m08_r_knee_extensor.terms.0.gain, muscles.m10_l_knee_extensor.terms.0.gain], lower: 1.0, upper: 200.0, log: true}
  - {name: ankle_flexor_gain, paths: [muscles.m11_r_ankle_flexor.terms.0.gain, muscles.m13_l_ankle_flexor.terms.0.gain], lower: 1.0, upper: 300.0, log: true}
  - {name: ankle_extensor_gain, paths: [muscles.m12_r_ankle_extensor.terms.0.gain, muscles.m14_l_ankle_extensor.terms.0.gain], lower: 1.0, upper: 300.0, log: true, start: 20.0}
  - {name: abdomen_flexor_gain, path: muscles.m01_rectus_abdominis.terms.0.gain, lower: 1.0, upper: 300.0, log: true}
  - {name: abdomen_extensor_gain, path: muscles.m02_erector_spinae.terms.0.gain, lower: 1.0, upper: 300.0, log: true}
  - {name: trunk_k, path: impedance.0.k, lower: 20.0, upper: 5000.0, log: true, start: 1000.0}
  - {name: trunk_b, path: impedance.0.b, lower: 2.0, upper: 500.0, log: true, start: 100.0}
  - {name: stance_hip_k, paths: [impedance.1.k, impedance.2.k], lower: 10.0, upper: 5000.0, log: true, start: 1000.0}
  - {name: stance_hip_b, paths: [impedance.1.b, impedance.2.b], lower: 1.0, upper: 500.0, log: true, start: 100.0}
  - {name: stance_knee_k, paths: [impedance.3.k, impedance.4.k], lower: 1.0, upper: 2000.0, log: true}
  - {name: stance_knee_set, paths: [impedance.3.set, impedance.4.set], lower: -0.6, upper: 0.0}
  - {name: stance_ankle_k, paths: [impedance.5.k, impedance.6.k], lower: 1.0, upper: 2000.0, log: true}
  - {name: swing_knee_b, paths: [impedance.7.b, impedance.8.b], lower: 0.5, upper: 100.0, log: true}
  - {name: phi_gain, paths: [feedback.18.gain, {path: feedback.19.gain, factor: -1}, feedback.20.gain, {path: feedback.21.gain, factor: -1}], lower: -3.0, upper: 3.0}
  - {name: dphi_gain, paths: [feedback.22.gain, feedback.23.gain], lower: -3.0, upper: 3.0}
  - {name: trunk_reflex_gain, paths: [{path: feedback.0.gain, factor: -1}, feedback.1.gain], lower: 0.0, upper: 10.0}
  - {name: swing_knee_coupling, paths: [neurons.wk.sg2.entries.0.2, neurons.wk.sg3.entries.0.2, neurons.wk.sg5.entries.0.2, neurons.wk.sg6.entries.0.2], lower: -3.0, upper: 3.0}
  - {name: hip_to_abdomen, paths: [neurons.w0.entries.26.2, neurons.w0.entries.27.2], lower: -2.0, upper: 2.0}
  - {name: start_speed, path: initial.root.velocity.0, lower: 0.0, upper: 1.6}
  - {name: start_push, path: corrections.forces.0.force.0, lower: -1118.0, upper: 1118.0, start: 0.0}
  - {name: stance_hold, path: corrections.stance_hold.force.1, lower: -1000.0, upper: 0.0}
  - {name: swing_phi_gain, paths: [feedback.40.gain, feedback.42.gain], lower: -3.0, upper: 3.0}
  - {name: swing_dphi_gain, paths: [feedback.41.gain, feedback.43.gain], lower: -3.0, upper: 3.0}
  - name: time_scale       # every tau and tau' times one factor (the 1995 legs are shorter than 1991's)
    lower: 0.6
    upper: 1.6
    start: 1.0
    paths: [{path: neurons.tau.0, factor: 0.025}, {path: neurons.tau.1, factor: 0.025}, {path: neurons.tau.2, factor: 0.05},
            {path: neurons.tau.3, factor: 0.05}, {path: neurons.tau.4, factor: 0.05}, {path: neurons.tau.5, factor: 0.05},
            {path: neurons.tau.6, factor: 0.025}, {path: neurons.tau.7, factor: 0.025}, {path: neurons.tau.8, factor: 0.025},
            {path: neurons.tau.9, factor: 0.025}, {path: neurons.tau.10, factor: 0.025}, {path: neurons.tau.11, factor: 0.025},
            {path: neurons.tau.12, factor: 0.025}, {path: neurons.tau.13, factor: 0.025},
            {path: neurons.tau_prime.0, factor: 0.3}, {path: neurons.tau_prime.1, factor: 0.3}, {path: neurons.tau_prime.2, factor: 0.6},
            {path: neurons.tau_prime.3, factor: 0.6}, {path: neurons.tau_prime.4, factor: 0.6}, {path: neurons.tau_prime.5, factor: 0.6},
            {path: neurons.tau_prime.6, factor: 0.3}, {path: neurons.tau_prime.7, factor: 0.3}, {path: neurons.tau_prime.8, factor: 0.3},
            {path: neurons.tau_prime.9, factor: 0.3}, {path: neurons.tau_prime.10, factor: 0.3}, {path: neurons.tau_prime.11, factor: 0.3},
            {path: neurons.tau_prime.12, factor: 0.3}, {path: neurons.tau_prime.13, factor: 0.3}]

# After the search (the last stage, or `--until GEN`): the thesis gives the start-up force's
# magnitude, 1118 N on the left shank for 65 ms (3.7.1), but not its direction. The search
# above moves its forward component (start_push, up to 1118 N either way) as a smooth stand-in;
# this step puts the thesis's magnitude back and picks the direction, every 15 degrees, by the
# objective of the stage reached, replacing start_push in the shipped file.
finish:
  - name: start_push_direction
    vector: corrections.forces.0.force
    magnitude: 1118.0
    angles: {from: 0.0, to: 345.0, step: 15.0}
    replaces: [start_push]
