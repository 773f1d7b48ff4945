# The human-card walker: a labelled extension, not Taga's model. Taga 1991's oscillators,
# feedback and muscles on the 1995 eight-segment body, the impedance rows phased by the global
# states and the stance hip holding the pelvis tilted forward, with 54 coefficients calibrated on
# the gait card (params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15,
# objective 5.2979; params/README.md, "Search 7"). It passes its allowed checks but does not work
# as Taga's model does: it walks on without its weights or its sensory inputs.
#
# Self-contained: the file shipped until 2026-12-24 as params/models/taga1995.yaml, which extended
# taga1995-human-5-base.yaml (itself on -human-4-base.yaml and taga1995-uncalibrated.yaml, now in
# params/archive/models/), with that chain written out here by `build/taga resolve
# params/archive/models/taga1995-human-5-base.yaml` (its sources kept) and its own `set:` block
# below it, the calibrated values (and the stance hold's source as -human-4-base's set block gave
# it). The same parameters (`build/taga resolve --hash`:
# bb81e470e671...), so the same runs; model.name stays taga1995 for that reason.
#   build/taga run params/models/taga1995-human-card.yaml params/thesis/added-weight.yaml
source:
  feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice
    for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995
    addition; at the stance leg's hip and at the swing leg's hip flexor) [overridden here: 18.gain, 19.gain,
    20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  impedance: "choice (MODEL.md: trunk upright always, stance knee and ankle stiffness, swing knee damping);
    values to be calibrated"
model:
  name: taga1995
  description: Taga 1995 eight-segment walker with the thesis's ODE mechanisms (structure of MODEL.md)
world:
  source:
    g: "thesis 4.2 (g = 9.81)"
    slope: "thesis 4.1 (flat ground)"
    gravity: "thesis 3.6.1 (per-body forces)"
  g: 9.81
  slope: 0.0
  gravity: per_body
  ground:
    source:
      model: "thesis 3.4.2 (temporary ODE contact joints at heel and toe)"
      k: "Taga 1991 (kg, per contact point) [overridden here: k (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
        seed 1, generation 100)]"
      b: "Taga 1991 (bg, per contact point) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
        seed 1, generation 100)]"
      mu: "choice"
    model: ode_contact
    k: 53363.90579183457
    b: 1090.2979753334423
    mu: 1.0
numerics:
  source:
    dt: "thesis 4.1 (0.13 ms)"
    stepper: "choice: ODE's dWorldStep"
    fixed_joints: "choice: each foot's two parts are one rigid ODE body, as ODE's manual advises over
      a fixed joint (joint: the thesis's ODE fixed joint, 3.4)"
    planar: "choice: each hinge solved as a ball joint with the bodies projected back onto the sagittal
      plane every step, the same planar dynamics at 3 constraint rows instead of 5 (hinge_plane2d: ODE
      hinges and a plane-2d joint); bench/RESULTS.md compares them"
    quickstep_iterations: "choice"
    cpg_integrator: "thesis 3.3 (explicit Euler)"
    cpg_shadow: "choice: off (cvode: a CVODE copy of the generator on the same inputs measures Euler's
      error)"
    cpg_substeps: "choice: the thesis ran 'several' CPG steps per physics step (3.3)"
    cvode: "choice"
    v_update: "choice: tau' as in eq. 2.1 (eq. 3.1 prints tau; MODEL.md)"
    angular_velocity_filter: "thesis 3.6.1, eq. 3.2 (0.9/0.1 on the bodies)"
  dt: 1.3e-4
  stepper: world_step
  fixed_joints: merge
  planar: ball_projection
  quickstep_iterations: 20
  cpg_integrator: euler
  cpg_shadow: "off"
  cpg_substeps: 5
  cvode:
    rtol: 1.0e-8
    atol: 1.0e-10
    linear_solver: dense
  v_update: tau_prime
  angular_velocity_filter:
    mode: bodies
    alpha: 0.9
