# Taga's 1991 walker as data: G. Taga, Y. Yamaguchi, H. Shimizu, "Self-organized control of
# bipedal locomotion by neural oscillators in unpredictable environment", Biol. Cybern. 65
# (1991) 147-159. Five links (a point-mass HAT at the hip, thighs, shanks), 12 neurons, Taga's
# spring-damper ground at the ankle points, no feet, no global states.
#
# The values are the paper's, as listed in params/sources/REFERENCE_SOURCES.md (copied from
# ../shared/taga1995/, read from M. Furukawa's public re-implementation). "Taga 1991" below
# means that listing; the ankle gains and u0 are the retune that re-implementation settled on.
#
# Conventions (README): x forward, y up; angles from the forward horizontal, clockwise, along
# each segment from its top to its bottom end (pi/2 = vertical, as Taga's x5, x8, x11, x14).
# Joint angle = angle(body1) - angle(body2); a positive joint torque turns body1 clockwise.

source:
  feedback: "Taga 1991 (Feed1-Feed12, gains a1-a8)"
  impedance: "Taga 1991 (b1 = 10 at the hips, scaled by the thigh's deviation from vertical; b2 = 10 at the knees)"

model:
  name: taga1991
  description: Taga 1991 five-link walker (Biol. Cybern. 65:147-159)

world:
  source: {g: "Taga 1991 (g = 9.8)", slope: "choice: flat ground",
           gravity: "choice: per-body forces, the thesis's setting (3.6.1)"}
  g: 9.8
  slope: 0.0
  gravity: per_body
  ground:
    source: {model: "Taga 1991 (springs and dampers at the ankles, anchored at touchdown)",
             k: "Taga 1991 (kg)", b: "Taga 1991 (bg)", mu: "choice: unused by the spring ground"}
    model: spring
    k: 10000.0
    b: 1000.0
    mu: 1.0

numerics:
  source: "choice: explicit Euler neurons, one sub-step; ODE's dWorldStep at 0.1 ms (Taga 1991 integrated by Runge-Kutta); hinges as ball joints projected onto the sagittal plane (README, Conventions)"
  dt: 1.0e-4
  stepper: world_step
  fixed_joints: merge
  planar: ball_projection
  quickstep_iterations: 20
  cpg_integrator: euler
  cpg_shadow: "off"
  cpg_substeps: 1
  cvode: {rtol: 1.0e-8, atol: 1.0e-10, linear_solver: dense}
  v_update: tau_prime
  angular_velocity_filter: {mode: "off", alpha: 0.9}

segments:
  source: {hat: "Taga 1991 (M = 48 kg point mass at the hip); radius and inertia: choice, a 0.1 m sphere that no torque turns",
           r_thigh: "Taga 1991 (m1, l1, I1 = m1 l1^2/12, centre of mass at mid-length); radius: choice",
           l_thigh: "Taga 1991 (m1, l1, I1 = m1 l1^2/12, centre of mass at mid-length); radius: choice",
           r_shank: "Taga 1991 (m2, l2, I2 = m2 l2^2/12, centre of mass at mid-length); radius: choice",
           l_shank: "Taga 1991 (m2, l2, I2 = m2 l2^2/12, centre of mass at mid-length); radius: choice"}
  hat:     {mass: 48.0, length: 0.0, radius: 0.1, com: 0.5, inertia: 0.192, fall_contact: true}
  r_thigh: {mass: 7.0, length: 0.5, radius: 0.05, com: 0.5, inertia: rod, fall_contact: true}
  l_thigh: {mass: 7.0, length: 0.5, radius: 0.05, com: 0.5, inertia: rod, fall_contact: true}
  r_shank: {mass: 4.0, length: 0.6, radius: 0.04, com: 0.5, inertia: rod, fall_contact: false}
  l_shank: {mass: 4.0, length: 0.6, radius: 0.04, com: 0.5, inertia: rod, fall_contact: false}

