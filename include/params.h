/* params.h: the typed parameters of one run, bound from the layered YAML tree.
 *
 * Nothing here has a value of its own: every coefficient comes from the parameter files.
 * Conventions (c/README.md, "Conventions"): the walker moves along +x, y is up, z points out of the
 * sagittal plane. Segment angles are Taga's: measured from the forward horizontal, clockwise,
 * along the segment's axis from its top end to its bottom end, so pi/2 is vertical. A positive
 * joint torque turns body1 clockwise (increases its angle) and body2 the other way.
 */
#ifndef TAGA_PARAMS_H
#define TAGA_PARAMS_H

#include <stddef.h>

#include "ytree.h"

#define TG_NAME 40
#define TG_MAX_SEG 16
#define TG_MAX_JOINT 16
#define TG_MAX_CONTACT 8
#define TG_MAX_NEURON 32
#define TG_MAX_FEED 256
#define TG_MAX_MUSCLE 32
#define TG_MAX_TERM 8
#define TG_MAX_MJOINT 4
#define TG_MAX_IMP 128
#define TG_MAX_FORCE 32
#define TG_MAX_EVENT 64
#define TG_MAX_SCHED 32
#define TG_MAX_REG 2048
#define TG_NSTATE 6
#define TG_GROUND (-1)

/* Limits of the input (c/README.md, "Parameter files"): generous for the physics, and so that no
 * value reaching ODE or the step loop can overflow it. */
#define TG_MAX_MAGNITUDE 1e12   /* every number */
#define TG_MAX_CPG_SUBSTEPS 100000 /* numerics.cpg_substeps */
#define TG_MAX_G 1000.0         /* world.g and gravity changes, m/s^2 (about 100 g) */
#define TG_MIN_MASS 1e-6        /* segment masses, also with every scheduled add_mass, kg */
#define TG_MAX_MASS 1e4
#define TG_MIN_SIZE 1e-6        /* radii, m */
#define TG_MAX_SIZE 100.0       /* lengths and radii, m */
#define TG_MIN_INERTIA 1e-9     /* a segment's inertia, given or derived, kg m^2 */
#define TG_MAX_INERTIA 1e6
#define TG_MAX_U0 1000.0        /* |neurons.u0| */
#define TG_MIN_RIN_PERIOD 0.01  /* neurons.rhythmic_input.period, s */
#define TG_MAX_RIN_PERIOD 1000.0
#define TG_MAX_RIN_WEIGHT 1.0   /* |neurons.rhythmic_input.weights| */
#define TG_MAX_POSITION 1e4     /* |initial.root.position|, m */
#define TG_MAX_VELOCITY 100.0   /* |initial.root.velocity|, m/s */
#define TG_MAX_ANGVEL 1000.0    /* |initial.angular_velocities|, rad/s */
#define TG_MAX_STEPS 1e9        /* run.duration / numerics.dt */

typedef struct {
    char name[TG_NAME];
    double mass, length, radius;
    double com;       /* fraction of the length from the top end */
    double inertia;   /* about the centre of mass, about z (kg m^2) */
    int fall_contact; /* touching the ground with this segment is a fall */
} tg_segment;

typedef struct {
    int seg;
    double frac;   /* 0 top, 1 bottom */
    double along;  /* contacts and feet: m further along the axis (towards the bottom), and */
    double across; /* m off the axis, along the axis turned a quarter turn counter-clockwise (a
                    * vertical segment's forward side); both 0 elsewhere */
} tg_point;

typedef enum { TG_HINGE, TG_FIXED, TG_TORQUE } tg_jtype;

typedef struct {
    int enabled;
    int has_lower, has_upper;
    double lower, upper; /* joint angle limits (rad) */
    double k, b;         /* spring (N m/rad) and damper (N m s/rad) past the limit */
    int has_k_upper, has_b_upper; /* the upper limit has its own spring / damper (Taga 1995 knee) */
    double k_upper, b_upper;
    int damping_proportional; /* damper scaled by the penetration (Taga 1991 knee) */
    int spring_step;          /* spring torque k*h(penetration) instead of k*penetration */
} tg_limit;