segments:
  source:
    hat: "anthropometric: Winter (2009) Table 4.1, HAT less pelvis (0.536 M), L4/L5 to vertex; com: the
      off-centre HAT of thesis 2.2 from Winter's HAT and pelvis centres; radius: choice; inertia: thesis
      3.4 (cylinders)"
    pelvis: "anthropometric: Winter (2009) Table 4.1 (0.142 M); length and radius: choice; com: thesis
      2.2 (geometric centre); inertia: thesis 3.4"
    r_thigh: "anthropometric: Winter (2009) Table 4.1 (0.100 M, 0.245 H); com: thesis 2.2 (centre); radius:
      choice; inertia: thesis 3.4"
    l_thigh: "anthropometric: Winter (2009) Table 4.1 (0.100 M, 0.245 H); com: thesis 2.2 (centre); radius:
      choice; inertia: thesis 3.4"
    r_shank: "thesis 3.6.1 (3 kg); length: anthropometric, Winter (2009) (0.246 H); com: thesis 2.2; radius:
      choice; inertia: thesis 3.4"
    l_shank: "thesis 3.6.1 (3 kg); length: anthropometric, Winter (2009) (0.246 H); com: thesis 2.2; radius:
      choice; inertia: thesis 3.4"
    r_foot_rear: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length
      0.152 H: anthropometric, Winter (2009); heel 0.2 of the foot behind the ankle: choice"
    r_foot_front: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length
      0.152 H: anthropometric, Winter (2009)"
    l_foot_rear: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length
      0.152 H: anthropometric, Winter (2009); heel 0.2 of the foot behind the ankle: choice"
    l_foot_front: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length
      0.152 H: anthropometric, Winter (2009)"
  hat:
    mass: 34.572
    length: 0.699
    radius: 0.12
    com: 0.6224
    inertia: cylinder
    fall_contact: true
  pelvis:
    mass: 9.159
    length: 0.10
    radius: 0.12
    com: 0.5
    inertia: cylinder
    fall_contact: true
  r_thigh:
    mass: 6.45
    length: 0.4165
    radius: 0.06
    com: 0.5
    inertia: cylinder
    fall_contact: true
  l_thigh:
    mass: 6.45
    length: 0.4165
    radius: 0.06
    com: 0.5
    inertia: cylinder
    fall_contact: true
  r_shank:
    mass: 3.0
    length: 0.4182
    radius: 0.045
    com: 0.5
    inertia: cylinder
    fall_contact: true
  l_shank:
    mass: 3.0
    length: 0.4182
    radius: 0.045
    com: 0.5
    inertia: cylinder
    fall_contact: true
  r_foot_rear:
    mass: 0.279
    length: 0.08406
    radius: 0.02
    com: 0.5
    inertia: cylinder
    fall_contact: false
  r_foot_front:
    mass: 0.721
    length: 0.21709
    radius: 0.02
    com: 0.5
    inertia: cylinder
    fall_contact: false
  l_foot_rear:
    mass: 0.279
    length: 0.08406
    radius: 0.02
    com: 0.5
    inertia: cylinder
    fall_contact: false
  l_foot_front:
    mass: 0.721
    length: 0.21709
    radius: 0.02
    com: 0.5
    inertia: cylinder
    fall_contact: false
joints:
  source:
    abdomen: "thesis 3.4.2 (hinge HAT-pelvis); limits: choice"
    r_hip: "thesis 3.4.2 (hinge pelvis-thigh); limits: choice"
    l_hip: "thesis 3.4.2 (hinge pelvis-thigh); limits: choice"
    r_knee: "thesis 3.4.2 (hinge); extension limit: Taga 1991 (kk, bk, proportional damping); flexion
      limit: choice"
    l_knee: "thesis 3.4.2 (hinge); extension limit: Taga 1991 (kk, bk, proportional damping); flexion
      limit: choice"
    r_ankle: "thesis 3.4.2 (hinge shank-foot); limits: choice (neutral 0.662 rad with the foot flat)"
    l_ankle: "thesis 3.4.2 (hinge shank-foot); limits: choice (neutral 0.662 rad with the foot flat)"
    r_foot: "thesis 3.4 (fixed joint between the two parts of the foot)"
    l_foot: "thesis 3.4 (fixed joint between the two parts of the foot)"
  abdomen:
    type: hinge
    body1: hat
    at1: bottom
    body2: pelvis
    at2: top
    reaction: true
    limit:
      lower: -0.4
      upper: 0.4
      k: 500.0
      b: 20.0
      damping: constant
      spring: linear
  r_hip:
    type: hinge
    body1: r_thigh
    at1: top
    body2: pelvis
    at2: bottom
    reaction: true
    limit:
      lower: -1.3
      upper: 0.35
      k: 500.0
      b: 20.0
      damping: constant
      spring: linear
  l_hip:
    type: hinge
    body1: l_thigh
    at1: top
    body2: pelvis
    at2: bottom
    reaction: true
    limit:
      lower: -1.3
      upper: 0.35
      k: 500.0
      b: 20.0
      damping: constant
      spring: linear
  r_knee:
    type: hinge
    body1: r_thigh
    at1: bottom
    body2: r_shank
    at2: top
    reaction: true
    limit:
      lower: -2.4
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
      lower: -2.4
      upper: 0.0
      k: 10000.0
      b: 1000.0
      damping: proportional
      spring: linear
  r_ankle:
    type: hinge
    body1: r_foot_rear
    at1: top
    body2: r_shank
    at2: bottom
    reaction: true
    limit:
      lower: 0.31
      upper: 1.16
      k: 500.0
      b: 10.0
      damping: constant
      spring: linear
  l_ankle:
    type: hinge
    body1: l_foot_rear
    at1: top
    body2: l_shank
    at2: bottom
    reaction: true
    limit:
      lower: 0.31
      upper: 1.16
      k: 500.0
      b: 10.0
      damping: constant
      spring: linear
  r_foot:
    type: fixed
    body1: r_foot_rear
    at1: top
    body2: r_foot_front
    at2: top
    reaction: true
  l_foot:
    type: fixed
    body1: l_foot_rear
    at1: top
    body2: l_foot_front
    at2: top
    reaction: true
