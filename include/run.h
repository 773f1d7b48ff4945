/* run.h: the run state, everything that changes during a run (the only mutable state).
 *
 * The model (`tg_params`, params.h) is built once from the files and never written during a
 * run: `model` points to it. The values the schedule may change live here, in `cur`, a copy of
 * the model the schedule writes into (schedule.c, by each value's offset in the struct), and
 * every block reads the run's parameters through `p` (= &cur). Units are SI; angles in Taga's
 * convention (c/README.md, "Conventions"); [n] gives an array's used length.
 */
#ifndef TAGA_RUN_H
#define TAGA_RUN_H

#include <ode/ode.h>
#include <stddef.h>

#include "cpg.h"
#include "cpg_cvode.h"
#include "params.h"
#include "sense.h"

/* every geom can make at most 4 contacts with the plane: the records never run out */
#define TG_MAX_GROUND_REC (4 * (TG_MAX_SEG + TG_MAX_CONTACT))

/* One ground force of the last step. */
typedef struct {
    double pos[2], f[2]; /* where (m) and the force on the walker (N) */
    int contact;         /* contact point index, or -1 - segment for a fallen segment */
} tg_ground_rec;

/* A debounced touchdown (outcome.c). */
typedef struct {
    double t, x_cog, x_self, x_other; /* s; m: centre of gravity, this foot's and the other's reference x */
    int foot;                         /* 0 right, 1 left */
} tg_touchdown;

/* The reduced state of the Poincare section (poincare.h): at most the root height and pitch,
 * one angle per joint, their rates and the root's two velocities, u and v, two numbers per
 * contact point, one per segment and two for the global angle's rate. */
#define TG_MAX_SEC (2 * TG_MAX_JOINT + 5 + 2 * TG_MAX_NEURON + 2 * TG_MAX_CONTACT + TG_MAX_SEG + 2)

/* Finding the section between steps (poincare.c). It lives in the open stride (cur_stride) so
 * that a saved state carries it. */
typedef struct {
    double h_prev;              /* m: the right foot's lowest contact point above its contact height, last step */
    int have_h;                 /* h_prev is set */
    int prev_ok;                /* prev holds the reduced state of the last step (the foot was about to land) */
    int cand_ok;                /* cand: the state at the last crossing since the last right touchdown */
    double cand_t;              /* s: the time of that crossing (interpolated) */
    double prev[TG_MAX_SEC], cand[TG_MAX_SEC];
} tg_section_track;

/* A stride, right touchdown to right touchdown, and what the measures need of it. */
typedef struct {
    double t0, t1;                                   /* s */
    double phi_min, phi_max, dphi_min, dphi_max, dphi_sum; /* rad, rad/s; sum over its steps */
    double x0, x1;                                   /* centre of gravity x at its ends (m) */
    long n;                                          /* steps */
    double jmin[TG_MAX_JOINT], jmax[TG_MAX_JOINT];   /* joint angle extremes (rad), [njoint] */
    double tsq[TG_MAX_JOINT], tpeak[TG_MAX_JOINT];   /* joint torque: sum of squares, peak |T| (N m) */
    double smin[TG_MAX_SEG], smax[TG_MAX_SEG];       /* segment angle extremes (rad), [nseg] */
    double hat_dev;                                  /* sum over steps of |tilt segment angle - pi/2| */
    double flight;                                   /* s with neither foot down (debounced, before a fall) */
    double t_close;                                  /* s: the step at which its closing touchdown was confirmed */
    double t_sec0, t_sec1;                           /* s: its start and end sections (heel strikes); NaN if unknown */
    double rm_dist;                                  /* return-map distance from its start section to its end
                                                      * section (poincare.h), NaN when either is unknown */
    int sec_ok;                                      /* sec holds the reduced state at its start section */
    double sec[TG_MAX_SEC];
    tg_section_track track;                          /* the open stride only */
} tg_stride;

/* A debounced change of global state. */
typedef struct {
    double t;  /* s */
    int state; /* 1..6, 0 none */
} tg_state_change;

/* One line of events.csv (events.c). */
typedef struct {
    double t;
    char kind[16];
    char detail[192]; /* the longest text written: "ODE: " and ODE's message of at most 159 characters (odeguard.c) */
} tg_event;

struct tg_schedule;