typedef struct {
    char name[TG_NAME];
    tg_jtype type;
    int body1, body2;  /* segments; TG_GROUND for a torque acting against the ground */
    tg_point p1, p2;   /* where the joint sits on each body */
    int reaction;      /* torques also act (opposite) on body2 */
    double viscosity;  /* always-on passive damping -viscosity * d(angle)/dt (N m s/rad; Taga 1995 b1, b2) */
    tg_limit limit;
} tg_joint;

typedef struct {
    char name[TG_NAME];
    tg_point at;
    double radius; /* contact sphere radius (ODE contact ground) */
    int foot;      /* 0 right, 1 left */
} tg_contact;

typedef enum { GATE_ALWAYS, GATE_CONTACT, GATE_NO_CONTACT, GATE_STATE } tg_gate_kind;
typedef struct {
    tg_gate_kind kind;
    int foot;          /* GATE_CONTACT / GATE_NO_CONTACT */
    unsigned states;   /* GATE_STATE: bit k set for state k+1 */
} tg_gate;

typedef enum {
    FEAT_ANGLE, FEAT_ANGVEL, FEAT_JOINT_ANGLE, FEAT_JOINT_VEL, FEAT_PHI, FEAT_DPHI, FEAT_CONST
} tg_feat_kind;
typedef enum { RECT_NONE, RECT_ABOVE, RECT_BELOW } tg_rectify;
typedef struct {
    tg_feat_kind kind;
    int seg, joint;
    double ref;
    tg_rectify rect; /* above: f(x - ref), below: f(ref - x) with f = max(0, .) (Taga 1995 f(pi/2 - phi)) */
} tg_feature;

typedef struct {
    int neuron;
    double gain;
    tg_feature feat;
    tg_gate gate;
} tg_feed;

typedef struct {
    int n1, n2;              /* neuron outputs multiplied (n2 < 0: linear term) */
    int per_state;           /* gain[k] applies in state k+1; otherwise gain[0] always */
    double gain[TG_NSTATE];
    tg_gate gate;
} tg_term;

typedef struct {
    char name[TG_NAME];
    int nterm;
    tg_term term[TG_MAX_TERM];
    int njoint;
    int joint[TG_MAX_MJOINT];
    double sign[TG_MAX_MJOINT];
} tg_muscle;

typedef enum { IMP_JOINT, IMP_SEGMENT } tg_imp_angle;
typedef struct {
    int joint;
    tg_gate gate;
    double k, b, set;
    tg_imp_angle angle;  /* joint angle, or the absolute angle of a segment */
    int seg;
    double side;         /* +1: the torque restores body1's side of the joint, -1: body2's */
    int damping_abs_dev; /* damper scaled by |angle - set| (Taga 1991 hip) */
    int one_sided;       /* +1 / -1: the stiffness and the damping part each act only where it has
                          * that sign (Taga 1995 knee: pi5 f(.) + pi6 f(.)); 0 both signs */
} tg_impedance;

typedef struct {
    int seg;
    double frac;
    double f[2];
    double start, duration;
} tg_force;

typedef enum { SCH_SET, SCH_SCALE, SCH_FORCE, SCH_ADD_MASS } tg_sched_action;
typedef struct {
    char name[TG_NAME];
    tg_sched_action action;
    int at_x;          /* trigger when the root point passes x = at (else at time t = at) */
    double at;
    double ramp;       /* seconds of linear ramp; 0 is a step */
    char path[96];     /* set / scale: a parameter path (or the prefix of several) */
    unsigned group;    /* set / scale: a named group instead of a path (bit 1 << k of group k, groups.h) */
    double value;      /* set: the new value; scale: the factor; add_mass: kg */
    tg_point point;    /* force, add_mass */
    double force[2], duration;
} tg_sched;