contacts:
  source: "thesis 2.2 (the ground acts only at heels and toes); sphere radius: choice"
  r_heel:
    segment: r_foot_rear
    at: bottom
    radius: 0.01
    foot: right
  r_toe:
    segment: r_foot_front
    at: bottom
    radius: 0.01
    foot: right
  l_heel:
    segment: l_foot_rear
    at: bottom
    radius: 0.01
    foot: left
  l_toe:
    segment: l_foot_front
    at: bottom
    radius: 0.01
    foot: left
feet:
  source: "choice: the ankles decide which foot is in front (s_r, s_l of eq. 4.3)"
  right:
    segment: r_shank
    at: bottom
  left:
    segment: l_shank
    at: bottom
neurons:
  source:
    names: "choice (MODEL.md's layout)"
    tau: "Taga 1991 (0.05 s hips, 0.025 s knees and ankles); abdomen: choice (the faster pair, thesis
      4.1: it oscillates at twice the frequency)"
    tau_prime: "Taga 1991 (0.6 s hips, 0.3 s knees and ankles); abdomen: choice"
    beta: "Taga 1991"
    u0: "Taga 1991 (the 1991 walker's u0 = 5.5) [overridden here: u0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    feedback_scale: "choice: 1, the robustness experiments change it"
    initial: "Taga 1991 (u = v = 0)"
  names: [abd_f, abd_e, rhip_f, rhip_e, lhip_f, lhip_e, rknee_f, rknee_e, lknee_f, lknee_e, rank_f, rank_e,
    lank_f, lank_e]
  tau: [0.025, 0.025, 0.05, 0.05, 0.05, 0.05, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025]
  tau_prime: [0.3, 0.3, 0.6, 0.6, 0.6, 0.6, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]
  beta: 2.5
  u0: 3.406059671777814
  feedback_scale: 1.0
  w0:
    source: "Taga 1991 (flexor-extensor -2, right-left hips -1, hip to knee and ankle extensors -1; entry
      [to, from, weight]); abdomen pair: Taga 1991's flexor-extensor -2 (MODEL.md); hips to abdomen: choice
      (one burst per hip swing gives twice the stride frequency, thesis 4.1)"
    entries:
    - [abd_f, abd_e, -2.0]
    - [abd_e, abd_f, -2.0]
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
    - [abd_f, rhip_f, 0.5]
    - [abd_f, lhip_f, 0.5]
  wk:
    source: "choice (MODEL.md: w^k enable state-specific couplings; swing knee flexor driven by the stance
      hip extensor in single support); values to be calibrated"
    sg2:
      entries:
      - [lknee_f, rhip_e, 0.5]
    sg3:
      entries:
      - [lknee_f, rhip_e, 0.5]
    sg5:
      entries:
      - [rknee_f, lhip_e, 0.5]
    sg6:
      entries:
      - [rknee_f, lhip_e, 0.5]
  initial:
    u: 0.0
    v: 0.0
