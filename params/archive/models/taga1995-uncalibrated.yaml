# Taga's 1995 walker as the thesis implemented it in ODE: G. Taga, "A model of the
# neuro-musculo-skeletal system for human locomotion I/II", Biol. Cybern. 73 (1995) 97-121;
# J. Morago Guijarro, "Simulation of Biped Walking: Implementing Taga's Model in PyODE" (2008).
#
# Taga's 1995 tables are not available (params/sources/MODEL.md). The structure is the one
# MODEL.md reconstructs; values come, in this order, from the thesis, from Taga 1991 where
# the 1995 model kept the element, from Winter's anthropometric table for the body, or are
# choices. This file is the calibration's starting point; `make calibrate` searches the free
# coefficients of params/archive/calibration/taga1995.free.yaml and wrote the first calibrated walker;
# params/archive/models/taga1995-first.yaml (that calibration) and taga1995-human-4-base.yaml (the
# shipped walker's structure) extend this file. Every value names its source.
#
# Bodies: 8 segments, each foot two parts joined by a fixed joint (thesis 3.4): the rear
# part runs from the ankle to the heel, the front part from the ankle to the toe; only heel
# and toe touch the ground (thesis 2.2). Body: 1.70 m and 64.5 kg (choice: the height and
# mass at which Winter's table gives the thesis's 3 kg shank).
#
# Conventions (README): x forward, y up; angles from the forward horizontal, clockwise, along
# each segment from its top to its bottom end (pi/2 = vertical). Joint angle = angle(body1) -
# angle(body2); a positive joint torque turns body1 clockwise and body2 the other way.
# Global states: right foot on the ground in sg1-sg4, left in sg4-sg6 and sg1.

source:
  feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995 addition; at the stance leg's hip and at the swing leg's hip flexor)"
  impedance: "choice (MODEL.md: trunk upright always, stance knee and ankle stiffness, swing knee damping); values to be calibrated"

model:
  name: taga1995
  description: Taga 1995 eight-segment walker with the thesis's ODE mechanisms (structure of MODEL.md)

world:
  source: {g: "thesis 4.2 (g = 9.81)", slope: "thesis 4.1 (flat ground)", gravity: "thesis 3.6.1 (per-body forces)"}
  g: 9.81
  slope: 0.0
  gravity: per_body
  ground:
    source: {model: "thesis 3.4.2 (temporary ODE contact joints at heel and toe)",
             k: "Taga 1991 (kg, per contact point)", b: "Taga 1991 (bg, per contact point)", mu: "choice"}
    model: ode_contact
    k: 10000.0
    b: 1000.0
    mu: 1.0

numerics:
  source: {dt: "thesis 4.1 (0.13 ms)", stepper: "choice: ODE's dWorldStep",
           fixed_joints: "choice: each foot's two parts are one rigid ODE body, as ODE's manual advises over a fixed joint (joint: the thesis's ODE fixed joint, 3.4)",
           planar: "choice: each hinge solved as a ball joint with the bodies projected back onto the sagittal plane every step, the same planar dynamics at 3 constraint rows instead of 5 (hinge_plane2d: ODE hinges and a plane-2d joint); bench/RESULTS.md compares them", quickstep_iterations: "choice",
           cpg_integrator: "thesis 3.3 (explicit Euler)", cpg_shadow: "choice: off (cvode: a CVODE copy of the generator on the same inputs measures Euler's error)",
           cpg_substeps: "choice: the thesis ran 'several' CPG steps per physics step (3.3)",
           cvode: "choice", v_update: "choice: tau' as in eq. 2.1 (eq. 3.1 prints tau; MODEL.md)",
           angular_velocity_filter: "thesis 3.6.1, eq. 3.2 (0.9/0.1 on the bodies)"}
  dt: 1.3e-4
  stepper: world_step
  fixed_joints: merge
  planar: ball_projection
  quickstep_iterations: 20
  cpg_integrator: euler
  cpg_shadow: "off"
  cpg_substeps: 5
  cvode: {rtol: 1.0e-8, atol: 1.0e-10, linear_solver: dense}
  v_update: tau_prime
  angular_velocity_filter: {mode: bodies, alpha: 0.9}

