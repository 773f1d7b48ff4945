/* blocks.h: the blocks of Taga's diagram as pure functions of the parameters and the sensed
 * state, so that each can be unit tested without a physics world. */
#ifndef TAGA_BLOCKS_H
#define TAGA_BLOCKS_H

#include "params.h"
#include "sim.h"

/* f(u) = max(0, u) */
static inline double tg_f(double u) { return u > 0 ? u : 0; }

/* Gate value (0 or 1) for the sensed state. */
double gate_value(const tg_gate *g, const tg_sense *s);

/* Neural rhythm generator (cpg.c), built from the parameters: the weight matrices kept as
 * their non-zero entries. Rebuild it (cpg_build) whenever a neural parameter changes. */
void cpg_build(const tg_params *p, tg_cpg *c);
/* Right-hand side of eq. 2.1-2.2: du/dt and dv/dt, with S and the global state held. */
void cpg_rhs(const tg_cpg *c, const double *u, const double *v, const double *S, const double *sg,
             double *du, double *dv);
/* One explicit Euler step of length h (the update of eq. 3.1); u, v updated in place. */
void cpg_euler_step(const tg_cpg *c, double *u, double *v, const double *S, const double *sg, double h);
/* Advance the generator over one physics step dt with the configured integrator. */
int cpg_advance(tg_sim *s, double dt);

/* SUNDIALS CVODE for the generator (cpg_cvode.c): BDF with Newton iterations and a dense
 * (or diagonal) linear solver; S and the state held over [t0, t1]; the solver restarts only
 * when `restart` is set (the right-hand side jumped), otherwise it continues its history. */
typedef struct tg_cpg_cvode tg_cpg_cvode;
tg_cpg_cvode *cvode_create(int n, double rtol, double atol, int diagonal);
int cvode_advance(tg_cpg_cvode *c, const tg_cpg *cpg, double *u, double *v, const double *S,
                  const double *sg, double t0, double t1, int restart);
long cvode_steps(const tg_cpg_cvode *c); /* internal steps taken so far */
const char *cvode_failure(const tg_cpg_cvode *c); /* CVODE's name for the last failure */
void cvode_free(tg_cpg_cvode *c);
/* The solver's history since its last (re)initialisation, as the inputs that built it: the
 * state and time it restarted from, then one row per physics step (t1, S[n], sg[6]). A saved
 * state carries it; cvode_replay feeds it to a new solver, which then holds the same history
 * bit for bit and leaves u, v at the values the original reached. */
typedef struct {
    int started;
    long steps_before; /* internal steps before the last reinitialisation */
    double t_init;
    const double *x_init; /* 2n: u then v */
    const double *log;
    size_t nlog;
} cvode_hist;
int cvode_history(const tg_cpg_cvode *c, cvode_hist *h);
int cvode_replay(tg_cpg_cvode *c, const tg_cpg *cpg, const cvode_hist *h, double *u, double *v);

/* Sensory input S_i (feedback.c). */
void feedback_compute(const tg_params *p, const tg_sense *s, double *S);

/* Torques (torque.c): muscle torques T_mr, then per-joint rhythmic, impedance and passive. */
void muscles_compute(const tg_params *p, const double *y, const tg_sense *s, double *Tm);
void joint_torques(const tg_params *p, const double *Tm, const tg_sense *s, double *Tr,
                   double *Ti, double *Tp, double *Tj);

/* Global angle and states (globalstate.c). */
double global_angle(const double cop[2], const double cog[2]);
double global_angle_rate(const double cop[2], const double cog[2], const double cogv[2]);
/* Fills sg[6] and returns the active state (1..6) or 0. */
int global_states(const tg_params *p, const int on[2], int right_front, double phi, double *sg);

/* Ground contact softness (ground.c): ERP = h k / (h k + b), CFM = 1 / (h k + b). */
void contact_erp_cfm(double h, double k, double b, double *erp, double *cfm);

#endif
