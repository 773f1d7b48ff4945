/* sim.h: the simulation context, the only mutable state of a run, and the step loop.
 *
 * One physics step (sim_step), in the order of Taga's block diagram (thesis Fig. 3.1-3.2):
 *   1. sense:      segment angles and angular velocities (filtered, eq. 3.2), foot contacts and
 *                  ground forces of the last step, global angle (eq. 4.1) and states (eq. 4.3/4.4)
 *   2. neural:     sensory input S_i, then the rhythm generator over N sub-steps (eq. 2.1, 3.1)
 *   3. torques:    rhythmic force controller + impedance controller + passive limits (eq. 2.3)
 *   4. forces:     gravity (world or per body, eq. 4.2), start-up corrections, scheduled forces
 *   5. ground:     temporary contact joints from the collision report, or Taga's springs
 *   6. ODE step, then ground forces read back, the angular velocity filter, events, outcome.
 */
#ifndef TAGA_SIM_H
#define TAGA_SIM_H

#include <ode/ode.h>

#include "params.h"

#define TG_MAX_GROUND_REC 64

typedef struct {
    double th[TG_MAX_SEG], w[TG_MAX_SEG];   /* sensed angle and d(angle)/dt (Taga's convention) */
    double jth[TG_MAX_JOINT], jw[TG_MAX_JOINT];
    int on[2];                             /* foot in contact with the ground (s_ron, s_lon) */
    int right_front;                       /* s_r */
    double phi, dphi;                      /* as the neural system senses them */
    double phi_meas, dphi_meas;            /* measured (eq. 4.1) */
    double sg[TG_NSTATE];
    int state;                             /* 1..6, 0 when no state holds */
    double cop[2], cog[2], cogv[2];
    int have_cop;
} tg_sense;

typedef struct {
    double pos[2], f[2];
    int contact; /* contact point index, or -1 - segment for a fallen segment */
} tg_ground_rec;

typedef struct {
    double t, x_cog, x_self, x_other;
    int foot;
} tg_touchdown;

typedef struct {
    double t0, t1;
    double phi_min, phi_max, dphi_min, dphi_max, dphi_sum;
    double x0, x1;
    long n;
    double jmin[TG_MAX_JOINT], jmax[TG_MAX_JOINT]; /* joint angles */
    double tsq[TG_MAX_JOINT], tpeak[TG_MAX_JOINT];  /* joint torques: sum of squares, peak */
    double smin[TG_MAX_SEG], smax[TG_MAX_SEG];      /* segment angles */
    double hat_dev;                                 /* sum of |tilt_segment angle - pi/2| */
} tg_stride;

typedef struct {
    double t;
    int state;
} tg_state_change;

typedef struct {
    double t;
    char kind[16];
    char detail[64];
} tg_event;

struct tg_schedule;
typedef struct tg_cpg_cvode tg_cpg_cvode;

/* The rhythm generator's coefficients, weights as compressed rows (cpg.c). */
typedef struct {
    int n;
    double tau[TG_MAX_NEURON], tv[TG_MAX_NEURON], beta, u0;
    int start[TG_NSTATE + 1][TG_MAX_NEURON + 1]; /* matrix 0 is w0, 1..6 are w^k */
    unsigned char col[TG_NSTATE + 1][TG_MAX_NEURON * TG_MAX_NEURON];
    double val[TG_NSTATE + 1][TG_MAX_NEURON * TG_MAX_NEURON];
} tg_cpg;

typedef struct tg_sim {
    tg_params *p;
    tg_registry *reg;

    dWorldID world;
    dSpaceID space;
    dGeomID plane;
    dJointGroupID contact_group;
    dBodyID body[TG_MAX_SEG];
    dGeomID seg_geom[TG_MAX_SEG];
    dGeomID contact_geom[TG_MAX_CONTACT];
    dJointID joint[TG_MAX_JOINT];
    dJointID plane2d;
    double axis0[TG_MAX_SEG][2]; /* segment axis (top to bottom) in the body frame */
    double com_off[TG_MAX_SEG][2]; /* segment centre of mass in its ODE body's frame */
    int primary[TG_MAX_SEG];       /* the first segment of its ODE body (merged fixed joints) */
    double proj_cs[TG_MAX_SEG][2]; /* ball_projection: cos and sin of the rotation last set */
    double mass_total;

    /* ground */
    dJointFeedback fb[TG_MAX_GROUND_REC];
    tg_ground_rec rec[TG_MAX_GROUND_REC];
    int nrec;
    int spring_active[TG_MAX_CONTACT];
    double spring_anchor[TG_MAX_CONTACT][2];
    int segment_touch[TG_MAX_SEG]; /* a non-foot segment touched the ground this step */
    dGeomID geom_order[TG_MAX_SEG + TG_MAX_CONTACT]; /* the space's order after step 0 (ground.c) */
    int geom_tag[TG_MAX_SEG + TG_MAX_CONTACT];
    int ngeom_order; /* 0: not read yet */

    /* neural system */
    double u[TG_MAX_NEURON], v[TG_MAX_NEURON], y[TG_MAX_NEURON], S[TG_MAX_NEURON];
    tg_cpg cpg;
    struct tg_cpg_cvode *cvode;
    int cvode_state, cpg_changed; /* the CVODE copy restarts when the RHS jumps */
    tg_cpg_cvode *shadow;          /* numerics.cpg_shadow: CVODE on the same S and states */
    double u_sh[TG_MAX_NEURON], v_sh[TG_MAX_NEURON];
    double sh_sq[TG_MAX_NEURON], sh_max[TG_MAX_NEURON];
    long sh_n;
    int sh_failed;
    struct tg_schedule *schedule;

    /* torques */
    double Tm[TG_MAX_MUSCLE];
    double Tr[TG_MAX_JOINT], Ti[TG_MAX_JOINT], Tp[TG_MAX_JOINT], Tj[TG_MAX_JOINT];

    /* angles and filtered angular velocities */
    double th_raw[TG_MAX_SEG], w_raw[TG_MAX_SEG], w_filt[TG_MAX_SEG];
    tg_sense s;
    double phi_prev, dphi_filt;

    double t;
    long step;

    /* outcome tracking */
    double start_height;
    int fallen, exploded;
    double fall_time;
    char fall_rule[64];
    int deb_on[2], raw_on_prev[2];
    double raw_on_since[2];
    int deb_state, raw_state;
    double raw_state_since;
    tg_touchdown *td;
    size_t ntd, captd;
    tg_stride *stride;
    size_t nstride, capstride;
    tg_stride cur;
    int cur_open;
    tg_state_change *seq;
    size_t nseq, capseq;
    tg_event *ev;
    size_t nev, capev;
    double x_start, x_settle;
    double flight_time; /* after the start-up, with neither foot on the ground */
    int have_settle;
} tg_sim;

/* Build the ODE world from the parameters. Returns NULL with err on an inconsistent model
 * (e.g. a segment not connected to the root). */
tg_sim *sim_create(tg_params *p, tg_registry *reg, yt_error *err);
void sim_destroy(tg_sim *s);
/* One physics step. Returns 0 to go on, 1 when the run is over (fell long enough, exploded). */
int sim_step(tg_sim *s);

/* Step 1 alone: read the body and the ground forces of the last step into s->s. */
void sim_sense(tg_sim *s);

void sim_event(tg_sim *s, const char *kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif
