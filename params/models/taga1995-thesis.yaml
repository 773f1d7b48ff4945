# Taga 1995 as the thesis implemented it in ODE: J. Morago Guijarro, "Simulation of Biped Walking:
# Implementing Taga's Model in PyODE" (KTH/UPM 2008). This file extends the published model
# (taga1995-published.yaml) with exactly the thesis's documented deviations, each named with its
# section; everything else is Taga's as printed.
#   3.4    two-segment feet joined by a fixed joint; links as cylinders; the knee restrictions
#          altered (the thesis gives no values: the project's earlier thesis walkers' knee stop,
#          Taga 1991's kk, bk, named as a choice)
#   3.4.2  ODE's temporary contact joints at heel and toe as the foot-ground joints (their
#          softness from Taga's k_g, b_g: a choice, the thesis gives none)
#   3.6.1  gravity as a force on each body (the `setGravity` switch: world), the 0.9/0.1 angular
#          velocity filter (eq. 3.2), the 3 kg shanks and 1 kg feet (Taga's)
#   3.7    the start-up corrections: 1118 N on the left shank for 65 ms, a force on the stance foot
#          until 1.3 s
#   3.3, 4.1  the neurons by Euler with sub-steps; dt 0.13 ms; g = 9.81 (4.4.2: 15 kg = 147.15 N)
#
# The feet: each foot's two parts run from the ankle to Taga's heel and toe (the corners of his
# triangle, App. J (a) l_f1-3, alpha1-2); the rear part keeps the foot's name (r_foot, l_foot),
# its angle is Taga's foot angle plus the triangle's fixed 1.2395045456662894 rad, so the ankle limits and the
# foot-angle reference of S11/S13 are Taga's shifted by it (the thesis estimated a reference, 4.1.2,
# without giving it). Mass split by length: choice.

extends: taga1995-published.yaml

model:
  name: taga1995-thesis
  description: Taga 1995 as published with the thesis's ODE deviations (two-part feet, cylinders, contact joints, filter, corrections)

world:
  source: {g: "thesis 4.4.2 (15 kg = 147.15 N: g = 9.81)", gravity: "thesis 3.6.1 (gravity as forces on each body instead of setGravity)"}
  g: 9.81
  gravity: per_body
  ground:
    source: {model: "thesis 3.4.2 (temporary ODE contact joints at heel and toe, made each step)",
             k: "choice: Taga 1995 App. J (a) k_g as the contact joints' spring (ERP, CFM)",
             b: "choice: Taga 1995 App. J (a) b_g as their damper", mu: "choice: Coulomb friction 1.0",
             ramp: "thesis 3.4.2 (none: the contact joints)", vertical: "thesis 3.4.2 (none: the contact joints)"}
    model: ode_contact
    k: 30000.0
    b: 1000.0
    mu: 1.0
    ramp: 0.0
    vertical: touchdown

numerics:
  source: {dt: "thesis 4.1 (0.13 ms)", cpg_integrator: "thesis 3.3 (explicit Euler)",
           cpg_substeps: "thesis 3.3 ('several' CPG steps per physics step): choice 5",
           fixed_joints: "thesis 3.4 (the foot's two parts joined by an ODE fixed joint)",
           angular_velocity_filter: "thesis 3.6.1, eq. 3.2 (0.9/0.1 on the bodies' angular velocities)"}
  dt: 1.3e-4
  fixed_joints: joint
  cpg_integrator: euler
  cpg_substeps: 5
  angular_velocity_filter: {mode: bodies, alpha: 0.9}