feedback:
- {neuron: abd_f, gain: -2.0, feature: angle, segment: hat, ref: 1.5707963267948966}
- {neuron: abd_e, gain: 2.0, feature: angle, segment: hat, ref: 1.5707963267948966}
- {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
- {neuron: rhip_f, gain: -1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
- neuron: rhip_f
  gain: 1.5
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rhip_f
  gain: 1.5
  feature: const
  gate:
    contact: left
- {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
- {neuron: rhip_e, gain: 1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
- neuron: rhip_e
  gain: -1.5
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rhip_e
  gain: 1.5
  feature: const
  gate:
    contact: left
- {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
- {neuron: lhip_f, gain: -1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
- neuron: lhip_f
  gain: 1.5
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lhip_f
  gain: 1.5
  feature: const
  gate:
    contact: right
- {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
- {neuron: lhip_e, gain: 1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
- neuron: lhip_e
  gain: -1.5
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lhip_e
  gain: 1.5
  feature: const
  gate:
    contact: right
- neuron: rhip_f
  gain: -0.1356044080992076
  feature: phi
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rhip_e
  gain: 0.1356044080992076
  feature: phi
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: lhip_f
  gain: -0.1356044080992076
  feature: phi
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lhip_e
  gain: 0.1356044080992076
  feature: phi
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: rhip_e
  gain: 0.4108218468117051
  feature: dphi
  gate:
    contact: right
- neuron: lhip_e
  gain: 0.4108218468117051
  feature: dphi
  gate:
    contact: left
- neuron: rknee_f
  gain: -3.0
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: rknee_e
  gain: 3.0
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lknee_f
  gain: -3.0
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: lknee_e
  gain: 3.0
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rank_f
  gain: -1.5
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rank_f
  gain: -3.0
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: rank_f
  gain: -1.5
  feature: angular_velocity
  segment: r_shank
  gate:
    contact: right
- neuron: rank_e
  gain: 1.5
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: rank_e
  gain: 3.0
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: rank_e
  gain: 1.5
  feature: angular_velocity
  segment: r_shank
  gate:
    contact: right
- neuron: lank_f
  gain: -1.5
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lank_f
  gain: -3.0
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: lank_f
  gain: -1.5
  feature: angular_velocity
  segment: l_shank
  gate:
    contact: left
- neuron: lank_e
  gain: 1.5
  feature: angle
  segment: l_shank
  ref: 1.5707963267948966
  gate:
    contact: left
- neuron: lank_e
  gain: 3.0
  feature: angle
  segment: r_shank
  ref: 1.5707963267948966
  gate:
    contact: right
- neuron: lank_e
  gain: 1.5
  feature: angular_velocity
  segment: l_shank
  gate:
    contact: left
- neuron: rhip_f
  gain: -0.5963024204971448
  feature: phi
  ref: 1.5707963267948966
  gate:
    no_contact: right
- neuron: rhip_f
  gain: 0.2192921982963032
  feature: dphi
  gate:
    no_contact: right
- neuron: lhip_f
  gain: -0.5963024204971448
  feature: phi
  ref: 1.5707963267948966
  gate:
    no_contact: left
- neuron: lhip_f
  gain: 0.2192921982963032
  feature: dphi
  gate:
    no_contact: left
muscles:
  source:
    m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here:
      terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation
      100)]"
    m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here:
      terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation
      100)]"
    m03_r_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m04_r_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m05_l_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m06_l_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m07_r_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m08_r_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m09_l_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m10_l_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden
      here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation
      100)]"
    m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground)
      [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden
      here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation
      100)]"
    m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground)
      [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m15_r_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states;
      gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2,
      terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m16_l_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states;
      gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5,
      terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m17_r_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated)
      [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2,
      terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m18_l_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated)
      [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5,
      terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m19_r_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be
      calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2,
      terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    m20_l_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be
      calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5,
      terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
  m01_rectus_abdominis:
    joints:
      abdomen: 1
    terms:
    - {neuron: abd_f, gain: 0.3892322624395444}
  m02_erector_spinae:
    joints:
      abdomen: -1
    terms:
    - {neuron: abd_e, gain: 0.7180830239550577}
  m03_r_hip_flexor:
    joints:
      r_hip: -1
    terms:
    - {neuron: rhip_f, gain: 4.524751408256828}
  m04_r_hip_extensor:
    joints:
      r_hip: 1
    terms:
    - {neuron: rhip_e, gain: 4.887256874210896}
  m05_l_hip_flexor:
    joints:
      l_hip: -1
    terms:
    - {neuron: lhip_f, gain: 4.524751408256828}
  m06_l_hip_extensor:
    joints:
      l_hip: 1
    terms:
    - {neuron: lhip_e, gain: 4.887256874210896}
  m07_r_knee_flexor:
    joints:
      r_knee: -1
    terms:
    - {neuron: rknee_f, gain: 1.1518047965697213}
  m08_r_knee_extensor:
    joints:
      r_knee: 1
    terms:
    - {neuron: rknee_e, gain: 1.8171094522263864}
  m09_l_knee_flexor:
    joints:
      l_knee: -1
    terms:
    - {neuron: lknee_f, gain: 1.1518047965697213}
  m10_l_knee_extensor:
    joints:
      l_knee: 1
    terms:
    - {neuron: lknee_e, gain: 1.8171094522263864}
  m11_r_ankle_flexor:
    joints:
      r_ankle: -1
    terms:
    - neuron: rank_f
      gain: 0.6056070020877644
      gate:
        contact: right
  m12_r_ankle_extensor:
    joints:
      r_ankle: 1
    terms:
    - neuron: rank_e
      gain: 2.2074293155238873
      gate:
        contact: right
  m13_l_ankle_flexor:
    joints:
      l_ankle: -1
    terms:
    - neuron: lank_f
      gain: 0.6056070020877644
      gate:
        contact: left
  m14_l_ankle_extensor:
    joints:
      l_ankle: 1
    terms:
    - neuron: lank_e
      gain: 2.2074293155238873
      gate:
        contact: left
  m15_r_rectus_femoris:
    joints:
      r_hip: -1
      r_knee: 1
    terms:
    - {neuron: rhip_f, gain_per_state: [9.61071561077585, 9.61071561077585, 9.61071561077585, 8.758231235686772,
        3.0733433367992364, 3.0733433367992364]}
  m16_l_rectus_femoris:
    joints:
      l_hip: -1
      l_knee: 1
    terms:
    - {neuron: lhip_f, gain_per_state: [8.758231235686772, 3.0733433367992364, 3.0733433367992364, 9.61071561077585,
        9.61071561077585, 9.61071561077585]}
  m17_r_hamstrings:
    joints:
      r_hip: 1
      r_knee: -1
    terms:
    - {neuron: rhip_e, gain_per_state: [31.104669424920452, 31.104669424920452, 31.104669424920452, 8.870650876078418,
        2.9432060840942356, 2.9432060840942356]}
  m18_l_hamstrings:
    joints:
      l_hip: 1
      l_knee: -1
    terms:
    - {neuron: lhip_e, gain_per_state: [8.870650876078418, 2.9432060840942356, 2.9432060840942356, 31.104669424920452,
        31.104669424920452, 31.104669424920452]}
  m19_r_gastrocnemius:
    joints:
      r_knee: -1
      r_ankle: 1
    terms:
    - {neuron: rank_e, gain_per_state: [8.314903860216361, 8.314903860216361, 8.314903860216361, 23.994839705566417,
        0.26060693926330175, 0.26060693926330175]}
  m20_l_gastrocnemius:
    joints:
      l_knee: -1
      l_ankle: 1
    terms:
    - {neuron: lank_e, gain_per_state: [23.994839705566417, 0.26060693926330175, 0.26060693926330175,
        8.314903860216361, 8.314903860216361, 8.314903860216361]}
impedance:
- {source: "choice: the trunk held upright always (MODEL.md); start value: choice, from a survival search
    (params/README.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]", joint: abdomen, angle: segment, segment: hat, k: 417.41522326189727, b: 324.9348271128842,
  set: 1.5707963267948966, damping: constant}
- source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot
    (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction;
    the tilt: human walking keeps the pelvis about 10 deg forward, params/README.md Search 7); k, b: calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad
    (7.4 deg forward), from single probes (params/README.md, Search 7)"
  joint: r_hip
  angle: segment
  segment: pelvis
  k: 1462.313806278502
  b: 76.66801018545954
  set: 1.70
  damping: constant
  gate:
    states: [1, 2, 3]
- source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot
    (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction;
    the tilt: human walking keeps the pelvis about 10 deg forward, params/README.md Search 7); k, b: calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad
    (7.4 deg forward), from single probes (params/README.md, Search 7)"
  joint: l_hip
  angle: segment
  segment: pelvis
  k: 1462.313806278502
  b: 76.66801018545954
  set: 1.70
  damping: constant
  gate:
    states: [4, 5, 6]
- source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: r_knee
  angle: joint
  k: 348.9840893590543
  b: 257.70984105314085
  set: -0.15062895959511502
  damping: constant
  gate:
    states: [1, 2, 3]
- source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: l_knee
  angle: joint
  k: 348.9840893590543
  b: 257.70984105314085
  set: -0.15062895959511502
  damping: constant
  gate:
    states: [4, 5, 6]
- source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md);
    start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: r_ankle
  angle: joint
  k: 657.6881726192382
  b: 6.988304855089609
  set: 0.6621
  damping: constant
  gate:
    states: [1, 2, 3]
- source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md);
    start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: l_ankle
  angle: joint
  k: 657.6881726192382
  b: 6.988304855089609
  set: 0.6621
  damping: constant
  gate:
    states: [4, 5, 6]
- source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward
    (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/README.md, Search
    6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1,
    generation 100)]"
  joint: r_knee
  angle: joint
  k: 0.0
  b: 4.830419530478801
  set: 0.0
  damping: constant
  gate:
    states: [4]
- source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward
    (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/README.md, Search
    6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1,
    generation 100)]"
  joint: l_knee
  angle: joint
  k: 0.0
  b: 4.830419530478801
  set: 0.0
  damping: constant
  gate:
    states: [1]
- source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: r_ankle
  angle: joint
  k: 207.5623096677633
  b: 3.0730429619129933
  set: 0.7793044524973944
  damping: constant
  gate:
    states: [4]
- source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: l_ankle
  angle: joint
  k: 207.5623096677633
  b: 3.0730429619129933
  set: 0.7793044524973944
  damping: constant
  gate:
    states: [1]
- source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of
    the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: r_hip
  angle: segment
  segment: r_thigh
  k: 37.305798001505764
  b: 20.780463518848325
  set: 0.7676918728440185
  damping: constant
  gate:
    states: [4]
- source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of
    the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value:
    choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated:
    params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  joint: l_hip
  angle: segment
  segment: l_thigh
  k: 37.305798001505764
  b: 20.780463518848325
  set: 0.7676918728440185
  damping: constant
  gate:
    states: [1]