segments:
  source:
    hat: "anthropometric: Winter (2009) Table 4.1, HAT less pelvis (0.536 M), L4/L5 to vertex; com: the off-centre HAT of thesis 2.2 from Winter's HAT and pelvis centres; radius: choice; inertia: thesis 3.4 (cylinders)"
    pelvis: "anthropometric: Winter (2009) Table 4.1 (0.142 M); length and radius: choice; com: thesis 2.2 (geometric centre); inertia: thesis 3.4"
    r_thigh: "anthropometric: Winter (2009) Table 4.1 (0.100 M, 0.245 H); com: thesis 2.2 (centre); radius: choice; inertia: thesis 3.4"
    l_thigh: "anthropometric: Winter (2009) Table 4.1 (0.100 M, 0.245 H); com: thesis 2.2 (centre); radius: choice; inertia: thesis 3.4"
    r_shank: "thesis 3.6.1 (3 kg); length: anthropometric, Winter (2009) (0.246 H); com: thesis 2.2; radius: choice; inertia: thesis 3.4"
    l_shank: "thesis 3.6.1 (3 kg); length: anthropometric, Winter (2009) (0.246 H); com: thesis 2.2; radius: choice; inertia: thesis 3.4"
    r_foot_rear: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length 0.152 H: anthropometric, Winter (2009); heel 0.2 of the foot behind the ankle: choice"
    r_foot_front: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length 0.152 H: anthropometric, Winter (2009)"
    l_foot_rear: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length 0.152 H: anthropometric, Winter (2009); heel 0.2 of the foot behind the ankle: choice"
    l_foot_front: "thesis 3.6.1 (1 kg foot, split by length: choice); ankle height 0.039 H and foot length 0.152 H: anthropometric, Winter (2009)"
  hat:          {mass: 34.572, length: 0.699, radius: 0.12, com: 0.6224, inertia: cylinder, fall_contact: true}
  pelvis:       {mass: 9.159, length: 0.10, radius: 0.12, com: 0.5, inertia: cylinder, fall_contact: true}
  r_thigh:      {mass: 6.45, length: 0.4165, radius: 0.06, com: 0.5, inertia: cylinder, fall_contact: true}
  l_thigh:      {mass: 6.45, length: 0.4165, radius: 0.06, com: 0.5, inertia: cylinder, fall_contact: true}
  r_shank:      {mass: 3.0, length: 0.4182, radius: 0.045, com: 0.5, inertia: cylinder, fall_contact: true}
  l_shank:      {mass: 3.0, length: 0.4182, radius: 0.045, com: 0.5, inertia: cylinder, fall_contact: true}
  r_foot_rear:  {mass: 0.279, length: 0.08406, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  r_foot_front: {mass: 0.721, length: 0.21709, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  l_foot_rear:  {mass: 0.279, length: 0.08406, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  l_foot_front: {mass: 0.721, length: 0.21709, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}

# Passive limits (thesis 2.2, Fig. 2.4): spring and damper past each limit angle.
joints:
  source:
    abdomen: "thesis 3.4.2 (hinge HAT-pelvis); limits: choice"
    r_hip: "thesis 3.4.2 (hinge pelvis-thigh); limits: choice"
    l_hip: "thesis 3.4.2 (hinge pelvis-thigh); limits: choice"
    r_knee: "thesis 3.4.2 (hinge); extension limit: Taga 1991 (kk, bk, proportional damping); flexion limit: choice"
    l_knee: "thesis 3.4.2 (hinge); extension limit: Taga 1991 (kk, bk, proportional damping); flexion limit: choice"
    r_ankle: "thesis 3.4.2 (hinge shank-foot); limits: choice (neutral 0.662 rad with the foot flat)"
    l_ankle: "thesis 3.4.2 (hinge shank-foot); limits: choice (neutral 0.662 rad with the foot flat)"
    r_foot: "thesis 3.4 (fixed joint between the two parts of the foot)"
    l_foot: "thesis 3.4 (fixed joint between the two parts of the foot)"
  abdomen:
    {type: hinge, body1: hat, at1: bottom, body2: pelvis, at2: top, reaction: true,
     limit: {lower: -0.4, upper: 0.4, k: 500.0, b: 20.0, damping: constant, spring: linear}}
  r_hip:
    {type: hinge, body1: r_thigh, at1: top, body2: pelvis, at2: bottom, reaction: true,
     limit: {lower: -1.3, upper: 0.35, k: 500.0, b: 20.0, damping: constant, spring: linear}}
  l_hip:
    {type: hinge, body1: l_thigh, at1: top, body2: pelvis, at2: bottom, reaction: true,
     limit: {lower: -1.3, upper: 0.35, k: 500.0, b: 20.0, damping: constant, spring: linear}}
  r_knee:
    {type: hinge, body1: r_thigh, at1: bottom, body2: r_shank, at2: top, reaction: true,
     limit: {lower: -2.4, upper: 0.0, k: 10000.0, b: 1000.0, damping: proportional, spring: linear}}
  l_knee:
    {type: hinge, body1: l_thigh, at1: bottom, body2: l_shank, at2: top, reaction: true,
     limit: {lower: -2.4, upper: 0.0, k: 10000.0, b: 1000.0, damping: proportional, spring: linear}}
  r_ankle:
    {type: hinge, body1: r_foot_rear, at1: top, body2: r_shank, at2: bottom, reaction: true,
     limit: {lower: 0.31, upper: 1.16, k: 500.0, b: 10.0, damping: constant, spring: linear}}
  l_ankle:
    {type: hinge, body1: l_foot_rear, at1: top, body2: l_shank, at2: bottom, reaction: true,
     limit: {lower: 0.31, upper: 1.16, k: 500.0, b: 10.0, damping: constant, spring: linear}}
  r_foot: {type: fixed, body1: r_foot_rear, at1: top, body2: r_foot_front, at2: top, reaction: true}
  l_foot: {type: fixed, body1: l_foot_rear, at1: top, body2: l_foot_front, at2: top, reaction: true}

contacts:
  source: "thesis 2.2 (the ground acts only at heels and toes); sphere radius: choice"
  r_heel: {segment: r_foot_rear, at: bottom, radius: 0.01, foot: right}
  r_toe:  {segment: r_foot_front, at: bottom, radius: 0.01, foot: right}
  l_heel: {segment: l_foot_rear, at: bottom, radius: 0.01, foot: left}
  l_toe:  {segment: l_foot_front, at: bottom, radius: 0.01, foot: left}

feet:
  source: "choice: the ankles decide which foot is in front (s_r, s_l of eq. 4.3)"
  right: {segment: r_shank, at: bottom}
  left: {segment: l_shank, at: bottom}

# Neurons (MODEL.md layout): 1-2 abdomen flexor/extensor, 3-4 right hip, 5-6 left hip, 7-8
# right knee, 9-10 left knee, 11-12 right ankle, 13-14 left ankle.
neurons:
  source:
    names: "choice (MODEL.md's layout)"
    tau: "Taga 1991 (0.05 s hips, 0.025 s knees and ankles); abdomen: choice (the faster pair, thesis 4.1: it oscillates at twice the frequency)"
    tau_prime: "Taga 1991 (0.6 s hips, 0.3 s knees and ankles); abdomen: choice"
    beta: "Taga 1991"
    u0: "Taga 1991 (the 1991 walker's u0 = 5.5)"
    feedback_scale: "choice: 1, the robustness experiments change it"
    initial: "Taga 1991 (u = v = 0)"
  names: [abd_f, abd_e, rhip_f, rhip_e, lhip_f, lhip_e, rknee_f, rknee_e, lknee_f, lknee_e,
          rank_f, rank_e, lank_f, lank_e]
  tau: [0.025, 0.025, 0.05, 0.05, 0.05, 0.05, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025, 0.025]
  tau_prime: [0.3, 0.3, 0.6, 0.6, 0.6, 0.6, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]
  beta: 2.5
  u0: 5.5
  feedback_scale: 1.0
  w0:
    source: "Taga 1991 (flexor-extensor -2, right-left hips -1, hip to knee and ankle extensors -1; entry [to, from, weight]); abdomen pair: Taga 1991's flexor-extensor -2 (MODEL.md); hips to abdomen: choice (one burst per hip swing gives twice the stride frequency, thesis 4.1)"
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
    source: "choice (MODEL.md: w^k enable state-specific couplings; swing knee flexor driven by the stance hip extensor in single support); values to be calibrated"
    sg2: {entries: [[lknee_f, rhip_e, 0.5]]}
    sg3: {entries: [[lknee_f, rhip_e, 0.5]]}
    sg5: {entries: [[rknee_f, lhip_e, 0.5]]}
    sg6: {entries: [[rknee_f, lhip_e, 0.5]]}
  initial: {u: 0.0, v: 0.0}

feedback:
  # abdomen: keep the HAT upright (stretch reflex; HAT angle > pi/2 leans forward)
  - {neuron: abd_f, gain: -2.0, feature: angle, segment: hat, ref: 1.5707963267948966}
  - {neuron: abd_e, gain: 2.0, feature: angle, segment: hat, ref: 1.5707963267948966}
  # hips (Feed1-Feed4 of Taga 1991)
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_f, gain: -1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rhip_f, gain: 1.5, feature: const, gate: {contact: left}}
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_e, gain: 1.0, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rhip_e, gain: 1.5, feature: const, gate: {contact: left}}
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_f, gain: -1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lhip_f, gain: 1.5, feature: const, gate: {contact: right}}
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_e, gain: 1.0, feature: angle, segment: r_thigh, ref: 1.5707963267948966}
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lhip_e, gain: 1.5, feature: const, gate: {contact: right}}
  # the global angle at the hip oscillators of the stance leg (the 1995 addition)
  - {neuron: rhip_f, gain: 0.5, feature: phi, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rhip_e, gain: -0.5, feature: phi, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lhip_f, gain: 0.5, feature: phi, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lhip_e, gain: -0.5, feature: phi, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rhip_e, gain: 0.2, feature: dphi, gate: {contact: right}}
  - {neuron: lhip_e, gain: 0.2, feature: dphi, gate: {contact: left}}
  # knees (Feed5-Feed8 of Taga 1991)
  - {neuron: rknee_f, gain: -3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rknee_e, gain: 3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lknee_f, gain: -3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lknee_e, gain: 3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  # ankles (Feed9-Feed12 of Taga 1991)
  - {neuron: rank_f, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rank_f, gain: -3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rank_f, gain: -1.5, feature: angular_velocity, segment: r_shank, gate: {contact: right}}
  - {neuron: rank_e, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: rank_e, gain: 3.0, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: rank_e, gain: 1.5, feature: angular_velocity, segment: r_shank, gate: {contact: right}}
  - {neuron: lank_f, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lank_f, gain: -3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lank_f, gain: -1.5, feature: angular_velocity, segment: l_shank, gate: {contact: left}}
  - {neuron: lank_e, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {contact: left}}
  - {neuron: lank_e, gain: 3.0, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {contact: right}}
  - {neuron: lank_e, gain: 1.5, feature: angular_velocity, segment: l_shank, gate: {contact: left}}
  # the global angle and its rate at the swing leg's hip flexor, which places the foot
  - {neuron: rhip_f, gain: 0.0, feature: phi, ref: 1.5707963267948966, gate: {no_contact: right}}
  - {neuron: rhip_f, gain: 0.0, feature: dphi, gate: {no_contact: right}}
  - {neuron: lhip_f, gain: 0.0, feature: phi, ref: 1.5707963267948966, gate: {no_contact: left}}
  - {neuron: lhip_f, gain: 0.0, feature: dphi, gate: {no_contact: left}}

# Rhythmic force controller (thesis 2.5): muscles 1-14 one-joint, 15-20 two-joint (MODEL.md).
# Muscles 1 and 2 act at the abdomen (thesis 4.1: rectus abdominis, erector spinae).
muscles:
  source:
    m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated)"
    m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated)"
    m03_r_hip_flexor: "Taga 1991 (p_hf = 15)"
    m04_r_hip_extensor: "Taga 1991 (p_he = 85)"
    m05_l_hip_flexor: "Taga 1991 (p_hf = 15)"
    m06_l_hip_extensor: "Taga 1991 (p_he = 85)"
    m07_r_knee_flexor: "Taga 1991 (p_kf = 15)"
    m08_r_knee_extensor: "Taga 1991 (p_ke = 15)"
    m09_l_knee_flexor: "Taga 1991 (p_kf = 15)"
    m10_l_knee_extensor: "Taga 1991 (p_ke = 15)"
    m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground)"
    m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground)"
    m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground)"
    m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground)"
    m15_r_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated)"
    m16_l_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated)"
    m17_r_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated)"
    m18_l_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated)"
    m19_r_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated)"
    m20_l_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated)"
  m01_rectus_abdominis: {joints: {abdomen: 1}, terms: [{neuron: abd_f, gain: 20.0}]}
  m02_erector_spinae:   {joints: {abdomen: -1}, terms: [{neuron: abd_e, gain: 20.0}]}
  m03_r_hip_flexor:     {joints: {r_hip: -1}, terms: [{neuron: rhip_f, gain: 15.0}]}
  m04_r_hip_extensor:   {joints: {r_hip: 1}, terms: [{neuron: rhip_e, gain: 85.0}]}
  m05_l_hip_flexor:     {joints: {l_hip: -1}, terms: [{neuron: lhip_f, gain: 15.0}]}
  m06_l_hip_extensor:   {joints: {l_hip: 1}, terms: [{neuron: lhip_e, gain: 85.0}]}
  m07_r_knee_flexor:    {joints: {r_knee: -1}, terms: [{neuron: rknee_f, gain: 15.0}]}
  m08_r_knee_extensor:  {joints: {r_knee: 1}, terms: [{neuron: rknee_e, gain: 15.0}]}
  m09_l_knee_flexor:    {joints: {l_knee: -1}, terms: [{neuron: lknee_f, gain: 15.0}]}
  m10_l_knee_extensor:  {joints: {l_knee: 1}, terms: [{neuron: lknee_e, gain: 15.0}]}
  m11_r_ankle_flexor:   {joints: {r_ankle: -1}, terms: [{neuron: rank_f, gain: 10.0, gate: {contact: right}}]}
  m12_r_ankle_extensor: {joints: {r_ankle: 1}, terms: [{neuron: rank_e, gain: 124.0, gate: {contact: right}}]}
  m13_l_ankle_flexor:   {joints: {l_ankle: -1}, terms: [{neuron: lank_f, gain: 10.0, gate: {contact: left}}]}
  m14_l_ankle_extensor: {joints: {l_ankle: 1}, terms: [{neuron: lank_e, gain: 124.0, gate: {contact: left}}]}
  m15_r_rectus_femoris: {joints: {r_hip: -1, r_knee: 1}, terms: [{neuron: rhip_f, gain_per_state: [0, 0, 0, 0, 0, 0]}]}
  m16_l_rectus_femoris: {joints: {l_hip: -1, l_knee: 1}, terms: [{neuron: lhip_f, gain_per_state: [0, 0, 0, 0, 0, 0]}]}
  m17_r_hamstrings:     {joints: {r_hip: 1, r_knee: -1}, terms: [{neuron: rhip_e, gain_per_state: [0, 0, 0, 0, 0, 0]}]}
  m18_l_hamstrings:     {joints: {l_hip: 1, l_knee: -1}, terms: [{neuron: lhip_e, gain_per_state: [0, 0, 0, 0, 0, 0]}]}
  m19_r_gastrocnemius:  {joints: {r_knee: -1, r_ankle: 1}, terms: [{neuron: rank_e, gain_per_state: [0, 0, 0, 0, 0, 0]}]}
  m20_l_gastrocnemius:  {joints: {l_knee: -1, l_ankle: 1}, terms: [{neuron: lank_e, gain_per_state: [0, 0, 0, 0, 0, 0]}]}

