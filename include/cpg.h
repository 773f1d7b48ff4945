/* cpg.h: the neural rhythm generator of eq. 2.1-2.2 (cpg.c), free of ODE.
 *
 *   tau_i du_i/dt  = -u_i - beta f(v_i) + sum_j w0_ij f(u_j) + u0 + Q_i + S_i
 *   tau'_i dv_i/dt = -v_i + f(u_i),       Q_i = sum_k s_gk sum_j wk_ij f(u_j)
 *
 * with the rhythmic input of Taga 1995 Part II (neurons.rhythmic_input) added to u0:
 *   u0 + d_i(t),  d_i(t) = w_i A sin(2 pi t / T + phase),
 * held over each physics step at the step's start time, as S_i is (cpg_input).
 */
#ifndef TAGA_CPG_H
#define TAGA_CPG_H

#include "params.h"

/* f(u) = max(0, u) */
static inline double tg_f(double u) { return u > 0 ? u : 0; }

/* The generator's coefficients as the integrators use them: the weight matrices as compressed
 * rows of their non-zero entries. */
typedef struct {
    int n;                               /* neurons */
    double tau[TG_MAX_NEURON];           /* tau_i (s), [n] */
    double tv[TG_MAX_NEURON];            /* the v equation's time constant: tau'_i, or tau_i (eq. 3.1), [n] */
    double beta, u0;                     /* adaptation gain (1), tonic input (1) */
    int drive;                           /* the rhythmic input acts: its amplitude and a weight are not 0 */
    double drive_amp, drive_period, drive_phase; /* A (units of u0), T (s), phase (rad) */
    double drive_w[TG_MAX_NEURON];       /* w_i, each neuron's share, [n] */
    int start[TG_NSTATE + 1][TG_MAX_NEURON + 1]; /* row starts; matrix 0 is w0, 1..6 are w^k, [7][n+1] */
    unsigned char col[TG_NSTATE + 1][TG_MAX_NEURON * TG_MAX_NEURON]; /* column of each entry */
    double val[TG_NSTATE + 1][TG_MAX_NEURON * TG_MAX_NEURON];        /* its weight */
} tg_cpg;

/* Built from the parameters; rebuild it whenever a neural parameter changes. */
void cpg_build(const tg_params *p, tg_cpg *c);
/* du/dt and dv/dt, with S (the sensory input, [n]) and sg (the global states, [6]) held. */
void cpg_rhs(const tg_cpg *c, const double *u, const double *v, const double *S, const double *sg,
             double *du, double *dv);
/* Q_i = sum_k s_gk sum_j wk_ij y_j, the state-dependent coupling of eq. 2.2, alone. */
void cpg_coupling(const tg_cpg *c, const double *y, const double *sg, double *Q);
/* The rhythmic input d_i(t) into d ([n]); 0 when it is off (no block, amplitude 0 or no weight),
 * then d is left as it is. */
int cpg_drive(const tg_cpg *c, double t, double *d);
/* What the integrators hold over the physics step from t as the sensory input: S itself when the
 * rhythmic input is off (the run is then the one without it, bit for bit), else S_i + d_i(t) in
 * buf ([n]), returned. */
const double *cpg_input(const tg_cpg *c, double t, const double *S, double *buf);
/* One explicit Euler step of length h (eq. 3.1); u, v updated in place. */
void cpg_euler_step(const tg_cpg *c, double *u, double *v, const double *S, const double *sg, double h);

#endif