- source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late
    swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice,
    from a survival search (params/README.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_hip
  angle: segment
  segment: r_thigh
  k: 143.29626414202903
  b: 17.49677415788573
  set: 0.7676918728440185
  damping: constant
  gate:
    states: [5]
- source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late
    swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice,
    from a survival search (params/README.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_hip
  angle: segment
  segment: l_thigh
  k: 143.29626414202903
  b: 17.49677415788573
  set: 0.7676918728440185
  damping: constant
  gate:
    states: [2]
- source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing
    (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_knee
  angle: joint
  k: 184.25842618476455
  b: 10.165181021341047
  set: -1.1247092949350033
  damping: constant
  gate:
    states: [5]
- source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing
    (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_knee
  angle: joint
  k: 184.25842618476455
  b: 10.165181021341047
  set: -1.1247092949350033
  damping: constant
  gate:
    states: [2]
- source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for
    heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_ankle
  angle: joint
  k: 52.935791321999986
  b: 11.299667440103573
  set: 0.2780271983906666
  damping: constant
  gate:
    states: [5]
- source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for
    heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_ankle
  angle: joint
  k: 52.935791321999986
  b: 11.299667440103573
  set: 0.2780271983906666
  damping: constant
  gate:
    states: [2]
- source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late
    swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice,
    from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_hip
  angle: segment
  segment: r_thigh
  k: 143.29626414202903
  b: 17.49677415788573
  set: 1.2601422621032448
  damping: constant
  gate:
    states: [6]
- source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late
    swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice,
    from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_hip
  angle: segment
  segment: l_thigh
  k: 143.29626414202903
  b: 17.49677415788573
  set: 1.2601422621032448
  damping: constant
  gate:
    states: [3]
- source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing
    (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_knee
  angle: joint
  k: 184.25842618476455
  b: 10.165181021341047
  set: -0.18034511566784617
  damping: constant
  gate:
    states: [6]
- source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing
    (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_knee
  angle: joint
  k: 184.25842618476455
  b: 10.165181021341047
  set: -0.18034511566784617
  damping: constant
  gate:
    states: [3]
- source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for
    heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: r_ankle
  angle: joint
  k: 52.935791321999986
  b: 11.299667440103573
  set: 0.687300874574142
  damping: constant
  gate:
    states: [6]
- source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for
    heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md,
    Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
    seed 1, generation 100)]"
  joint: l_ankle
  angle: joint
  k: 52.935791321999986
  b: 11.299667440103573
  set: 0.687300874574142
  damping: constant
  gate:
    states: [3]
global_angle:
  source:
    rate: "choice: the angular velocity of the centre of gravity about the centre of pressure (matches
      the thesis's positive means of dPhi/dt, 4.5)"
    rate_filter_tau: "choice: unfiltered"
    sensed: "thesis 4.1 (the measured global angle)"
    per_state_from: "choice (thesis 4.5 switches at 2 s: params/thesis/no-global-angle.yaml)"
    per_state: "thesis 4.5 (mean Phi and dPhi/dt per state, symmetric states averaged)"
  rate: cog_velocity
  rate_filter_tau: 0.0
  sensed: measured
  per_state_from: 0.0
  per_state:
    phi: [1.7193, 1.4738, 1.7434, 1.7193, 1.4738, 1.7434]
    dphi: [1.3358, 1.2488, 1.1757, 1.3358, 1.2488, 1.1757]
global_states:
  source: "thesis 2.6, eq. 4.3 (the transitions sg2-sg3 and sg5-sg6 at 90 degrees)"
  definition: eq4.3
  phi_threshold: 1.5707963267948966
corrections:
  source:
    forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the
      centre of mass): choice [overridden here: 0.force.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    stance_hold: "thesis 3.7.2 (a force on the stance foot during swing until t = 1.3 s); magnitude, direction
      and point: choice"
  forces:
  - {segment: l_shank, at: com, force: [205.58356486855791, 0.0], start: 0.0, duration: 0.065}
  stance_hold:
    source: {enabled: "choice: the start of params/archive/calibration/taga1995-human-4.free.yaml, taken from a survival search on this structure (params/README.md, Search 6: CMA-ES, 14 candidates, 25 generations of 8 s runs scored by survival and a 1.2 m/s speed, from every impedance row a hand-set start, the muscles at 0.2 x Taga 1991): the muscle gains there were Taga 1991's (p_hf 15, p_he 85, p_kf 15, p_ke 15, the re-implementation's p_af 10, p_ae 124; the abdomen's 20: choice) times a searched common factor (0.039) and per-group factors; u0 and the start speed searched; the ground stiffer than Taga 1991's (100 kN/m per contact point: body weight on one point sinks 6 mm, where 10 kN/m lets it sink 6 cm); no start-up push and no stance hold (thesis 3.7's aids, see the header)"}
    enabled: false
    force: [0.0, -300.0]
    until: 1.3
    at:
      right: r_heel
      left: l_heel
initial:
  source:
    root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s
      (the 1991 walker's start) [overridden here: velocity.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml,
      seed 1, generation 100)]"
    angles: "Taga 1991's posture for the legs (0.45 pi right, 0.57 pi left: 'Taga-like', thesis 4.1);
      HAT and pelvis upright and feet flat: choice"
    angular_velocities: "choice (at rest)"
  root:
    segment: pelvis
    at: bottom
    position: [0.0, 0.90072]
    velocity: [1.7152148953866364, 0.0]
  angles:
    hat: 1.5707963267948966
    pelvis: 1.5707963267948966
    r_thigh: 1.4137166941154069
    r_shank: 1.4137166941154069
    l_thigh: 1.7907078125461
    l_shank: 1.7907078125461
    r_foot_rear: 2.2329037
    r_foot_front: 0.3103593
    l_foot_rear: 2.2329037
    l_foot_front: 0.3103593
  angular_velocities:
    hat: 0.0
    pelvis: 0.0
    r_thigh: 0.0
    r_shank: 0.0
    l_thigh: 0.0
    l_shank: 0.0
    r_foot_rear: 0.0
    r_foot_front: 0.0
    l_foot_rear: 0.0
    l_foot_front: 0.0
outcome:
  source: "choice: the fall rule and measures of the README"
  fall:
    height_segment: hat
    height_fraction: 0.7
    tilt_segment: hat
    tilt_max: 0.8
  explode:
    max_velocity: 50.0
    max_angular_velocity: 500.0
  stop_after_fall: 0.5
  stop_when_converged: false
  limit_cycle:
    source: "choice: the gait has converged when the return-map distance at right heel strike (a scaled
      RMS, include/poincare.h) stays below tol for `strides` strides in a row"
    tol: 1.0
    strides: 5
  measure:
    source:
      stable_rule: "choice: horizon, the stricter rule (hold: the rule every result before it was
        judged by)"
      horizon: "choice: 30 s after the last change"
    settle_time: 4.0
    debounce: 0.02
    last_cycles: 5
    min_speed: 0.1
    after_settle: 2.0
    hold_time: 10.0
    stable_rule: horizon
    horizon: 30.0
run:
  source:
    duration: "thesis 4.1 (10 s runs)"
    trace_every: "choice"
  duration: 10.0
  trace_every: 0.01
set:
  source: "calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15"
  impedance.0.k: 509.7490587325127
  impedance.0.b: 373.8814742254723
  impedance.1.k: 1371.249597789232
  impedance.2.k: 1371.249597789232
  impedance.1.b: 81.15948249011723
  impedance.2.b: 81.15948249011723
  impedance.1.set: 1.7012474998665474
  impedance.2.set: 1.7012474998665474
  impedance.3.k: 425.005431138851
  impedance.4.k: 425.005431138851
  impedance.3.b: 222.5780282297608
  impedance.4.b: 222.5780282297608
  impedance.3.set: -0.16107146922769455
  impedance.4.set: -0.16107146922769455
  impedance.5.k: 719.5518652776545
  impedance.6.k: 719.5518652776545
  impedance.5.b: 5.518801669541805
  impedance.6.b: 5.518801669541805
  impedance.7.b: 4.291338546847118
  impedance.8.b: 4.291338546847118
  impedance.9.k: 164.2786198121888
  impedance.10.k: 164.2786198121888
  impedance.9.b: 3.3667098938202975
  impedance.10.b: 3.3667098938202975
  impedance.9.set: 0.7981520082555695
  impedance.10.set: 0.7981520082555695
  impedance.11.k: 40.18319169060008
  impedance.12.k: 40.18319169060008
  impedance.11.b: 24.582960519713666
  impedance.12.b: 24.582960519713666
  impedance.11.set: 0.752790775458008
  impedance.12.set: 0.752790775458008
  impedance.13.set: 0.752790775458008
  impedance.14.set: 0.752790775458008
  impedance.13.k: 114.27357861369403
  impedance.14.k: 114.27357861369403
  impedance.19.k: 114.27357861369403
  impedance.20.k: 114.27357861369403
  impedance.13.b: 24.7228809795045
  impedance.14.b: 24.7228809795045
  impedance.19.b: 24.7228809795045
  impedance.20.b: 24.7228809795045
  impedance.19.set: 1.2715980552208361
  impedance.20.set: 1.2715980552208361
  impedance.15.k: 144.4143540436193
  impedance.16.k: 144.4143540436193
  impedance.21.k: 144.4143540436193
  impedance.22.k: 144.4143540436193
  impedance.15.b: 9.465612715311407
  impedance.16.b: 9.465612715311407
  impedance.21.b: 9.465612715311407
  impedance.22.b: 9.465612715311407
  impedance.15.set: -1.096834080526531
  impedance.16.set: -1.096834080526531
  impedance.21.set: -0.1795204576456636
  impedance.22.set: -0.1795204576456636
  impedance.17.k: 42.73559792756239
  impedance.18.k: 42.73559792756239
  impedance.23.k: 42.73559792756239
  impedance.24.k: 42.73559792756239
  impedance.17.b: 9.086906823152505
  impedance.18.b: 9.086906823152505
  impedance.23.b: 9.086906823152505
  impedance.24.b: 9.086906823152505
  impedance.17.set: 0.29647194187178083
  impedance.18.set: 0.29647194187178083
  impedance.23.set: 0.693088365835694
  impedance.24.set: 0.693088365835694
  muscles.m03_r_hip_flexor.terms.0.gain: 4.62865029844539
  muscles.m05_l_hip_flexor.terms.0.gain: 4.62865029844539
  muscles.m04_r_hip_extensor.terms.0.gain: 5.101207694805864
  muscles.m06_l_hip_extensor.terms.0.gain: 5.101207694805864
  muscles.m07_r_knee_flexor.terms.0.gain: 1.5033102267731135
  muscles.m09_l_knee_flexor.terms.0.gain: 1.5033102267731135
  muscles.m08_r_knee_extensor.terms.0.gain: 1.3577603447106459
  muscles.m10_l_knee_extensor.terms.0.gain: 1.3577603447106459
  muscles.m11_r_ankle_flexor.terms.0.gain: 0.7120923579071865
  muscles.m13_l_ankle_flexor.terms.0.gain: 0.7120923579071865
  muscles.m12_r_ankle_extensor.terms.0.gain: 1.7664594170290377
  muscles.m14_l_ankle_extensor.terms.0.gain: 1.7664594170290377
  muscles.m01_rectus_abdominis.terms.0.gain: 0.37085567184967644
  muscles.m02_erector_spinae.terms.0.gain: 0.7322427419032272
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3: 5.461965898048331
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0: 5.461965898048331
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4: 6.30025512721698
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5: 6.30025512721698
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1: 6.30025512721698
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2: 6.30025512721698
  muscles.m17_r_hamstrings.terms.0.gain_per_state.0: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.1: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.2: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.3: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.4: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.5: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.3: 10.717291750015068
  muscles.m18_l_hamstrings.terms.0.gain_per_state.0: 10.717291750015068
  muscles.m17_r_hamstrings.terms.0.gain_per_state.4: 1.2397787664425344
  muscles.m17_r_hamstrings.terms.0.gain_per_state.5: 1.2397787664425344
  muscles.m18_l_hamstrings.terms.0.gain_per_state.1: 1.2397787664425344
  muscles.m18_l_hamstrings.terms.0.gain_per_state.2: 1.2397787664425344
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3: 33.027691211507396
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0: 33.027691211507396
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.4: 0.051660926878899636
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.5: 0.051660926878899636
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.1: 0.051660926878899636
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.2: 0.051660926878899636
  neurons.u0: 3.1892567941855274
  feedback.18.gain: 0.011763076691028829
  feedback.19.gain: -0.011763076691028829
  feedback.20.gain: 0.011763076691028829
  feedback.21.gain: -0.011763076691028829
  feedback.22.gain: 0.28749516903188477
  feedback.23.gain: 0.28749516903188477
  feedback.40.gain: -0.9506892422849016
  feedback.42.gain: -0.9506892422849016
  feedback.41.gain: 0.36483820317294846
  feedback.43.gain: 0.36483820317294846
  initial.root.velocity.0: 1.7235816382364273
  corrections.forces.0.force.0: 266.91178236106475
  world.ground.k: 53183.823695959254
  world.ground.b: 1198.6668864718133
  impedance.0.source: "choice: the trunk held upright always (MODEL.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.1.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/README.md Search 7); k, b: calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/README.md, Search 7) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.2.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/README.md Search 7); k, b: calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/README.md, Search 7) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.3.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.4.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.5.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.6.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.7.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.8.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.9.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.10.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.11.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.12.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.13.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.14.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.19.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.20.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.15.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.16.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.21.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.22.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.17.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.18.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.23.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.24.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/README.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m03_r_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m05_l_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m04_r_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m06_l_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m07_r_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m09_l_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m08_r_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m10_l_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m15_r_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m16_l_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m17_r_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m18_l_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m19_r_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m20_l_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  neurons.source.u0: "Taga 1991 (the 1991 walker's u0 = 5.5) [overridden here: u0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: u0 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  source.feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995 addition; at the stance leg's hip and at the swing leg's hip flexor) [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  initial.source.root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s (the 1991 walker's start) [overridden here: velocity.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: velocity.0 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  corrections.source.forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice [overridden here: 0.force.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: 0.force.0 (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  world.ground.source.k: "Taga 1991 (kg, per contact point) [overridden here: k (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  world.ground.source.b: "Taga 1991 (bg, per contact point) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/archive/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