# Impedance controller (thesis 2.5): trunk upright always; the stance hip keeps the pelvis
# upright while its foot is down (right sg1-sg4, left sg4-sg6 and sg1); stance knee (sg1-sg3
# right, sg4-sg6 left, without the push-off) and ankle stiffness; swing knee damping.
impedance:
  - {joint: abdomen, angle: segment, segment: hat, k: 200.0, b: 20.0, set: 1.5707963267948966, damping: constant}
  - {joint: r_hip, angle: segment, segment: pelvis, k: 300.0, b: 30.0, set: 1.5707963267948966, damping: constant, gate: {states: [1, 2, 3, 4]}}
  - {joint: l_hip, angle: segment, segment: pelvis, k: 300.0, b: 30.0, set: 1.5707963267948966, damping: constant, gate: {states: [4, 5, 6, 1]}}
  - {joint: r_knee, angle: joint, k: 100.0, b: 10.0, set: -0.1, damping: constant, gate: {states: [1, 2, 3]}}
  - {joint: l_knee, angle: joint, k: 100.0, b: 10.0, set: -0.1, damping: constant, gate: {states: [4, 5, 6]}}
  - {joint: r_ankle, angle: joint, k: 100.0, b: 5.0, set: 0.6621, damping: constant, gate: {states: [1, 2, 3, 4]}}
  - {joint: l_ankle, angle: joint, k: 100.0, b: 5.0, set: 0.6621, damping: constant, gate: {states: [4, 5, 6, 1]}}
  - {joint: r_knee, angle: joint, k: 0.0, b: 5.0, set: 0.0, damping: constant, gate: {states: [5, 6]}}
  - {joint: l_knee, angle: joint, k: 0.0, b: 5.0, set: 0.0, damping: constant, gate: {states: [2, 3]}}

