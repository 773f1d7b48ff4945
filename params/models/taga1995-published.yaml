# Taga's 1995 model as published: G. Taga, "A model of the neuro-musculo-skeletal system for
# human locomotion. I. Emergence of basic gait", Biol. Cybern. 73:97-111 (1995), Appendix J
# (every parameter) and K (the initial state), as params/sources/PUBLISHED.md gives them (read
# from the paper and cross-read against a public re-implementation; published.json beside it).
# Every value cites its symbol: `Taga 1995 App. J (x) sym`. Where the paper is open or misprinted
# the reading is PUBLISHED.md's (3, 5) and says so. What ODE needs and Taga has not (a collision
# radius, the step, the Euler sub-steps of the neurons) is a `choice`, named as one.
#
# Body: Taga's eight segments; each foot is one rigid triangle (App. J (a): l_f1 from the ankle to
# its centre of mass along the segment's axis, heel and toe at l_f2, l_f3 from it at the angles
# alpha1, alpha2), here a segment from the ankle to twice l_f1 (its centre of mass at l_f1, so the
# foot's angle is the ankle->COM line of PUBLISHED.md 1.1) with its heel and toe as contact points
# off that axis. The ground is Taga's (eq. 11): a spring and damper at each heel and toe, anchored
# at the point's touchdown, ramped in over the first 1 cm, damping only while compressing.
#
# The project's conventions (README): angles as Taga's (clockwise from the forward horizontal,
# pi/2 vertical); joint angle = angle(body1) - angle(body2); a positive joint torque turns body1
# clockwise. So the hip, knee and ankle torques here are Taga's extension-positive ones, and the
# trunk (abdomen, body1 the HAT) is minus Taga's T_a1. In joint angles: trunk phi_T = abdomen;
# hip phi_H = -r_hip; knee phi_K = -r_knee; ankle phi_A = -r_ankle - 0.5760.
#
# Neurons 1-14 in Taga's order (odd flexors): trunk, R hip, L hip, R knee, L knee, R ankle,
# L ankle. Muscles keep the project's names; Taga's numbers (Fig. 4B) in each source.
# The thesis's walker (taga1995-thesis.yaml) extends this file with the thesis's deviations.

model:
  name: taga1995-published
  description: Taga 1995 Part I exactly as published (App. J, K), on ODE with Taga's spring ground

world:
  source: {g: "Taga 1995 App. J (a) g = 9.8", slope: "Taga 1995 (level ground, Part I)",
           gravity: "choice: ODE's world gravity (the same force on every body as Taga's equations of motion)"}
  g: 9.8
  slope: 0.0
  gravity: world
  ground:
    source: {model: "Taga 1995 App. J (a) eq. 11 (springs and dampers at heels and toes, anchored at the touchdown point; reading: the anchor is the point's x when it first goes below y = 0, PUBLISHED.md 5)",
             k: "Taga 1995 App. J (a) k_g", b: "Taga 1995 App. J (a) b_g",
             mu: "choice: unused by the spring ground (Taga has no friction coefficient: the horizontal spring holds the point)",
             ramp: "Taga 1995 App. J (a) eq. 11 (the gate: 100 d over the first 0.01 m of penetration d)",
             vertical: "Taga 1995 App. J (a) eq. 11 (F_y = -k_g (y - y_g), y_g = 0 on level ground)"}
    model: spring
    k: 30000.0
    b: 1000.0
    mu: 1.0
    ramp: 0.01
    vertical: ground

numerics:
  source: {dt: "Taga 1995 App. J (numerics: 0.25 ms; Taga's integrator is RK-Gill on the reduced equations, PUBLISHED.md 1.9, here ODE steps the bodies)",
           stepper: "choice: ODE's dWorldStep", fixed_joints: "choice: merge (this body has no fixed joint)",
           planar: "choice: each hinge a ball joint with the bodies projected back onto the sagittal plane (the project's default, bench/RESULTS.md)",
           quickstep_iterations: "choice: unused by dWorldStep",
           cpg_integrator: "choice: explicit Euler with sub-steps (Taga integrates the neurons with the bodies, RK-Gill)",
           cpg_shadow: "choice: off", cpg_substeps: "choice: 5 Euler steps of 50 us per physics step (tau >= 31 ms)",
           cvode: "choice", v_update: "Taga 1995 App. J (b) eq. 1: tau' in the v equation (the appendix misprints the second tau' as tau, PUBLISHED.md 1.4)",
           angular_velocity_filter: "choice: off (the 0.9/0.1 filter is the thesis's, 3.6.1)"}
  dt: 2.5e-4
  stepper: world_step
  fixed_joints: merge
  planar: ball_projection
  quickstep_iterations: 20
  cpg_integrator: euler
  cpg_shadow: "off"
  cpg_substeps: 5
  cvode: {rtol: 1.0e-8, atol: 1.0e-10, linear_solver: dense}
  v_update: tau_prime
  angular_velocity_filter: {mode: "off", alpha: 0.9}
segments:
  source:
    hat: "Taga 1995 App. J (a): m_H, length l_H1 + l_H2, com l_H1 / (l_H1 + l_H2) from the top (the off-centre HAT), I_H; radius: choice (collision shape)"
    pelvis: "Taga 1995 App. J (a): m_p, length 2 l_p, I_p; com: the centre (Taga's chain, PUBLISHED.md 1.1); radius: choice"
    r_thigh: "Taga 1995 App. J (a): m_t, length 2 l_t, I_t, com at the centre; radius: choice"
    l_thigh: "Taga 1995 App. J (a): m_t, length 2 l_t, I_t, com at the centre; radius: choice"
    r_shank: "Taga 1995 App. J (a): m_s, length 2 l_s, I_s, com at the centre; radius: choice"
    l_shank: "Taga 1995 App. J (a): m_s, length 2 l_s, I_s, com at the centre; radius: choice"
    r_foot: "Taga 1995 App. J (a): m_f, I_f; the ankle->COM line of length l_f1 is the first half of the segment (length 2 l_f1, com 0.5: choice of drawing); radius: choice"
    l_foot: "Taga 1995 App. J (a): m_f, I_f; the ankle->COM line of length l_f1 is the first half of the segment (length 2 l_f1, com 0.5: choice of drawing); radius: choice"
  hat:     {mass: 38.0, length: 0.7, radius: 0.12, com: 0.5714285714285715, inertia: 1.1399, fall_contact: true}
  pelvis:  {mass: 10.0, length: 0.2, radius: 0.12, com: 0.5, inertia: 0.05, fall_contact: true}
  r_thigh: {mass: 7.0, length: 0.4, radius: 0.06, com: 0.5, inertia: 0.0933, fall_contact: true}
  l_thigh: {mass: 7.0, length: 0.4, radius: 0.06, com: 0.5, inertia: 0.0933, fall_contact: true}
  r_shank: {mass: 3.0, length: 0.4, radius: 0.045, com: 0.5, inertia: 0.0399, fall_contact: true}
  l_shank: {mass: 3.0, length: 0.4, radius: 0.045, com: 0.5, inertia: 0.0399, fall_contact: true}
  r_foot:  {mass: 1.0, length: 0.16, radius: 0.02, com: 0.5, inertia: 0.0032, fall_contact: false}
  l_foot:  {mass: 1.0, length: 0.16, radius: 0.02, com: 0.5, inertia: 0.0032, fall_contact: false}