segments:
  source:
    hat: "Taga 1995 App. J (a) m_H, l_H1 + l_H2, the off-centre com; inertia: thesis 3.4 (cylinder); radius: choice"
    pelvis: "Taga 1995 App. J (a) m_p, 2 l_p; inertia: thesis 3.4 (cylinder); radius: choice"
    r_thigh: "Taga 1995 App. J (a) m_t, 2 l_t; inertia: thesis 3.4 (cylinder); radius: choice"
    l_thigh: "Taga 1995 App. J (a) m_t, 2 l_t; inertia: thesis 3.4 (cylinder); radius: choice"
    r_shank: "Taga 1995 App. J (a) m_s, 2 l_s; inertia: thesis 3.4 (cylinder); radius: choice"
    l_shank: "Taga 1995 App. J (a) m_s, 2 l_s; inertia: thesis 3.4 (cylinder); radius: choice"
    r_foot: "thesis 3.4 (the foot's rear part, ankle -> heel: Taga 1995 App. J (a) l_f1, l_f2, alpha1); mass: m_f split by length (choice); inertia: thesis 3.4 (cylinder)"
    l_foot: "thesis 3.4 (the foot's rear part, ankle -> heel: Taga 1995 App. J (a) l_f1, l_f2, alpha1); mass: m_f split by length (choice); inertia: thesis 3.4 (cylinder)"
    r_foot_front: "thesis 3.4 (the foot's front part, ankle -> toe: Taga 1995 App. J (a) l_f1, l_f3, alpha2); mass: m_f split by length (choice); inertia: thesis 3.4 (cylinder)"
    l_foot_front: "thesis 3.4 (the foot's front part, ankle -> toe: Taga 1995 App. J (a) l_f1, l_f3, alpha2); mass: m_f split by length (choice); inertia: thesis 3.4 (cylinder)"
  hat: {inertia: cylinder}
  pelvis: {inertia: cylinder}
  r_thigh: {inertia: cylinder}
  l_thigh: {inertia: cylinder}
  r_shank: {inertia: cylinder}
  l_shank: {inertia: cylinder}
  r_foot: {mass: 0.4132903590949195, length: 0.11917215140598872, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  l_foot: {mass: 0.4132903590949195, length: 0.11917215140598872, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  r_foot_front: {mass: 0.5867096409050805, length: 0.16917754943621918, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}
  l_foot_front: {mass: 0.5867096409050805, length: 0.16917754943621918, radius: 0.02, com: 0.5, inertia: cylinder, fall_contact: false}

joints:
  source:
    r_knee: "thesis 3.4 (knee restrictions altered; values not given): choice, Taga 1991's knee stop (kk, bk x excess) at full extension, flexion limit 2.4 rad; viscosity Taga 1995 App. J (a) b2"
    l_knee: "thesis 3.4 (knee restrictions altered; values not given): choice, Taga 1991's knee stop (kk, bk x excess) at full extension, flexion limit 2.4 rad; viscosity Taga 1995 App. J (a) b2"
    r_ankle: "Taga 1995 App. J (a) eq. 12 on the rear part's angle (Taga's foot angle + 1.2395045456662894): dorsiflexion 2 pi/9, plantarflexion 5 pi/18 from 0.5760, k1, b3 x excess, viscosity b2"
    l_ankle: "Taga 1995 App. J (a) eq. 12 on the rear part's angle (Taga's foot angle + 1.2395045456662894): dorsiflexion 2 pi/9, plantarflexion 5 pi/18 from 0.5760, k1, b3 x excess, viscosity b2"
    r_foot_fix: "thesis 3.4 (fixed joint between the two parts of the foot)"
    l_foot_fix: "thesis 3.4 (fixed joint between the two parts of the foot)"
  r_knee:
    limit: {lower: -2.4, upper: 0.0, k: 10000.0, b: 1000.0, k_upper: 10000.0, b_upper: 1000.0}
  l_knee:
    limit: {lower: -2.4, upper: 0.0, k: 10000.0, b: 1000.0, k_upper: 10000.0, b_upper: 1000.0}
  r_ankle:
    limit: {lower: -0.03462715513144232, upper: 1.5361691716634542}
  l_ankle:
    limit: {lower: -0.03462715513144232, upper: 1.5361691716634542}
  r_foot_fix: {type: fixed, body1: r_foot, at1: top, body2: r_foot_front, at2: top, reaction: true}
  l_foot_fix: {type: fixed, body1: l_foot, at1: top, body2: l_foot_front, at2: top, reaction: true}

contacts:
  source: "thesis 2.2, 3.4.2 (the ground acts at heels and toes: the bottom ends of the foot's two parts); sphere radius: choice"
  r_heel: {segment: r_foot, at: bottom, along: 0.0, across: 0.0, radius: 0.01, foot: right}
  r_toe:  {segment: r_foot_front, at: bottom, along: 0.0, across: 0.0, radius: 0.01, foot: right}
  l_heel: {segment: l_foot, at: bottom, along: 0.0, across: 0.0, radius: 0.01, foot: left}
  l_toe:  {segment: l_foot_front, at: bottom, along: 0.0, across: 0.0, radius: 0.01, foot: left}

feet:
  source: "Taga 1995 App. J eq. 25 (the heels decide which foot is in front)"
  right: {segment: r_foot, at: bottom, along: 0.0, across: 0.0}
  left: {segment: l_foot, at: bottom, along: 0.0, across: 0.0}

corrections:
  source:
    forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice"
    stance_hold: "thesis 3.7.2 (a force on the stance foot during swing until t = 1.3 s); magnitude, direction and point: choice (the project's earlier thesis walkers)"
  forces:
    - {segment: l_shank, at: com, force: [1118.0, 0.0], start: 0.0, duration: 0.065}
  stance_hold: {enabled: true, force: [0.0, -300.0], until: 1.3, at: {right: r_heel, left: l_heel}}

initial:
  source:
    angles: "Taga 1995 App. K theta1..8 (thesis 4.1: the same as Taga's), each foot's two parts at theta7/8 + 1.2395045456662894 and -0.3914329650256367"
    angular_velocities: "Taga 1995 App. K (both parts of a foot turn with it)"
  angles: {r_foot: 1.7825045456662894, r_foot_front: 0.15156703497436336, l_foot: 2.223504545666289, l_foot_front: 0.5925670349743632}
  angular_velocities: {r_foot_front: -8.0, l_foot_front: 0.0}

set:
  source: "Taga 1995 App. J (e) q6 reference 0.9948 on the rear part's angle (+ 1.2395045456662894 rad, the triangle's fixed angle)"
  feedback.18.ref: 2.2343045456662893
  feedback.19.ref: 2.2343045456662893
  feedback.44.ref: 2.2343045456662893
  feedback.45.ref: 2.2343045456662893