joints:
  source: "Taga 1991: hip torques act on the thigh only (no reaction on the point-mass HAT); knee torques on thigh and shank; ankle torques on the shank against the ground"
  r_hip:   {type: hinge, body1: r_thigh, at1: top, body2: hat, at2: com, reaction: false}
  l_hip:   {type: hinge, body1: l_thigh, at1: top, body2: hat, at2: com, reaction: false}
  r_knee:
    type: hinge
    body1: r_thigh
    at1: bottom
    body2: r_shank
    at2: top
    reaction: true
    limit:
      source: {lower: "Taga 1991 (no flexion limit)", upper: "Taga 1991 (extension limit at x_thigh = x_shank)",
               k: "Taga 1991 (kk)", b: "Taga 1991 (bk)", damping: "Taga 1991 (bk f(x_thigh - x_shank))",
               spring: "choice: kk times the hyperextension; the listing's kk h() would be a 10 kN m step"}
      lower: null
      upper: 0.0
      k: 10000.0
      b: 1000.0
      damping: proportional
      spring: linear
  l_knee:
    type: hinge
    body1: l_thigh
    at1: bottom
    body2: l_shank
    at2: top
    reaction: true
    limit:
      source: {lower: "Taga 1991 (no flexion limit)", upper: "Taga 1991 (extension limit at x_thigh = x_shank)",
               k: "Taga 1991 (kk)", b: "Taga 1991 (bk)", damping: "Taga 1991 (bk f(x_thigh - x_shank))",
               spring: "choice: kk times the hyperextension; the listing's kk h() would be a 10 kN m step"}
      lower: null
      upper: 0.0
      k: 10000.0
      b: 1000.0
      damping: proportional
      spring: linear
  r_ankle: {type: torque, body1: ground, body2: r_shank, reaction: true}
  l_ankle: {type: torque, body1: ground, body2: l_shank, reaction: true}

contacts:
  source: {r_ankle: "Taga 1991 (ground force at the ankle point); radius: choice, unused by the spring ground",
           l_ankle: "Taga 1991 (ground force at the ankle point); radius: choice, unused by the spring ground"}
  r_ankle: {segment: r_shank, at: bottom, radius: 0.02, foot: right}
  l_ankle: {segment: l_shank, at: bottom, radius: 0.02, foot: left}

feet:
  source: "choice: the ankle points decide which foot is in front (no global states in 1991)"
  right: {segment: r_shank, at: bottom}
  left: {segment: l_shank, at: bottom}

neurons:
  source: {names: "Taga 1991 (1-2 right hip flexor/extensor, 3-4 left hip, 5-6 right knee, 7-8 left knee, 9-10 right ankle, 11-12 left ankle)",
           tau: "Taga 1991 (0.05 s hips, 0.025 s knees and ankles)", tau_prime: "Taga 1991 (0.6 s hips, 0.3 s knees and ankles)",
           beta: "Taga 1991", u0: "Taga 1991 (re-implementation's retune, u0 = 5.5; the walking band is in the README)",
           feedback_scale: "choice: 1, the robustness experiments change it",
           wk: "Taga 1991 (no global states)", initial: "Taga 1991 (u = v = 0)"}
  names: [rhip_f, rhip_e, lhip_f, lhip_e, rknee_f, rknee_e, lknee_f, lknee_e, rank_f, rank_e, lank_f, lank_e]
  tau: [0.05, 0.05, 0.05, 0.05, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025]
  tau_prime: [0.6, 0.6, 0.6, 0.6, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]
  beta: 2.5
  u0: 5.5
  feedback_scale: 1.0
  w0:
    source: "Taga 1991: flexor-extensor -2, right-left hips -1, hip to knee and ankle extensors -1 (entry [to, from, weight])"
    entries:
      - [rhip_f, rhip_e, -2.0]
      - [rhip_e, rhip_f, -2.0]
      - [lhip_f, lhip_e, -2.0]
      - [lhip_e, lhip_f, -2.0]
      - [rknee_f, rknee_e, -2.0]
      - [rknee_e, rknee_f, -2.0]
      - [lknee_f, lknee_e, -2.0]
      - [lknee_e, lknee_f, -2.0]
      - [rank_f, rank_e, -2.0]
      - [rank_e, rank_f, -2.0]
      - [lank_f, lank_e, -2.0]
      - [lank_e, lank_f, -2.0]
      - [rhip_f, lhip_f, -1.0]
      - [lhip_f, rhip_f, -1.0]
      - [rhip_e, lhip_e, -1.0]
      - [lhip_e, rhip_e, -1.0]
      - [rknee_e, rhip_f, -1.0]
      - [rknee_e, rhip_e, -1.0]
      - [lknee_e, lhip_f, -1.0]
      - [lknee_e, lhip_e, -1.0]
      - [rank_e, rhip_f, -1.0]
      - [rank_e, rhip_e, -1.0]
      - [lank_e, lhip_f, -1.0]
      - [lank_e, lhip_e, -1.0]
  wk: {}
  initial: {u: 0.0, v: 0.0}