# Passive torques (App. J (a) eq. 12): always-on viscosity b1 (trunk) / b2 (others); past each
# limit a spring k1 (k2 at the hips) and a damper b3 (b4 at knee hyperextension) times the excess.
joints:
  source:
    abdomen: "Taga 1995 App. J (a) eq. 12: viscosity b1; limits 7 pi/18 flexion (upper) and pi/9 extension (lower, -pi/9) of phi_T = theta1 - theta2, spring k1, damper b3 x excess"
    r_hip: "Taga 1995 App. J (a) eq. 12: viscosity b2; flexion pi/2 (phi_H = -angle: lower -pi/2), extension pi/9 (upper), spring k2, damper b3 x excess"
    l_hip: "Taga 1995 App. J (a) eq. 12: viscosity b2; flexion pi/2 (phi_H = -angle: lower -pi/2), extension pi/9 (upper), spring k2, damper b3 x excess"
    r_knee: "Taga 1995 App. J (a) eq. 12 (right-knee flexion spring read +k1, PUBLISHED.md 1.3 (a)): viscosity b2; hyperextension (phi_K < 0: upper 0) spring k1, damper b4 x excess; flexion 5 pi/6 (lower) spring k1, damper b3 x excess"
    l_knee: "Taga 1995 App. J (a) eq. 12: viscosity b2; hyperextension (phi_K < 0: upper 0) spring k1, damper b4 x excess; flexion 5 pi/6 (lower) spring k1, damper b3 x excess"
    r_ankle: "Taga 1995 App. J (a) eq. 12: viscosity b2; dorsiflexion 2 pi/9 and plantarflexion 5 pi/18 from the neutral 0.5760 (phi_A = -angle - 0.5760: lower -(0.576 + 2 pi/9), upper 5 pi/18 - 0.576), spring k1, damper b3 x excess"
    l_ankle: "Taga 1995 App. J (a) eq. 12 (the last term's argument read '- theta6 + theta8', PUBLISHED.md 1.3 (b)): viscosity b2; dorsiflexion 2 pi/9 and plantarflexion 5 pi/18 from the neutral 0.5760, spring k1, damper b3 x excess"
  abdomen:
    {type: hinge, body1: hat, at1: bottom, body2: pelvis, at2: top, reaction: true, viscosity: 10.0,
     limit: {lower: -0.3490658503988659, upper: 1.2217304763960306, k: 1000.0, b: 100.0, damping: proportional, spring: linear}}
  r_hip:
    {type: hinge, body1: r_thigh, at1: top, body2: pelvis, at2: bottom, reaction: true, viscosity: 1.0,
     limit: {lower: -1.5707963267948966, upper: 0.3490658503988659, k: 500.0, b: 100.0, damping: proportional, spring: linear}}
  l_hip:
    {type: hinge, body1: l_thigh, at1: top, body2: pelvis, at2: bottom, reaction: true, viscosity: 1.0,
     limit: {lower: -1.5707963267948966, upper: 0.3490658503988659, k: 500.0, b: 100.0, damping: proportional, spring: linear}}
  r_knee:
    {type: hinge, body1: r_thigh, at1: bottom, body2: r_shank, at2: top, reaction: true, viscosity: 1.0,
     limit: {lower: -2.6179938779914944, upper: 0.0, k: 1000.0, b: 100.0, k_upper: 1000.0, b_upper: 1000.0, damping: proportional, spring: linear}}
  l_knee:
    {type: hinge, body1: l_thigh, at1: bottom, body2: l_shank, at2: top, reaction: true, viscosity: 1.0,
     limit: {lower: -2.6179938779914944, upper: 0.0, k: 1000.0, b: 100.0, k_upper: 1000.0, b_upper: 1000.0, damping: proportional, spring: linear}}
  r_ankle:
    {type: hinge, body1: r_foot, at1: top, body2: r_shank, at2: bottom, reaction: true, viscosity: 1.0,
     limit: {lower: -1.2741317007977317, upper: 0.2966646259971648, k: 1000.0, b: 100.0, damping: proportional, spring: linear}}
  l_ankle:
    {type: hinge, body1: l_foot, at1: top, body2: l_shank, at2: bottom, reaction: true, viscosity: 1.0,
     limit: {lower: -1.2741317007977317, upper: 0.2966646259971648, k: 1000.0, b: 100.0, damping: proportional, spring: linear}}

# Heel and toe of Taga's triangle (App. J (a)): from the foot's centre of mass, the heel at l_f2 and
# the toe at l_f3 (eq. 11's levers): along the ankle->COM axis -l_f2 cos(alpha1) and -l_f3 cos(alpha2),
# across it -l_f2 sin(alpha1) and +l_f3 sin(alpha2). With the foot flat: heel 0.072 m behind and
# toe 0.140 m ahead of the ankle, 0.095 m below it (PUBLISHED.md 1.1).
contacts:
  source: "Taga 1995 App. J (a) l_f2, l_f3, alpha1, alpha2 (heel and toe of the foot triangle); radius: choice (unused by the spring ground)"
  r_heel: {segment: r_foot, at: com, along: -0.041237489557925645, across: -0.11269192275828811, radius: 0.01, foot: right}
  r_toe:  {segment: r_foot, at: com, along: 0.07638152020777741, across: 0.06454349983343707, radius: 0.01, foot: right}
  l_heel: {segment: l_foot, at: com, along: -0.041237489557925645, across: -0.11269192275828811, radius: 0.01, foot: left}
  l_toe:  {segment: l_foot, at: com, along: 0.07638152020777741, across: 0.06454349983343707, radius: 0.01, foot: left}

feet:
  source: "Taga 1995 App. J eq. 25 (s_r = 1(x_heel,R - x_heel,L): the heels decide which foot is in front)"
  right: {segment: r_foot, at: com, along: -0.041237489557925645, across: -0.11269192275828811}
  left: {segment: l_foot, at: com, along: -0.041237489557925645, across: -0.11269192275828811}