global_angle:
  source: {rate: "choice: the angular velocity of the centre of gravity about the centre of pressure (matches the thesis's positive means of dPhi/dt, 4.5)",
           rate_filter_tau: "choice: unfiltered", sensed: "thesis 4.1 (the measured global angle)",
           per_state_from: "choice (thesis 4.5 switches at 2 s: params/scenarios/no-global-angle.yaml)",
           per_state: "thesis 4.5 (mean Phi and dPhi/dt per state, symmetric states averaged)"}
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
    forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice"
    stance_hold: "thesis 3.7.2 (a force on the stance foot during swing until t = 1.3 s); magnitude, direction and point: choice"
  forces:
    - {segment: l_shank, at: com, force: [1118.0, 0.0], start: 0.0, duration: 0.065}
  stance_hold: {enabled: true, force: [0.0, -300.0], until: 1.3, at: {right: r_heel, left: l_heel}}

initial:
  source:
    root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s (the 1991 walker's start)"
    angles: "Taga 1991's posture for the legs (0.45 pi right, 0.57 pi left: 'Taga-like', thesis 4.1); HAT and pelvis upright and feet flat: choice"
    angular_velocities: "choice (at rest)"
  root: {segment: pelvis, at: bottom, position: [0.0, 0.90072], velocity: [0.9, 0.0]}
  angles: {hat: 1.5707963267948966, pelvis: 1.5707963267948966,
           r_thigh: 1.4137166941154069, r_shank: 1.4137166941154069,
           l_thigh: 1.7907078125461, l_shank: 1.7907078125461,
           r_foot_rear: 2.2329037, r_foot_front: 0.3103593, l_foot_rear: 2.2329037, l_foot_front: 0.3103593}
  angular_velocities: {hat: 0.0, pelvis: 0.0, r_thigh: 0.0, r_shank: 0.0, l_thigh: 0.0, l_shank: 0.0,
                       r_foot_rear: 0.0, r_foot_front: 0.0, l_foot_rear: 0.0, l_foot_front: 0.0}

outcome:
  source: "choice: the fall rule and measures of c/README.md"
  fall: {height_segment: hat, height_fraction: 0.7, tilt_segment: hat, tilt_max: 0.8}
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
    settle_time: 4.0
    debounce: 0.02
    last_cycles: 5
    min_speed: 0.1
    after_settle: 2.0
    hold_time: 10.0
    stable_rule: horizon
    horizon: 30.0

run:
  source: {duration: "thesis 4.1 (10 s runs)", trace_every: "choice"}
  duration: 10.0
  trace_every: 0.01