# Feed1..Feed12 of Taga 1991 with a1..a8 = 1.5, 1.0, 1.5, 1.5, 3.0, 1.5, 3.0, 1.5; pi/2 is
# written 1.5707963267948966. x5/x8 thighs, x11/x14 shanks; h(Fg2), h(Fg4): right, left foot loaded.
feedback:
  # Feed1 = a1 (x5 - pi/2) - a2 (x8 - pi/2) + a3 (x11 - pi/2) h(Fg2) + a4 h(Fg4)
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_f, gain: -1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rhip_f, gain: 1.5, feature: const, gate: {contact: left}}
  # Feed2 = a1 (pi/2 - x5) - a2 (pi/2 - x8) + a3 (pi/2 - x11) h(Fg2) + a4 h(Fg4)
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_e, gain: 1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rhip_e, gain: 1.5, feature: const, gate: {contact: left}}
  # Feed3 = a1 (x8 - pi/2) - a2 (x5 - pi/2) + a3 (x14 - pi/2) h(Fg4) + a4 h(Fg2)
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_f, gain: -1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lhip_f, gain: 1.5, feature: const, gate: {contact: right}}
  # Feed4 = a1 (pi/2 - x8) - a2 (pi/2 - x5) + a3 (pi/2 - x14) h(Fg4) + a4 h(Fg2)
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_e, gain: 1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lhip_e, gain: 1.5, feature: const, gate: {contact: right}}
  # Feed5 = a5 (pi/2 - x14) h(Fg4); Feed6 = -Feed5
  - {neuron: rknee_f, gain: -3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rknee_e, gain: 3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  # Feed7 = a5 (pi/2 - x11) h(Fg2); Feed8 = -Feed7
  - {neuron: lknee_f, gain: -3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lknee_e, gain: 3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  # Feed9 = a6 (pi/2 - x11) h(Fg2) + a7 (pi/2 - x14) h(Fg4) - a8 dx11 h(Fg2); Feed10 = -Feed9
  - {neuron: rank_f, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rank_f, gain: -3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rank_f, gain: -1.5, feature: angular_velocity, segment: r_shank, gate: {contact: right}}
  - {neuron: rank_e, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rank_e, gain: 3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rank_e, gain: 1.5, feature: angular_velocity, segment: r_shank, gate: {contact: right}}
  # Feed11 = a6 (pi/2 - x14) h(Fg4) + a7 (pi/2 - x11) h(Fg2) - a8 dx14 h(Fg4); Feed12 = -Feed11
  - {neuron: lank_f, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lank_f, gain: -3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lank_f, gain: -1.5, feature: angular_velocity, segment: l_shank, gate: {contact: left}}
  - {neuron: lank_e, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lank_e, gain: 3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lank_e, gain: 1.5, feature: angular_velocity, segment: l_shank, gate: {contact: left}}

# Tr = p_e y_ext - p_f y_flex at each joint; the ankle torque only while that foot is loaded.
muscles:
  source: "Taga 1991 (p_hf = 15, p_he = 85, p_kf = 15, p_ke = 15); ankles: Taga 1991 re-implementation's retune p_af = 10, p_ae = 124 (paper: 100, 75)"
  r_hip_flexor:    {joints: {r_hip: -1}, terms: [{neuron: rhip_f, gain: 15.0}]}
  r_hip_extensor:  {joints: {r_hip: 1}, terms: [{neuron: rhip_e, gain: 85.0}]}
  l_hip_flexor:    {joints: {l_hip: -1}, terms: [{neuron: lhip_f, gain: 15.0}]}
  l_hip_extensor:  {joints: {l_hip: 1}, terms: [{neuron: lhip_e, gain: 85.0}]}
  r_knee_flexor:   {joints: {r_knee: -1}, terms: [{neuron: rknee_f, gain: 15.0}]}
  r_knee_extensor: {joints: {r_knee: 1}, terms: [{neuron: rknee_e, gain: 15.0}]}
  l_knee_flexor:   {joints: {l_knee: -1}, terms: [{neuron: lknee_f, gain: 15.0}]}
  l_knee_extensor: {joints: {l_knee: 1}, terms: [{neuron: lknee_e, gain: 15.0}]}
  r_ankle_flexor:   {joints: {r_ankle: -1}, terms: [{neuron: rank_f, gain: 10.0, gate: {contact: right}}]}
  r_ankle_extensor: {joints: {r_ankle: 1}, terms: [{neuron: rank_e, gain: 124.0, gate: {contact: right}}]}
  l_ankle_flexor:   {joints: {l_ankle: -1}, terms: [{neuron: lank_f, gain: 10.0, gate: {contact: left}}]}
  l_ankle_extensor: {joints: {l_ankle: 1}, terms: [{neuron: lank_e, gain: 124.0, gate: {contact: left}}]}

# Passive viscosity of Taga 1991: b1 |x_thigh - pi/2| dx_thigh at the hips, b2 at the knees.
impedance:
  - {joint: r_hip, angle: segment, segment: r_thigh, k: 0.0, b: 10.0, set: 1.5707963267948966, damping: abs_deviation}
  - {joint: l_hip, angle: segment, segment: l_thigh, k: 0.0, b: 10.0, set: 1.5707963267948966, damping: abs_deviation}
  - {joint: r_knee, angle: joint, k: 0.0, b: 10.0, set: 0.0, damping: constant}
  - {joint: l_knee, angle: joint, k: 0.0, b: 10.0, set: 0.0, damping: constant}

global_angle:
  source: {rate: "choice: the centre of gravity's angular velocity about the centre of pressure",
           rate_filter_tau: "choice: unfiltered", sensed: "choice: measured (unused: no neuron senses it in 1991)",
           per_state_from: "choice (thesis 4.5 switches at 2 s: params/thesis/no-global-angle.yaml)",
           per_state: "thesis 4.5 (mean global angle and its velocity per state)"}
  rate: cog_velocity
  rate_filter_tau: 0.0
  sensed: measured
  per_state_from: 0.0
  per_state:
    phi: [1.7193, 1.4738, 1.7434, 1.7193, 1.4738, 1.7434]
    dphi: [1.3358, 1.2488, 1.1757, 1.3358, 1.2488, 1.1757]

global_states:
  source: "thesis 2.6, eq. 4.3 (reported only: no neuron or muscle of the 1991 model uses them)"
  definition: eq4.3
  phi_threshold: 1.5707963267948966

corrections:
  source: "choice: none (Taga 1991 starts from its initial posture alone)"
  forces: []
  stance_hold: {enabled: false, force: [0.0, 0.0], until: 0.0, at: {right: r_ankle, left: l_ankle}}

initial:
  source: {root: "Taga 1991 (x1 = 0, x2 = 1.09 m); velocity: choice, 0.9 m/s forward (the walker's own speed): from rest (the listing's 'velocities 0') it falls in our engine and in an independent integration of the 1991 equations alike, see params/README.md", angles: "Taga 1991 (x5 = x11 = 0.45 pi, x8 = x14 = 0.57 pi); HAT: choice",
           angular_velocities: "Taga 1991 (at rest)"}
  root: {segment: hat, at: com, position: [0.0, 1.09], velocity: [0.9, 0.0]}
  angles: {hat: 1.5707963267948966, r_thigh: 1.4137166941154069, l_thigh: 1.7907078125461,
           r_shank: 1.4137166941154069, l_shank: 1.7907078125461}
  angular_velocities: {hat: 0.0, r_thigh: 0.0, l_thigh: 0.0, r_shank: 0.0, l_shank: 0.0}

outcome:
  source: "choice: the fall rule and measures of c/README.md"
  fall: {height_segment: hat, height_fraction: 0.7, tilt_segment: hat, tilt_max: 0.0}
  explode: {max_velocity: 50.0, max_angular_velocity: 500.0}
  stop_after_fall: 0.5
  stop_when_converged: false
  limit_cycle:
    source: "choice: the gait has converged when the return-map distance at right heel strike (a scaled RMS, include/poincare.h) stays below tol for `strides` strides in a row"
    tol: 1.0
    strides: 5
  measure:
    source: {stable_rule: "choice: horizon, the stricter rule (hold: the rule every result before it was judged by)",
             horizon: "choice: 30 s after the last change"}
    settle_time: 5.0
    debounce: 0.02
    last_cycles: 5
    min_speed: 0.1
    after_settle: 2.0
    hold_time: 10.0
    stable_rule: horizon
    horizon: 30.0

run:
  source: "choice"
  duration: 20.0
  trace_every: 0.01
