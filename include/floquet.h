/* floquet.h: the gait's Floquet multipliers by finite differences on its Poincare section
 * (floquet.c), and `taga floquet`.
 *
 * The return map P takes the reduced state at a right heel strike (poincare.h) to the reduced
 * state at the next one. Its Jacobian J is estimated by central differences: each component c
 * of the base state x* (the section state of a converged gait) is set to x*_c + eps scale_c and
 * x*_c - eps scale_c (the ODE bodies placed consistently from the perturbed coordinates,
 * poincare_write), one stride is simulated from each, and
 *   J[r][c] = (P(x+)_r - P(x-)_r) / (2 eps scale_r)
 * is the derivative in scaled units (the same eigenvalues as in SI units).
 *
 * The direction along the flow and the section constraint: every perturbation stays on the
 * section h(x) = h(x*) (h: the right foot's lowest contact point above its contact height), the
 * root's height being the coordinate the constraint fixes (h is linear in it with slope 1, so
 * it is solved exactly). The Jacobian is then that of P in the section's own n - 1 coordinates
 * (every component but root.y): its eigenvalues are the n - 1 nontrivial multipliers, and the
 * trivial one (1 for the flow's monodromy matrix, the direction along the orbit, which a
 * section removes) does not appear. Perturbing off the section would also push the heel into
 * the ground at the heel strike, an impact, not a small perturbation.
 *
 * The simulation resolves contact onsets, gated torques and limits to whole time steps, so P
 * is a fine staircase: a perturbation that moves an event across a step boundary jumps P by a
 * step's worth of that event's impulse (for the 1991 walker about 0.1 to 0.4 in scaled units,
 * also the floor of its return-map distance). Each evaluation of P is therefore the mean over
 * `phases` starts moved along the orbit by (j + 1/2)/phases of a step, which leaves the
 * continuous map as it is and spreads every jump over the phases; and eps must be large
 * against the jumps (the default, 1, is 1 cm, 0.01 rad, 0.1 m/s or rad/s, 0.1 in u and v).
 */
#ifndef TAGA_FLOQUET_H
#define TAGA_FLOQUET_H

#include <jansson.h>

#include "params.h"
#include "snapshot.h"

#define FLOQUET_EPS 1.0      /* --eps: the default perturbation, in units of each component's scale */
#define FLOQUET_MAX_EPS 10.0 /* and its largest */
#define FLOQUET_PHASES 4     /* --phases: the default */
#define FLOQUET_MAX_PHASES 64

/* A map of n numbers: 0, or -1 when it cannot be evaluated at x. */
typedef int (*floquet_map_fn)(void *ctx, const double *x, double *y);
/* Put x back onto the section by changing its dependent component: 0, or -1. */
typedef int (*floquet_project_fn)(void *ctx, double *x);

/* The Jacobian of f at x by central differences, on the section when dep >= 0: for each
 * component c other than dep, x +- eps scale_c e_c (then proj, when not NULL, moves x[dep] back
 * onto the section), and
 *   J[r * m + c] = (f(x+)_r - f(x-)_r) / (2 eps scale_r)
 * over the components other than dep (m = n - 1; dep < 0: all of them, m = n). Returns 0, or
 * -1 (the failing component in *bad_col when not NULL) when f or proj failed. */
int floquet_jacobian(floquet_map_fn f, floquet_project_fn proj, void *ctx, int n, int dep, const double *x,
                     const double *scale, double eps, double *J, int *bad_col);

/* `taga floquet` */
typedef struct {
    double at;      /* the section is the first right heel strike after this time where the gait has converged */
    double eps;     /* the perturbation, in units of each component's scale (poincare.h) */
    int phases;     /* each evaluation of P averaged over this many starts within a step */
    const char *dir; /* DIR/floquet.json and DIR/section.state */
    int quiet;
} floquet_opts;

/* Run to the section, estimate the Jacobian and its multipliers, fill out (floquet.json).
 * Returns 0; 1 (with err) when the output cannot be written, out of memory, or the walker has
 * no section to analyse (it fell, or never struck with its right heel after `at`); 2 for a
 * model that cannot be saved (numerics.planar). */
int floquet_command(const tg_params *p, tg_registry *reg, const snapshot_info *info, const floquet_opts *o,
                    json_t *out, yt_error *err);

#endif