typedef enum { GRAV_WORLD, GRAV_PER_BODY } tg_grav_mode;
typedef enum { GROUND_ODE, GROUND_SPRING } tg_ground_model;
typedef enum { STEP_WORLD, STEP_QUICK } tg_stepper;
typedef enum { VUPD_TAU_PRIME, VUPD_TAU } tg_vupd;
typedef enum { FILTER_OFF, FILTER_BODIES, FILTER_SENSED } tg_filter;
typedef enum { CPG_EULER, CPG_CVODE } tg_cpg_integrator;
typedef enum { FIXED_MERGE, FIXED_JOINT } tg_fixed_mode;
typedef enum { PLANAR_BALL_PROJECTION, PLANAR_HINGE_PLANE2D } tg_planar_mode;
typedef enum { STATES_EQ43, STATES_EQ44 } tg_states_def;
typedef enum { PHI_MEASURED, PHI_PER_STATE } tg_phi_source;
typedef enum { DPHI_COG_VELOCITY, DPHI_DIFFERENCE } tg_dphi_kind;
typedef enum { STABLE_HOLD, STABLE_HORIZON } tg_stable_rule;

/* Bounds of the limit-cycle and stable-rule parameters (outcome.limit_cycle, measure.horizon). */
#define TG_MIN_LC_TOL 1e-12   /* outcome.limit_cycle.tol: the scaled return-map distance (poincare.h) */
#define TG_MAX_LC_TOL 1000.0
#define TG_MAX_LC_STRIDES 100 /* outcome.limit_cycle.strides */
#define TG_MIN_HORIZON 0.001   /* outcome.measure.horizon, s */
#define TG_MAX_HORIZON 1e6