typedef struct tg_sim {
    const tg_params *model;  /* the model as built from the files; never written */
    tg_params cur;           /* the run's parameters: the model as the schedule has made it */
    const tg_params *p;      /* = &cur: what every block reads */
    tg_registry *reg;        /* every schedulable number of the model: path, place, shape */

    /* ODE world (body.c, ground.c) */
    dWorldID world;
    dSpaceID space;          /* the walker's geoms; the ground plane is outside it */
    dGeomID plane;
    dJointGroupID contact_group;      /* this step's contact joints */
    dBodyID body[TG_MAX_SEG];         /* each segment's ODE body (merged segments share one), [nseg] */
    dGeomID seg_geom[TG_MAX_SEG];     /* capsule (sphere) per segment, [nseg] */
    dGeomID contact_geom[TG_MAX_CONTACT]; /* sphere per contact point, [ncontact] */
    dJointID joint[TG_MAX_JOINT];     /* NULL for torque-only or merged joints, [njoint] */
    dJointID plane2d;                 /* hinge_plane2d only */
    double axis0[TG_MAX_SEG][2];      /* segment axis (top to bottom) in its body's frame */
    double com_off[TG_MAX_SEG][2];    /* segment centre of mass in its ODE body's frame (m) */
    int primary[TG_MAX_SEG];          /* the first segment of its ODE body (merged fixed joints) */
    double proj_cs[TG_MAX_SEG][2];    /* ball_projection: cos, sin of the rotation last set */
    double mass_total;                /* kg, as built */

    /* ground (ground.c) */
    dJointFeedback fb[TG_MAX_GROUND_REC];
    tg_ground_rec rec[TG_MAX_GROUND_REC]; /* the last step's ground forces, [nrec] */
    int nrec;
    int spring_active[TG_MAX_CONTACT];    /* spring ground: the point is in the ground */
    double spring_anchor[TG_MAX_CONTACT][2]; /* spring ground: where it touched down (m) */
    int segment_touch[TG_MAX_SEG];        /* a fall_contact segment touched the ground this step */
    dGeomID geom_order[TG_MAX_SEG + TG_MAX_CONTACT]; /* the space's order after step 0 */
    int geom_tag[TG_MAX_SEG + TG_MAX_CONTACT];
    int ngeom_order;                      /* 0: not read yet */

    /* neural system (neural.c, cpg.c, cpg_cvode.c) */
    double u[TG_MAX_NEURON], v[TG_MAX_NEURON]; /* neuron states, [nneuron] */
    double y[TG_MAX_NEURON];                   /* outputs f(u) */
    double S[TG_MAX_NEURON];                   /* sensory input of this step */
    tg_cpg cpg;                                /* built from cur */
    tg_cpg_cvode *cvode;                       /* cpg_integrator = cvode */
    int cvode_state, cpg_changed;              /* CVODE restarts when the state or cpg changed */
    tg_cpg_cvode *shadow;                      /* numerics.cpg_shadow: CVODE on the same inputs */
    double u_sh[TG_MAX_NEURON], v_sh[TG_MAX_NEURON];
    double sh_sq[TG_MAX_NEURON], sh_max[TG_MAX_NEURON]; /* |f(u) - f(u_shadow)|: sum of squares, max */
    long sh_n;
    int sh_failed;
    struct tg_schedule *schedule;              /* schedule.c */

    /* torques (N m) */
    double Tm[TG_MAX_MUSCLE];                  /* per muscle, [nmuscle] */
    double Tr[TG_MAX_JOINT], Ti[TG_MAX_JOINT], Tp[TG_MAX_JOINT], Tj[TG_MAX_JOINT]; /* per joint */

    /* sensing (sense.c) */
    double th_raw[TG_MAX_SEG], w_raw[TG_MAX_SEG]; /* angles (continuous) and rates from ODE */
    double w_filt[TG_MAX_SEG];                 /* eq. 3.2's filtered rates */
    tg_sense s;
    double phi_prev, dphi_filt;

    double t;   /* s */
    long step;
    const char *failure; /* not the walker's doing (out of memory): the run stops, taga exits 1 */

    /* outcome tracking (outcome.c) */
    double start_height;                       /* m: height segment's centre of mass at t = 0 */
    int fallen, exploded;
    double fall_time;
    char fall_rule[64];
    int deb_on[2], raw_on_prev[2];             /* debounced and raw foot contact */
    double raw_on_since[2];
    int deb_state, raw_state;
    double raw_state_since;
    tg_touchdown *td;                          /* [ntd] */
    size_t ntd, captd;
    tg_stride *stride;                         /* closed strides, [nstride] */
    size_t nstride, capstride;
    tg_stride cur_stride;                      /* the open one */
    int cur_open;
    tg_state_change *seq;                      /* [nseq] */
    size_t nseq, capseq;
    tg_event *ev;                              /* events.csv, [nev] */
    size_t nev, capev;
    double x_start, x_settle;                  /* centre of gravity x at t = 0 and at settle_time */
    double flight_time;                        /* s after the start-up with neither foot down */
    int have_settle;
    int stride_closed;                         /* a stride closed on the last step */
    int stop_reason;                           /* STOP_*: why outcome.stop_when_converged ended the run */
    double changed_at; /* s: a state was loaded here with changed parameters (snapshot.c); the stable
                        * and convergence rules count from then, as from a scheduled change; -1 none */
} tg_sim;

enum { STOP_NONE, STOP_CONVERGED, STOP_HORIZON };

#endif
