/* poincare.h: the gait's Poincare section and its return map (poincare.c).
 *
 * The section is the right heel strike: the instant the right foot's lowest contact point
 * comes down through its contact height (the contact sphere's radius above the ground with ODE
 * contacts; the ground itself with Taga's springs), found between two steps by linear
 * interpolation of that height and taken only when the outcome module confirms it as a right
 * touchdown (outcome.c: the contact held for measure.debounce). The state there is the reduced
 * state below, interpolated between the same two steps, so that it does not depend on where
 * the steps fall.
 *
 * The reduced state: what carries the gait from one stride to the next, without what grows
 * along the walk (forward position, time). In this order:
 *   - the body's planar generalised coordinates: the height of the root point
 *     (initial.root: its segment and point; the forward position is left out), the root
 *     segment's angle (its pitch), and one angle per hinge joint of the kinematic tree (joints
 *     of type hinge from the root outwards; fixed joints keep their segments' relative angle and
 *     torque-only joints are no part of the tree): the joint angle, angle(body1) - angle(body2);
 *     a segment of length 0 is a point (the 1991 walker's HAT, a point mass on which no torque
 *     acts and whose angle nothing senses): it has no pitch, its rotation is held, and a hinge
 *     to it is measured by the other segment's own angle (`angle.<segment>`);
 *   - their velocities: the root point's forward and vertical velocity, then the rates of the
 *     angles above;
 *   - the neurons' u, then their v (eq. 2.1);
 *   - Taga's spring ground only: per contact point, where its anchor is relative to the point
 *     (x, y; 0 while the point is off the ground): the springs' memory of where they touched;
 *   - angular_velocity_filter mode `sensed` only: each body's filtered rate (eq. 3.2), the
 *     filter's memory (mode `bodies` filters the bodies' own angular velocities, which are in
 *     the state already; `off` has none);
 *   - global_angle rate_filter_tau > 0 only: the filtered rate of the global angle; rate
 *     `difference` only: the global angle of the last step.
 * Not included: the ground forces of the last step (sensed at the next step: a one-step lag,
 * recomputed from the bodies), CVODE's history (numerics, not dynamics), the schedule's and the
 * outcome's bookkeeping.
 *
 * The return-map distance between two such states is a scaled RMS:
 *   d(a, b) = sqrt(mean over components i of ((a_i - b_i) / scale_i)^2)
 * with scale_i 0.01 m for heights and anchors, 0.01 rad for angles, 0.1 m/s and 0.1 rad/s for
 * velocities and rates (the gait's own frequency, about 10 rad/s, times the first two), 0.1
 * for u and v (dimensionless; they swing over about 1 to 10). d = 1 means, on average, 1 cm,
 * 0.01 rad or 0.1 in a neuron's state.
 */
#ifndef TAGA_POINCARE_H
#define TAGA_POINCARE_H

#include <stddef.h>

#include "run.h"

#define SEC_SCALE_LENGTH 0.01  /* m */
#define SEC_SCALE_ANGLE 0.01   /* rad */
#define SEC_SCALE_SPEED 0.1    /* m/s */
#define SEC_SCALE_RATE 0.1     /* rad/s */
#define SEC_SCALE_NEURON 0.1   /* u, v */

typedef enum {
    SEC_ROOT_Y,     /* m: the root point's height */
    SEC_ANGLE,      /* rad: segment i's angle */
    SEC_JOINT,      /* rad: joint i's angle */
    SEC_ROOT_VX,    /* m/s */
    SEC_ROOT_VY,    /* m/s */
    SEC_RATE,       /* rad/s: segment i's angular velocity (Taga's sense) */
    SEC_JOINT_RATE, /* rad/s: joint i's */
    SEC_U,          /* neuron i */
    SEC_V,
    SEC_ANCHOR_X,   /* m: contact i's spring anchor minus the point (0 when off the ground) */
    SEC_ANCHOR_Y,
    SEC_FILTER,     /* rad/s: segment i's filtered rate (mode sensed) */
    SEC_DPHI_FILTER, /* rad/s: the filtered global-angle rate */
    SEC_PHI_PREV    /* rad: the last step's global angle (rate: difference) */
} sec_kind;

typedef struct {
    sec_kind kind;
    int i;        /* the segment, joint, neuron or contact */
    double scale; /* its unit in the distance */
} sec_comp;

/* The components of a model's reduced state, and the kinematic tree that places the bodies. */
typedef struct {
    int n;                 /* components, [n] <= TG_MAX_SEC */
    sec_comp c[TG_MAX_SEC];
    int npos;              /* the first npos components are the coordinates (positions) */
    int nseg;              /* segments in the order they are placed from the root, [nseg] */
    int order[TG_MAX_SEG];
    int via[TG_MAX_SEG];   /* the joint that places order[k] from an earlier segment (-1: the root) */
    int from[TG_MAX_SEG];  /* that earlier segment */
    int coord[TG_MAX_SEG]; /* the component giving order[k]'s angle (-1: held, or fixed to `from`) */
} sec_layout;

/* The layout of the parameters' reduced state (it depends only on the model's structure). */
void poincare_layout(const tg_params *p, sec_layout *L);
/* A component's name: root.y, angle.<seg>, joint.<joint>, root.vx, root.vy, rate.<seg>,
 * joint_rate.<joint>, u.<neuron>, v.<neuron>, anchor_x.<contact>, anchor_y.<contact>,
 * filter.<seg>, dphi_filter, phi_prev. */
void poincare_name(const tg_params *p, const sec_comp *c, char *buf, size_t n);
/* The run's reduced state now, x[L->n]. */
void poincare_read(const tg_sim *s, const sec_layout *L, double *x);
/* Put the run into the reduced state x: the ODE bodies placed from the root outwards so that
 * every joint holds (rotations and angular velocities from the angles and rates, then each
 * body's position and velocity from its joint's point on the body placed before it; the root
 * point keeps its forward position), the neurons, the spring anchors and the filters' memory.
 * For floquet: the continued run is another run from there. numerics.planar must be
 * ball_projection. Returns 0, or -1 when x is not finite. */
int poincare_write(tg_sim *s, const sec_layout *L, const double *x);
/* The scaled RMS distance between two reduced states (above). */
double poincare_distance(const sec_layout *L, const double *a, const double *b);
/* How far the right foot's lowest contact point is above its contact height (m; <= 0 on the
 * ground), and that point's index (-1: the model has no right contact point). */
double poincare_height(const tg_sim *s, int *contact);

/* Called after every step, before the touchdowns are tracked: finds the section crossings. */
void poincare_track(tg_sim *s);
/* At a confirmed right touchdown: the reduced state at the crossing that began it into x and
 * its time into *t; 1, or 0 when there was none since the last right touchdown (a run that
 * starts on the right foot) or it could not be interpolated. Clears it. */
int poincare_take(tg_sim *s, double *x, double *t);

/* Convergence over the closed strides: the index of the first stride j at whose end the last
 * k strides (j - k + 1 .. j, each beginning at or after `from`) had return-map distances below
 * tol and their k + 1 heel strikes lie within tol of each other, every pair (so that a slow
 * drift does not pass for a cycle); -1 if there is none. k <= TG_MAX_LC_STRIDES. */
long poincare_converged(const tg_sim *s, double from, double tol, int k);

#endif