typedef struct {
    char model_name[TG_NAME];

    /* world */
    double g, slope;
    tg_grav_mode grav_mode;
    tg_ground_model ground;
    double ground_k, ground_b, ground_mu;
    double ground_ramp;       /* spring: the force ramps in over this penetration (m; Taga 1995's 1 cm), 0 none */
    int ground_vertical_zero; /* spring: the vertical spring acts from the ground (y = 0, Taga 1995) rather
                               * than from the touchdown point */

    /* numerics */
    double dt;
    tg_stepper stepper;
    tg_fixed_mode fixed_joints; /* segments glued by fixed joints share one ODE body, or not */
    tg_planar_mode planar;      /* how hinges and the sagittal plane are realised in ODE */
    int quick_iterations;
    tg_cpg_integrator cpg_integrator;
    int cpg_substeps;
    double cvode_rtol, cvode_atol;
    int cvode_diagonal; /* CVODE's diagonal approximate Jacobian (CVDiag) instead of dense */
    int cpg_shadow;     /* also run CVODE on the same inputs and measure the difference */
    tg_vupd v_update;
    tg_filter filter;
    double filter_alpha;

    /* body */
    int nseg;
    tg_segment seg[TG_MAX_SEG];
    int njoint;
    tg_joint joint[TG_MAX_JOINT];
    int plane_root; /* the segment held in the sagittal plane by ODE's plane-2d joint */
    int ncontact;
    tg_contact contact[TG_MAX_CONTACT];
    tg_point foot_ref[2]; /* point whose x decides which foot is in front (s_r, s_l) */

    /* neurons */
    int nneuron;
    char neuron[TG_MAX_NEURON][TG_NAME];
    double tau[TG_MAX_NEURON], tau_prime[TG_MAX_NEURON];
    double beta, u0;
    double w0[TG_MAX_NEURON][TG_MAX_NEURON];
    double wk[TG_NSTATE][TG_MAX_NEURON][TG_MAX_NEURON];
    double u_init[TG_MAX_NEURON], v_init[TG_MAX_NEURON];
    double feedback_scale; /* S_i multiplied by F (thesis 4.7.2); 1 in the model files */
    /* the rhythmic input of Taga 1995 Part II (neurons.rhythmic_input; absent: none): added to
     * u0 for neuron i, d_i(t) = rin_weight_i * rin_amplitude * sin(2 pi t / rin_period + rin_phase),
     * t the run's time (cpg.c) */
    int rin_enabled;                  /* the block is in the files */
    double rin_amplitude;             /* in the units of u0 (1), >= 0 */
    double rin_period;                /* s */
    double rin_phase;                 /* rad, at t = 0 */
    double rin_weight[TG_MAX_NEURON]; /* each neuron's share of the drive, -1..1, [nneuron] */

    int nfeed;
    tg_feed feed[TG_MAX_FEED];
    int nmuscle;
    tg_muscle muscle[TG_MAX_MUSCLE];
    int nimp;
    tg_impedance imp[TG_MAX_IMP];

    /* global angle and states */
    tg_states_def states_def;
    double phi_threshold;
    tg_phi_source phi_source;
    double per_state_from; /* sensed = per_state: the constants replace Phi from this time on */
    double phi_const[TG_NSTATE], dphi_const[TG_NSTATE];
    tg_dphi_kind dphi_kind;
    double dphi_filter_tau;

    /* start-up corrections */
    int nforce;
    tg_force force[TG_MAX_FORCE];
    int hold_enabled;
    double hold_force[2], hold_until;
    int hold_contact[2]; /* contact point the hold acts at, per foot */

    /* initial conditions */
    tg_point root;
    double root_pos[2], root_vel[2];
    double angle0[TG_MAX_SEG], angvel0[TG_MAX_SEG];

    /* outcome */
    double fall_height_fraction; /* of the start height of the segment below */
    int fall_height_seg;
    double fall_tilt_max; /* |angle - pi/2| of fall_tilt_seg; <= 0 disables */
    int fall_tilt_seg;
    double explode_v, explode_w;
    double stop_after_fall;
    double settle_time;   /* measures ignore the start-up before this time */
    double debounce;      /* contact and state changes shorter than this are bounces */
    int last_cycles;      /* speed and period from the last N strides */
    double min_speed;     /* below this mean speed a surviving walker has stalled */

    double after_settle;  /* after a scheduled change: seconds before "after" is measured */
    double hold_time;     /* stable (rule hold): walking this long after the last change */
    tg_stable_rule stable_rule; /* measure.stable_rule: hold (the first rule) or horizon (stricter) */
    double horizon;       /* stable (rule horizon): no fall for this long after the last change (s) */
    double lc_tol;        /* limit_cycle.tol: converged below this return-map distance (scaled RMS) */
    int lc_strides;       /* limit_cycle.strides: for this many consecutive strides */
    int stop_when_converged; /* end the run at the section where the gait has converged */

    /* schedule */
    int nsched;
    tg_sched sched[TG_MAX_SCHED];

    /* run */
    double duration, trace_every;
} tg_params;

/* A registry of every numeric leaf bound, path -> place in the model (an offset into
 * tg_params), for the schedule, which changes the same place in the run's own copy. */
typedef struct {
    char path[96];
    size_t off;             /* where the first number sits: its byte offset in tg_params */
    int rows, cols, stride; /* a scalar is 1 x 1; a list 1 x n; a matrix n x n */
    unsigned group;         /* bit set of the robustness groups covering it (group k: bit 1 << k, groups.h) */
} tg_reg_entry;

typedef struct {
    size_t n;
    tg_reg_entry e[TG_MAX_REG];
    /* where each scheduled change names its target (its path, group or segment; else the
     * change itself) in the files: "file:line", for the checks the schedule makes when the
     * model is built (schedule_init); empty when unknown */
    char sched_at[TG_MAX_SCHED][160];
} tg_registry;

/* The robustness groups of a groups file (groups.h). */
typedef struct tg_groups tg_groups;

/* Bind the resolved tree. groups (may be NULL: none) give each registry entry its groups and
 * the names a scheduled change's `group:` may take. Returns 0, or -1 with err (file:line:
 * path: problem). */
int params_bind(const ynode *root, const tg_groups *groups, tg_params *p, tg_registry *reg, yt_error *err);

int params_segment(const tg_params *p, const char *name);
int params_joint(const tg_params *p, const char *name);
int params_neuron(const tg_params *p, const char *name);

#endif