neurons:
  source:
    names: "Taga 1995 App. J (b): neurons 1-14 (odd flexors: trunk, R hip, L hip, R knee, L knee, R ankle, L ankle)"
    tau: "Taga 1995 App. J (b) tau_1 = tau_2 = 1/32 s, tau_3..14 = 1/18 s"
    tau_prime: "Taga 1995 App. J (b) tau'_1 = tau'_2 = 1/2.656 s, tau'_3..14 = 1/1.494 s"
    beta: "Taga 1995 App. J (b) beta"
    u0: "Taga 1995 App. J (b) u_0"
    feedback_scale: "choice: 1, the robustness experiments change it"
    initial: "Taga 1995 App. K (u_1..14; v = 1 for all)"
  names: [abd_f, abd_e, rhip_f, rhip_e, lhip_f, lhip_e, rknee_f, rknee_e, lknee_f, lknee_e, rank_f, rank_e, lank_f, lank_e]
  tau: [0.03125, 0.03125, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
  tau_prime: [0.3765060240963855, 0.3765060240963855, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187, 0.6693440428380187]
  beta: 2.5
  u0: 6.0
  feedback_scale: 1.0
  w0:
    source: "Taga 1995 App. J (c) eq. 27: -2 within each flexor/extensor pair; -1 between the hips (3-5, 4-6) and the knees (7-9, 8-10); -0.2 between the ankles (11-13, 12-14); +1 into the trunk extensor 2 from the hip extensors 4 and 6 (entry [to, from, weight]); no fixed hip->knee/ankle weights"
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
      - [rknee_f, lknee_f, -1.0]
      - [lknee_f, rknee_f, -1.0]
      - [rknee_e, lknee_e, -1.0]
      - [lknee_e, rknee_e, -1.0]
      - [rank_f, lank_f, -0.2]
      - [lank_f, rank_f, -0.2]
      - [rank_e, lank_e, -0.2]
      - [lank_e, rank_e, -0.2]
      - [abd_e, rhip_e, 1.0]
      - [abd_e, lhip_e, 1.0]
  wk:
    source: "Taga 1995 App. J (c) eq. 27, w1 = 0.1, w2 = 0.2: Q_i = sum_k sg_k sum_j wk_ij f(u_j) (thesis eq. 2.2); each of the 28 terms w x (sgA + sgB - sgC) of PUBLISHED.md 1.4's table is an entry +-w in the matrix of each state it names; the hip, knee and ankle extensors get the negative of their flexor's (Q_even = -Q_odd), the trunk pair its own two terms each"
    sg1:
      entries:
        - [rhip_f, rknee_e, -0.1]  # Q3 <- u8 w1 (-sg1-sg2+sg3)
        - [rhip_e, rknee_e, 0.1]  # Q4 = -Q3: u8 w1 (-sg1-sg2+sg3)
        - [rhip_f, rank_f, -0.1]  # Q3 <- u11 w1 (-sg1-sg2+sg5)
        - [rhip_e, rank_f, 0.1]  # Q4 = -Q3: u11 w1 (-sg1-sg2+sg5)
        - [rknee_f, rhip_e, -0.2]  # Q7 <- u4 w2 (-sg1-sg2+sg6)
        - [rknee_e, rhip_e, 0.2]  # Q8 = -Q7: u4 w2 (-sg1-sg2+sg6)
        - [rknee_f, rank_f, -0.1]  # Q7 <- u11 w1 (-sg1-sg2+sg5)
        - [rknee_e, rank_f, 0.1]  # Q8 = -Q7: u11 w1 (-sg1-sg2+sg5)
        - [rank_f, rhip_e, 0.2]  # Q11 <- u4 w2 (sg1+sg2-sg6)
        - [rank_e, rhip_e, -0.2]  # Q12 = -Q11: u4 w2 (sg1+sg2-sg6)
        - [rank_f, rknee_e, 0.1]  # Q11 <- u8 w1 (sg1+sg2-sg3)
        - [rank_e, rknee_e, -0.1]  # Q12 = -Q11: u8 w1 (sg1+sg2-sg3)
        - [lhip_f, lknee_f, 0.1]  # Q5 <- u9 w1 (sg1+sg2-sg3)
        - [lhip_e, lknee_f, -0.1]  # Q6 = -Q5: u9 w1 (sg1+sg2-sg3)
        - [lhip_f, lank_e, 0.1]  # Q5 <- u14 w1 (sg6+sg1-sg3)
        - [lhip_e, lank_e, -0.1]  # Q6 = -Q5: u14 w1 (sg6+sg1-sg3)
        - [lknee_f, lhip_f, 0.2]  # Q9 <- u5 w2 (-sg6+sg1+sg2)
        - [lknee_e, lhip_f, -0.2]  # Q10 = -Q9: u5 w2 (-sg6+sg1+sg2)
        - [lknee_f, lank_e, 0.1]  # Q9 <- u14 w1 (-sg6+sg1+sg3)
        - [lknee_e, lank_e, -0.1]  # Q10 = -Q9: u14 w1 (-sg6+sg1+sg3)
        - [lank_f, lhip_f, -0.2]  # Q13 <- u5 w2 (-sg6-sg1+sg2)
        - [lank_e, lhip_f, 0.2]  # Q14 = -Q13: u5 w2 (-sg6-sg1+sg2)
        - [lank_f, lknee_f, -0.1]  # Q13 <- u9 w1 (-sg1+sg2-sg3)
        - [lank_e, lknee_f, 0.1]  # Q14 = -Q13: u9 w1 (-sg1+sg2-sg3)
    sg2:
      entries:
        - [abd_f, rhip_e, 0.1]  # Q1 <- u4 w1 (sg2)
        - [rhip_f, rknee_e, -0.1]  # Q3 <- u8 w1 (-sg1-sg2+sg3)
        - [rhip_e, rknee_e, 0.1]  # Q4 = -Q3: u8 w1 (-sg1-sg2+sg3)
        - [rhip_f, rank_f, -0.1]  # Q3 <- u11 w1 (-sg1-sg2+sg5)
        - [rhip_e, rank_f, 0.1]  # Q4 = -Q3: u11 w1 (-sg1-sg2+sg5)
        - [rknee_f, rhip_e, -0.2]  # Q7 <- u4 w2 (-sg1-sg2+sg6)
        - [rknee_e, rhip_e, 0.2]  # Q8 = -Q7: u4 w2 (-sg1-sg2+sg6)
        - [rknee_f, rank_f, -0.1]  # Q7 <- u11 w1 (-sg1-sg2+sg5)
        - [rknee_e, rank_f, 0.1]  # Q8 = -Q7: u11 w1 (-sg1-sg2+sg5)
        - [rank_f, rhip_e, 0.2]  # Q11 <- u4 w2 (sg1+sg2-sg6)
        - [rank_e, rhip_e, -0.2]  # Q12 = -Q11: u4 w2 (sg1+sg2-sg6)
        - [rank_f, rknee_e, 0.1]  # Q11 <- u8 w1 (sg1+sg2-sg3)
        - [rank_e, rknee_e, -0.1]  # Q12 = -Q11: u8 w1 (sg1+sg2-sg3)
        - [lhip_f, lknee_f, 0.1]  # Q5 <- u9 w1 (sg1+sg2-sg3)
        - [lhip_e, lknee_f, -0.1]  # Q6 = -Q5: u9 w1 (sg1+sg2-sg3)
        - [lhip_f, lank_f, 0.1]  # Q5 <- u13 w1 (-sg4-sg5+sg2)
        - [lhip_e, lank_f, -0.1]  # Q6 = -Q5: u13 w1 (-sg4-sg5+sg2)
        - [lknee_f, lhip_f, 0.2]  # Q9 <- u5 w2 (-sg6+sg1+sg2)
        - [lknee_e, lhip_f, -0.2]  # Q10 = -Q9: u5 w2 (-sg6+sg1+sg2)
        - [lknee_f, lank_f, 0.1]  # Q9 <- u13 w1 (-sg4-sg5+sg2)
        - [lknee_e, lank_f, -0.1]  # Q10 = -Q9: u13 w1 (-sg4-sg5+sg2)
        - [lank_f, lhip_f, 0.2]  # Q13 <- u5 w2 (-sg6-sg1+sg2)
        - [lank_e, lhip_f, -0.2]  # Q14 = -Q13: u5 w2 (-sg6-sg1+sg2)
        - [lank_f, lknee_f, 0.1]  # Q13 <- u9 w1 (-sg1+sg2-sg3)
        - [lank_e, lknee_f, -0.1]  # Q14 = -Q13: u9 w1 (-sg1+sg2-sg3)
    sg3:
      entries:
        - [abd_e, rhip_f, 0.1]  # Q2 <- u3 w1 (sg3)
        - [rhip_f, rknee_e, 0.1]  # Q3 <- u8 w1 (-sg1-sg2+sg3)
        - [rhip_e, rknee_e, -0.1]  # Q4 = -Q3: u8 w1 (-sg1-sg2+sg3)
        - [rhip_f, rank_e, 0.1]  # Q3 <- u12 w1 (sg3+sg4-sg6)
        - [rhip_e, rank_e, -0.1]  # Q4 = -Q3: u12 w1 (sg3+sg4-sg6)
        - [rknee_f, rhip_f, -0.2]  # Q7 <- u3 w2 (-sg3+sg4+sg5)
        - [rknee_e, rhip_f, 0.2]  # Q8 = -Q7: u3 w2 (-sg3+sg4+sg5)
        - [rknee_f, rank_e, -0.1]  # Q7 <- u12 w1 (-sg3+sg4+sg6)
        - [rknee_e, rank_e, 0.1]  # Q8 = -Q7: u12 w1 (-sg3+sg4+sg6)
        - [rank_f, rhip_f, -0.2]  # Q11 <- u3 w2 (-sg3-sg4+sg5)
        - [rank_e, rhip_f, 0.2]  # Q12 = -Q11: u3 w2 (-sg3-sg4+sg5)
        - [rank_f, rknee_e, -0.1]  # Q11 <- u8 w1 (sg1+sg2-sg3)
        - [rank_e, rknee_e, 0.1]  # Q12 = -Q11: u8 w1 (sg1+sg2-sg3)
        - [lhip_f, lknee_f, -0.1]  # Q5 <- u9 w1 (sg1+sg2-sg3)
        - [lhip_e, lknee_f, 0.1]  # Q6 = -Q5: u9 w1 (sg1+sg2-sg3)
        - [lhip_f, lank_e, -0.1]  # Q5 <- u14 w1 (sg6+sg1-sg3)
        - [lhip_e, lank_e, 0.1]  # Q6 = -Q5: u14 w1 (sg6+sg1-sg3)
        - [lknee_f, lhip_e, 0.2]  # Q9 <- u6 w2 (-sg4-sg5+sg3)
        - [lknee_e, lhip_e, -0.2]  # Q10 = -Q9: u6 w2 (-sg4-sg5+sg3)
        - [lknee_f, lank_e, 0.1]  # Q9 <- u14 w1 (-sg6+sg1+sg3)
        - [lknee_e, lank_e, -0.1]  # Q10 = -Q9: u14 w1 (-sg6+sg1+sg3)
        - [lank_f, lhip_e, -0.2]  # Q13 <- u6 w2 (sg4+sg5-sg3)
        - [lank_e, lhip_e, 0.2]  # Q14 = -Q13: u6 w2 (sg4+sg5-sg3)
        - [lank_f, lknee_f, -0.1]  # Q13 <- u9 w1 (-sg1+sg2-sg3)
        - [lank_e, lknee_f, 0.1]  # Q14 = -Q13: u9 w1 (-sg1+sg2-sg3)
    sg4:
      entries:
        - [rhip_f, rknee_f, 0.1]  # Q3 <- u7 w1 (sg4+sg5-sg6)
        - [rhip_e, rknee_f, -0.1]  # Q4 = -Q3: u7 w1 (sg4+sg5-sg6)
        - [rhip_f, rank_e, 0.1]  # Q3 <- u12 w1 (sg3+sg4-sg6)
        - [rhip_e, rank_e, -0.1]  # Q4 = -Q3: u12 w1 (sg3+sg4-sg6)
        - [rknee_f, rhip_f, 0.2]  # Q7 <- u3 w2 (-sg3+sg4+sg5)
        - [rknee_e, rhip_f, -0.2]  # Q8 = -Q7: u3 w2 (-sg3+sg4+sg5)
        - [rknee_f, rank_e, 0.1]  # Q7 <- u12 w1 (-sg3+sg4+sg6)
        - [rknee_e, rank_e, -0.1]  # Q8 = -Q7: u12 w1 (-sg3+sg4+sg6)
        - [rank_f, rhip_f, -0.2]  # Q11 <- u3 w2 (-sg3-sg4+sg5)
        - [rank_e, rhip_f, 0.2]  # Q12 = -Q11: u3 w2 (-sg3-sg4+sg5)
        - [rank_f, rknee_f, -0.1]  # Q11 <- u7 w1 (-sg4+sg5-sg6)
        - [rank_e, rknee_f, 0.1]  # Q12 = -Q11: u7 w1 (-sg4+sg5-sg6)
        - [lhip_f, lknee_e, -0.1]  # Q5 <- u10 w1 (-sg4-sg5+sg6)
        - [lhip_e, lknee_e, 0.1]  # Q6 = -Q5: u10 w1 (-sg4-sg5+sg6)
        - [lhip_f, lank_f, -0.1]  # Q5 <- u13 w1 (-sg4-sg5+sg2)
        - [lhip_e, lank_f, 0.1]  # Q6 = -Q5: u13 w1 (-sg4-sg5+sg2)
        - [lknee_f, lhip_e, -0.2]  # Q9 <- u6 w2 (-sg4-sg5+sg3)
        - [lknee_e, lhip_e, 0.2]  # Q10 = -Q9: u6 w2 (-sg4-sg5+sg3)
        - [lknee_f, lank_f, -0.1]  # Q9 <- u13 w1 (-sg4-sg5+sg2)
        - [lknee_e, lank_f, 0.1]  # Q10 = -Q9: u13 w1 (-sg4-sg5+sg2)
        - [lank_f, lhip_e, 0.2]  # Q13 <- u6 w2 (sg4+sg5-sg3)
        - [lank_e, lhip_e, -0.2]  # Q14 = -Q13: u6 w2 (sg4+sg5-sg3)
        - [lank_f, lknee_e, 0.1]  # Q13 <- u10 w1 (sg4+sg5-sg6)
        - [lank_e, lknee_e, -0.1]  # Q14 = -Q13: u10 w1 (sg4+sg5-sg6)
    sg5:
      entries:
        - [abd_f, lhip_e, 0.1]  # Q1 <- u6 w1 (sg5)
        - [rhip_f, rknee_f, 0.1]  # Q3 <- u7 w1 (sg4+sg5-sg6)
        - [rhip_e, rknee_f, -0.1]  # Q4 = -Q3: u7 w1 (sg4+sg5-sg6)
        - [rhip_f, rank_f, 0.1]  # Q3 <- u11 w1 (-sg1-sg2+sg5)
        - [rhip_e, rank_f, -0.1]  # Q4 = -Q3: u11 w1 (-sg1-sg2+sg5)
        - [rknee_f, rhip_f, 0.2]  # Q7 <- u3 w2 (-sg3+sg4+sg5)
        - [rknee_e, rhip_f, -0.2]  # Q8 = -Q7: u3 w2 (-sg3+sg4+sg5)
        - [rknee_f, rank_f, 0.1]  # Q7 <- u11 w1 (-sg1-sg2+sg5)
        - [rknee_e, rank_f, -0.1]  # Q8 = -Q7: u11 w1 (-sg1-sg2+sg5)
        - [rank_f, rhip_f, 0.2]  # Q11 <- u3 w2 (-sg3-sg4+sg5)
        - [rank_e, rhip_f, -0.2]  # Q12 = -Q11: u3 w2 (-sg3-sg4+sg5)
        - [rank_f, rknee_f, 0.1]  # Q11 <- u7 w1 (-sg4+sg5-sg6)
        - [rank_e, rknee_f, -0.1]  # Q12 = -Q11: u7 w1 (-sg4+sg5-sg6)
        - [lhip_f, lknee_e, -0.1]  # Q5 <- u10 w1 (-sg4-sg5+sg6)
        - [lhip_e, lknee_e, 0.1]  # Q6 = -Q5: u10 w1 (-sg4-sg5+sg6)
        - [lhip_f, lank_f, -0.1]  # Q5 <- u13 w1 (-sg4-sg5+sg2)
        - [lhip_e, lank_f, 0.1]  # Q6 = -Q5: u13 w1 (-sg4-sg5+sg2)
        - [lknee_f, lhip_e, -0.2]  # Q9 <- u6 w2 (-sg4-sg5+sg3)
        - [lknee_e, lhip_e, 0.2]  # Q10 = -Q9: u6 w2 (-sg4-sg5+sg3)
        - [lknee_f, lank_f, -0.1]  # Q9 <- u13 w1 (-sg4-sg5+sg2)
        - [lknee_e, lank_f, 0.1]  # Q10 = -Q9: u13 w1 (-sg4-sg5+sg2)
        - [lank_f, lhip_e, 0.2]  # Q13 <- u6 w2 (sg4+sg5-sg3)
        - [lank_e, lhip_e, -0.2]  # Q14 = -Q13: u6 w2 (sg4+sg5-sg3)
        - [lank_f, lknee_e, 0.1]  # Q13 <- u10 w1 (sg4+sg5-sg6)
        - [lank_e, lknee_e, -0.1]  # Q14 = -Q13: u10 w1 (sg4+sg5-sg6)
    sg6:
      entries:
        - [abd_e, lhip_f, 0.1]  # Q2 <- u5 w1 (sg6)
        - [rhip_f, rknee_f, -0.1]  # Q3 <- u7 w1 (sg4+sg5-sg6)
        - [rhip_e, rknee_f, 0.1]  # Q4 = -Q3: u7 w1 (sg4+sg5-sg6)
        - [rhip_f, rank_e, -0.1]  # Q3 <- u12 w1 (sg3+sg4-sg6)
        - [rhip_e, rank_e, 0.1]  # Q4 = -Q3: u12 w1 (sg3+sg4-sg6)
        - [rknee_f, rhip_e, 0.2]  # Q7 <- u4 w2 (-sg1-sg2+sg6)
        - [rknee_e, rhip_e, -0.2]  # Q8 = -Q7: u4 w2 (-sg1-sg2+sg6)
        - [rknee_f, rank_e, 0.1]  # Q7 <- u12 w1 (-sg3+sg4+sg6)
        - [rknee_e, rank_e, -0.1]  # Q8 = -Q7: u12 w1 (-sg3+sg4+sg6)
        - [rank_f, rhip_e, -0.2]  # Q11 <- u4 w2 (sg1+sg2-sg6)
        - [rank_e, rhip_e, 0.2]  # Q12 = -Q11: u4 w2 (sg1+sg2-sg6)
        - [rank_f, rknee_f, -0.1]  # Q11 <- u7 w1 (-sg4+sg5-sg6)
        - [rank_e, rknee_f, 0.1]  # Q12 = -Q11: u7 w1 (-sg4+sg5-sg6)
        - [lhip_f, lknee_e, 0.1]  # Q5 <- u10 w1 (-sg4-sg5+sg6)
        - [lhip_e, lknee_e, -0.1]  # Q6 = -Q5: u10 w1 (-sg4-sg5+sg6)
        - [lhip_f, lank_e, 0.1]  # Q5 <- u14 w1 (sg6+sg1-sg3)
        - [lhip_e, lank_e, -0.1]  # Q6 = -Q5: u14 w1 (sg6+sg1-sg3)
        - [lknee_f, lhip_f, -0.2]  # Q9 <- u5 w2 (-sg6+sg1+sg2)
        - [lknee_e, lhip_f, 0.2]  # Q10 = -Q9: u5 w2 (-sg6+sg1+sg2)
        - [lknee_f, lank_e, -0.1]  # Q9 <- u14 w1 (-sg6+sg1+sg3)
        - [lknee_e, lank_e, 0.1]  # Q10 = -Q9: u14 w1 (-sg6+sg1+sg3)
        - [lank_f, lhip_f, -0.2]  # Q13 <- u5 w2 (-sg6-sg1+sg2)
        - [lank_e, lhip_f, 0.2]  # Q14 = -Q13: u5 w2 (-sg6-sg1+sg2)
        - [lank_f, lknee_e, -0.1]  # Q13 <- u10 w1 (sg4+sg5-sg6)
        - [lank_e, lknee_e, 0.1]  # Q14 = -Q13: u10 w1 (sg4+sg5-sg6)
  initial:
    u: [1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0, -1.0, 1.0, -1.0]
    v: 1.0

# Sensory inputs S_i (App. J (e) eq. 28, PUBLISHED.md 1.6); each extensor gets minus its flexor's
# input (S2 = -S1, ..., S14 = -S13). A term gated by a sum of states is one row per sign: s_rst =
# states 1-3, s_lst = states 4-6; f(pi/2 - phi) is the phi feature rectified below its reference.
feedback:
  - {neuron: abd_f, gain: -6.0, feature: angle, segment: hat, ref: 1.7278759594743864, source: "Taga 1995 App. J (e) q1: S1: -q1 (theta1 - 0.55 pi)"}
  - {neuron: abd_e, gain: 6.0, feature: angle, segment: hat, ref: 1.7278759594743864, source: "Taga 1995 App. J (e) q1: S1: -q1 (theta1 - 0.55 pi) (S2 = -S1)"}
  - {neuron: abd_f, gain: -0.9, feature: angular_velocity, segment: hat, source: "Taga 1995 App. J (e) q2: S1: -q2 dtheta1/dt"}
  - {neuron: abd_e, gain: 0.9, feature: angular_velocity, segment: hat, source: "Taga 1995 App. J (e) q2: S1: -q2 dtheta1/dt (S2 = -S1)"}
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q3: S3: q3 (own thigh - pi/2)"}
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_thigh, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q3: S3: q3 (own thigh - pi/2) (S4 = -S3)"}
  - {neuron: rhip_f, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q4: S3: s_lst q4 (own shank - pi/2)"}
  - {neuron: rhip_e, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q4: S3: s_lst q4 (own shank - pi/2) (S4 = -S3)"}
  - {neuron: rhip_f, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S3: +s_rst q5 (phi - pi/2)"}
  - {neuron: rhip_e, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S3: +s_rst q5 (phi - pi/2) (S4 = -S3)"}
  - {neuron: rhip_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S3: -s_lst q5 (phi - pi/2)"}
  - {neuron: rhip_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S3: -s_lst q5 (phi - pi/2) (S4 = -S3)"}
  - {neuron: rknee_f, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q4: S7: q4 (own shank - pi/2)"}
  - {neuron: rknee_e, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q4: S7: q4 (own shank - pi/2) (S8 = -S7)"}
  - {neuron: rknee_f, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S7: +s_lst q5 f(pi/2 - phi)"}
  - {neuron: rknee_e, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S7: +s_lst q5 f(pi/2 - phi) (S8 = -S7)"}
  - {neuron: rknee_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S7: -s_rst q5 f(pi/2 - phi)"}
  - {neuron: rknee_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S7: -s_rst q5 f(pi/2 - phi) (S8 = -S7)"}
  - {neuron: rank_f, gain: 3.0, feature: angle, segment: r_foot, ref: 0.9948, gate: {no_contact: right}, source: "Taga 1995 App. J (e) q6: S11: s_roff q6 (own foot - 0.9948)"}
  - {neuron: rank_e, gain: -3.0, feature: angle, segment: r_foot, ref: 0.9948, gate: {no_contact: right}, source: "Taga 1995 App. J (e) q6: S11: s_roff q6 (own foot - 0.9948) (S12 = -S11)"}
  - {neuron: rank_f, gain: -1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q4: S11: -s_rst q4 (own shank - pi/2)"}
  - {neuron: rank_e, gain: 1.5, feature: angle, segment: r_shank, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q4: S11: -s_rst q4 (own shank - pi/2) (S12 = -S11)"}
  - {neuron: rank_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3, 5, 6]}, source: "Taga 1995 App. J (e) q5: S11: -(s_rst + sg5 + sg6) q5 (phi - pi/2)"}
  - {neuron: rank_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3, 5, 6]}, source: "Taga 1995 App. J (e) q5: S11: -(s_rst + sg5 + sg6) q5 (phi - pi/2) (S12 = -S11)"}
  - {neuron: rank_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4]}, source: "Taga 1995 App. J (e) q5: S11: -sg4 q5 f(pi/2 - phi)"}
  - {neuron: rank_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4]}, source: "Taga 1995 App. J (e) q5: S11: -sg4 q5 f(pi/2 - phi) (S12 = -S11)"}
  - {neuron: rank_f, gain: -0.1, feature: dphi, gate: {states: [1]}, source: "Taga 1995 App. J (e) q7: S11: -sg1 q7 dphi/dt"}
  - {neuron: rank_e, gain: 0.1, feature: dphi, gate: {states: [1]}, source: "Taga 1995 App. J (e) q7: S11: -sg1 q7 dphi/dt (S12 = -S11)"}
  - {neuron: rank_f, gain: -0.2, feature: dphi, gate: {states: [3]}, source: "Taga 1995 App. J (e) q8: S11: -sg3 q8 dphi/dt"}
  - {neuron: rank_e, gain: 0.2, feature: dphi, gate: {states: [3]}, source: "Taga 1995 App. J (e) q8: S11: -sg3 q8 dphi/dt (S12 = -S11)"}
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q3: S5: q3 (own thigh - pi/2)"}
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_thigh, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q3: S5: q3 (own thigh - pi/2) (S6 = -S5)"}
  - {neuron: lhip_f, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q4: S5: s_rst q4 (own shank - pi/2)"}
  - {neuron: lhip_e, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q4: S5: s_rst q4 (own shank - pi/2) (S6 = -S5)"}
  - {neuron: lhip_f, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S5: +s_lst q5 (phi - pi/2)"}
  - {neuron: lhip_e, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S5: +s_lst q5 (phi - pi/2) (S6 = -S5)"}
  - {neuron: lhip_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S5: -s_rst q5 (phi - pi/2)"}
  - {neuron: lhip_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S5: -s_rst q5 (phi - pi/2) (S6 = -S5)"}
  - {neuron: lknee_f, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q4: S9: q4 (own shank - pi/2)"}
  - {neuron: lknee_e, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, source: "Taga 1995 App. J (e) q4: S9: q4 (own shank - pi/2) (S10 = -S9)"}
  - {neuron: lknee_f, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S9: +s_rst q5 f(pi/2 - phi)"}
  - {neuron: lknee_e, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (e) q5: S9: +s_rst q5 f(pi/2 - phi) (S10 = -S9)"}
  - {neuron: lknee_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S9: -s_lst q5 f(pi/2 - phi)"}
  - {neuron: lknee_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S9: -s_lst q5 f(pi/2 - phi) (S10 = -S9)"}
  - {neuron: lank_f, gain: 3.0, feature: angle, segment: l_foot, ref: 0.9948, gate: {no_contact: left}, source: "Taga 1995 App. J (e) q6: S13: s_loff q6 (own foot - 0.9948)"}
  - {neuron: lank_e, gain: -3.0, feature: angle, segment: l_foot, ref: 0.9948, gate: {no_contact: left}, source: "Taga 1995 App. J (e) q6: S13: s_loff q6 (own foot - 0.9948) (S14 = -S13)"}
  - {neuron: lank_f, gain: -1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q4: S13: -s_lst q4 (own shank - pi/2)"}
  - {neuron: lank_e, gain: 1.5, feature: angle, segment: l_shank, ref: 1.5707963267948966, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (e) q4: S13: -s_lst q4 (own shank - pi/2) (S14 = -S13)"}
  - {neuron: lank_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [2, 3, 4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S13: -(s_lst + sg2 + sg3) q5 (phi - pi/2)"}
  - {neuron: lank_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, gate: {states: [2, 3, 4, 5, 6]}, source: "Taga 1995 App. J (e) q5: S13: -(s_lst + sg2 + sg3) q5 (phi - pi/2) (S14 = -S13)"}
  - {neuron: lank_f, gain: -3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1]}, source: "Taga 1995 App. J (e) q5: S13: -sg1 q5 f(pi/2 - phi)"}
  - {neuron: lank_e, gain: 3.0, feature: phi, ref: 1.5707963267948966, rectify: below, gate: {states: [1]}, source: "Taga 1995 App. J (e) q5: S13: -sg1 q5 f(pi/2 - phi) (S14 = -S13)"}
  - {neuron: lank_f, gain: -0.1, feature: dphi, gate: {states: [4]}, source: "Taga 1995 App. J (e) q7: S13: -sg4 q7 dphi/dt"}
  - {neuron: lank_e, gain: 0.1, feature: dphi, gate: {states: [4]}, source: "Taga 1995 App. J (e) q7: S13: -sg4 q7 dphi/dt (S14 = -S13)"}
  - {neuron: lank_f, gain: -0.2, feature: dphi, gate: {states: [6]}, source: "Taga 1995 App. J (e) q8: S13: -sg6 q8 dphi/dt"}
  - {neuron: lank_e, gain: 0.2, feature: dphi, gate: {states: [6]}, source: "Taga 1995 App. J (e) q8: S13: -sg6 q8 dphi/dt (S14 = -S13)"}

# Rhythmic force controller (App. J (d) eq. 29) and the muscle-to-joint map (eq. 15). "on/off":
# the muscle's own foot on or off the ground. Taga's muscle numbers (Fig. 4B) in each source.
muscles:
  source:
    m01_rectus_abdominis: "Taga 1995 App. J (d) eq. 29: muscle 1 (rectus abdominis) = p1 f(u1); eq. 15: T_a1 = T_m2 - T_m1 (the abdomen joint is minus T_a1)"
    m02_erector_spinae: "Taga 1995 App. J (d) eq. 29: muscle 2 (erector spinae) = p2 f(u2)"
    m03_r_hip_flexor: "Taga 1995 App. J (d) p3 (foot on), p4 (off): muscle 3 (iliopsoas R) from the hip flexor; eq. 15 hip: -T_m3"
    m04_r_hip_extensor: "Taga 1995 App. J (d) p5, p6: muscle 4 (gluteus maximus R) from the hip extensor; eq. 15 hip: +T_m4"
    m05_l_hip_flexor: "Taga 1995 App. J (d) p3 (foot on), p4 (off): muscle 5 (iliopsoas L) from the hip flexor; eq. 15 hip: -T_m5"
    m06_l_hip_extensor: "Taga 1995 App. J (d) p5, p6: muscle 6 (gluteus maximus L) from the hip extensor; eq. 15 hip: +T_m6"
    m07_r_knee_flexor: "Taga 1995 App. J (d) p11: muscle 11 (biceps femoris short head R) from the knee flexor, only in the other leg's stance half (s_lst); eq. 15 knee: -T_m11"
    m08_r_knee_extensor: "Taga 1995 App. J (d) p12, p13: muscle 12 (vastus R) from the knee extensor; eq. 15 knee: +T_m12"
    m09_l_knee_flexor: "Taga 1995 App. J (d) p11: muscle 13 (biceps femoris short head L) from the knee flexor, only in the other leg's stance half (s_rst); eq. 15 knee: -T_m13"
    m10_l_knee_extensor: "Taga 1995 App. J (d) p12, p13: muscle 14 (vastus L) from the knee extensor; eq. 15 knee: +T_m14"
    m11_r_ankle_flexor: "Taga 1995 App. J (d) p14, p15: muscle 15 (tibialis anterior R) from the ankle flexor; eq. 15 ankle: -T_m15"
    m12_r_ankle_extensor: "Taga 1995 App. J (d) p16, p17: muscle 16 (soleus R) from the ankle extensor; eq. 15 ankle: +T_m16"
    m13_l_ankle_flexor: "Taga 1995 App. J (d) p14, p15: muscle 17 (tibialis anterior L) from the ankle flexor; eq. 15 ankle: -T_m17"
    m14_l_ankle_extensor: "Taga 1995 App. J (d) p16, p17: muscle 18 (soleus L) from the ankle extensor; eq. 15 ankle: +T_m18"
    m15_r_rectus_femoris: "Taga 1995 App. J (d) p7, p8: muscle 7 (rectus femoris R) from the hip flexor; eq. 15: hip -T_m7, knee +eps1 T_m7 (eps1 = 1.0)"
    m16_l_rectus_femoris: "Taga 1995 App. J (d) p7, p8: muscle 9 (rectus femoris L) from the hip flexor; eq. 15: hip -T_m9, knee +eps1 T_m9 (eps1 = 1.0)"
    m17_r_hamstrings: "Taga 1995 App. J (d) p9, p10: muscle 8 (hamstrings R) from the hip extensor; eq. 15: hip +T_m8, knee -eps2 T_m8 (eps2 = 0.5)"
    m18_l_hamstrings: "Taga 1995 App. J (d) p9, p10: muscle 10 (hamstrings L) from the hip extensor; eq. 15: hip +T_m10, knee -eps2 T_m10 (eps2 = 0.5)"
    m19_r_gastrocnemius: "Taga 1995 App. J (d) p18: muscle 19 (gastrocnemius R) from the ankle extensor, own foot on only; eq. 15: knee -eps3 T_m19 (eps3 = 1.0), ankle +T_m19"
    m20_l_gastrocnemius: "Taga 1995 App. J (d) p18: muscle 20 (gastrocnemius L) from the ankle extensor, own foot on only; eq. 15: knee -eps3 T_m20 (eps3 = 1.0), ankle +T_m20"
  m01_rectus_abdominis: {joints: {abdomen: 1}, terms: [{neuron: abd_f, gain: 5.0}]}
  m02_erector_spinae: {joints: {abdomen: -1}, terms: [{neuron: abd_e, gain: 10.0}]}
  m03_r_hip_flexor: {joints: {r_hip: -1}, terms: [{neuron: rhip_f, gain: 4.0, gate: {contact: right}}, {neuron: rhip_f, gain: 2.0, gate: {no_contact: right}}]}
  m04_r_hip_extensor: {joints: {r_hip: 1}, terms: [{neuron: rhip_e, gain: 15.0, gate: {contact: right}}, {neuron: rhip_e, gain: 4.0, gate: {no_contact: right}}]}
  m05_l_hip_flexor: {joints: {l_hip: -1}, terms: [{neuron: lhip_f, gain: 4.0, gate: {contact: left}}, {neuron: lhip_f, gain: 2.0, gate: {no_contact: left}}]}
  m06_l_hip_extensor: {joints: {l_hip: 1}, terms: [{neuron: lhip_e, gain: 15.0, gate: {contact: left}}, {neuron: lhip_e, gain: 4.0, gate: {no_contact: left}}]}
  m07_r_knee_flexor: {joints: {r_knee: -1}, terms: [{neuron: rknee_f, gain: 2.0, gate: {states: [4, 5, 6]}}]}
  m08_r_knee_extensor: {joints: {r_knee: 1}, terms: [{neuron: rknee_e, gain: 3.0, gate: {contact: right}}, {neuron: rknee_e, gain: 2.0, gate: {no_contact: right}}]}
  m09_l_knee_flexor: {joints: {l_knee: -1}, terms: [{neuron: lknee_f, gain: 2.0, gate: {states: [1, 2, 3]}}]}
  m10_l_knee_extensor: {joints: {l_knee: 1}, terms: [{neuron: lknee_e, gain: 3.0, gate: {contact: left}}, {neuron: lknee_e, gain: 2.0, gate: {no_contact: left}}]}
  m11_r_ankle_flexor: {joints: {r_ankle: -1}, terms: [{neuron: rank_f, gain: 8.0, gate: {contact: right}}, {neuron: rank_f, gain: 1.5, gate: {no_contact: right}}]}
  m12_r_ankle_extensor: {joints: {r_ankle: 1}, terms: [{neuron: rank_e, gain: 12.0, gate: {contact: right}}, {neuron: rank_e, gain: 1.0, gate: {no_contact: right}}]}
  m13_l_ankle_flexor: {joints: {l_ankle: -1}, terms: [{neuron: lank_f, gain: 8.0, gate: {contact: left}}, {neuron: lank_f, gain: 1.5, gate: {no_contact: left}}]}
  m14_l_ankle_extensor: {joints: {l_ankle: 1}, terms: [{neuron: lank_e, gain: 12.0, gate: {contact: left}}, {neuron: lank_e, gain: 1.0, gate: {no_contact: left}}]}
  m15_r_rectus_femoris: {joints: {r_hip: -1, r_knee: 1.0}, terms: [{neuron: rhip_f, gain: 3.0, gate: {contact: right}}, {neuron: rhip_f, gain: 2.0, gate: {no_contact: right}}]}
  m16_l_rectus_femoris: {joints: {l_hip: -1, l_knee: 1.0}, terms: [{neuron: lhip_f, gain: 3.0, gate: {contact: left}}, {neuron: lhip_f, gain: 2.0, gate: {no_contact: left}}]}
  m17_r_hamstrings: {joints: {r_hip: 1, r_knee: -0.5}, terms: [{neuron: rhip_e, gain: 15.0, gate: {contact: right}}, {neuron: rhip_e, gain: 8.0, gate: {no_contact: right}}]}
  m18_l_hamstrings: {joints: {l_hip: 1, l_knee: -0.5}, terms: [{neuron: lhip_e, gain: 15.0, gate: {contact: left}}, {neuron: lhip_e, gain: 8.0, gate: {no_contact: left}}]}
  m19_r_gastrocnemius: {joints: {r_knee: -1.0, r_ankle: 1}, terms: [{neuron: rank_e, gain: 7.0, gate: {contact: right}}]}
  m20_l_gastrocnemius: {joints: {l_knee: -1.0, l_ankle: 1}, terms: [{neuron: lank_e, gain: 7.0, gate: {contact: left}}]}

# Impedance controller (App. J (f) eq. 30), net per joint: trunk on the joint angle, always;
# hip on the pelvis's absolute angle about 0.55 pi while the own foot is on; knee one-sided
# (extensor only) in the own stance half; ankle damping only in the own stance half.
impedance:
  - {joint: abdomen, angle: joint, k: 500.0, b: 10.0, set: 0.0, damping: constant, source: "Taga 1995 App. J (f) pi1, pi2: pi1 phi_T + pi2 dphi_T/dt, split over muscles 1/2 as rectified parts (net: this row)"}
  - {joint: r_hip, angle: segment, segment: pelvis, k: 800.0, b: 20.0, set: 1.7278759594743864, damping: constant, gate: {contact: right}, source: "Taga 1995 App. J (f) pi3, pi4: s_ron [pi3 (theta2 - 0.55 pi) + pi4 dtheta2/dt] (muscles 3/4)"}
  - {joint: l_hip, angle: segment, segment: pelvis, k: 800.0, b: 20.0, set: 1.7278759594743864, damping: constant, gate: {contact: left}, source: "Taga 1995 App. J (f) pi3, pi4: s_lon [pi3 (theta2 - 0.55 pi) + pi4 dtheta2/dt] (muscles 5/6)"}
  - {joint: r_knee, angle: joint, k: 150.0, b: 10.0, set: 0.0, damping: constant, one_sided: positive, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (f) pi5, pi6: s_rst [pi5 f(phi_K) + pi6 f(dphi_K/dt)] (vastus, muscle 12)"}
  - {joint: l_knee, angle: joint, k: 150.0, b: 10.0, set: 0.0, damping: constant, one_sided: positive, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (f) pi5, pi6: s_lst [pi5 f(phi_K) + pi6 f(dphi_K/dt)] (vastus, muscle 14)"}
  - {joint: r_ankle, angle: joint, k: 0.0, b: 10.0, set: 0.0, damping: constant, gate: {states: [1, 2, 3]}, source: "Taga 1995 App. J (f) pi7: s_rst pi7 dphi_A/dt, damping only (muscles 15/16)"}
  - {joint: l_ankle, angle: joint, k: 0.0, b: 10.0, set: 0.0, damping: constant, gate: {states: [4, 5, 6]}, source: "Taga 1995 App. J (f) pi7: s_lst pi7 dphi_A/dt, damping only (muscles 17/18)"}

global_angle:
  source: {rate: "Taga 1995 App. J eq. 23 (the rate from the centre of gravity's velocity only)",
           rate_filter_tau: "Taga 1995 (unfiltered)", sensed: "Taga 1995 eq. 22 (the measured global angle)",
           per_state_from: "choice: unused (sensed = measured)",
           per_state: "thesis 4.5 (used only with sensed = per_state, the thesis's experiment)"}
  rate: cog_velocity
  rate_filter_tau: 0.0
  sensed: measured
  per_state_from: 0.0
  per_state:
    phi: [1.7193, 1.4738, 1.7434, 1.7193, 1.4738, 1.7434]
    dphi: [1.3358, 1.2488, 1.1757, 1.3358, 1.2488, 1.1757]

global_states:
  source: "Taga 1995 App. J eq. 25 (= thesis eq. 4.3, the threshold pi/2; reading: 1(.) a hard step, as the re-implementation, PUBLISHED.md 1.5)"
  definition: eq4.3
  phi_threshold: 1.5707963267948966

corrections:
  source: "Taga 1995 (none: the solution starts from Appendix K's state; the start-up corrections are the thesis's, 3.7)"
  forces: []
  stance_hold: {enabled: false, force: [0.0, 0.0], until: 0.0, at: {right: r_heel, left: l_heel}}

initial:
  source:
    root: "Taga 1995 App. K: the pelvis's centre of mass at (x2, y2) = (1.000, 0.984) m moving at (0.7, 0.0) m/s"
    angles: "Taga 1995 App. K theta1..8"
    angular_velocities: "Taga 1995 App. K dtheta1..8/dt"
  root: {segment: pelvis, at: com, position: [1.0, 0.984], velocity: [0.7, 0.0]}
  angles: {hat: 1.714, pelvis: 1.588, r_thigh: 0.653, l_thigh: 1.618, r_shank: 1.418, l_shank: 1.623,
           r_foot: 0.543, l_foot: 0.984}
  angular_velocities: {hat: 0.0, pelvis: 0.0, r_thigh: -1.0, l_thigh: 1.0, r_shank: -5.0, l_shank: 2.0,
                       r_foot: -8.0, l_foot: 0.0}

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
    source: {stable_rule: "choice: horizon, the stricter rule", horizon: "choice: 30 s after the last change"}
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
