/* cpg_cvode.h: SUNDIALS CVODE for the rhythm generator (cpg_cvode.c), free of ODE.
 *
 * BDF with Newton iterations and a dense (or diagonal) linear solver; S and the global state
 * held over [t0, t1]; the solver is built anew only when `restart` is set (the right-hand side
 * jumped), otherwise it continues its history. */
#ifndef TAGA_CPG_CVODE_H
#define TAGA_CPG_CVODE_H

#include <stddef.h>

#include "cpg.h"

typedef struct tg_cpg_cvode tg_cpg_cvode;
tg_cpg_cvode *cvode_create(int n, double rtol, double atol, int diagonal);
int cvode_advance(tg_cpg_cvode *c, const tg_cpg *cpg, double *u, double *v, const double *S,
                  const double *sg, double t0, double t1, int restart);
long cvode_steps(const tg_cpg_cvode *c);          /* internal steps taken so far */
const char *cvode_failure(tg_cpg_cvode *c); /* the SUNDIALS call that failed and its flag */
void cvode_free(tg_cpg_cvode *c);

/* The solver's history since its last (re)start, as the inputs that built it: the state and
 * time it restarted from, then one row per physics step (t1, S[n], sg[6]). A saved state
 * carries it; cvode_replay feeds it to a new solver, which then holds the same history bit for
 * bit and leaves u, v at the values the original reached. */
typedef struct {
    int started;
    long steps_before;    /* internal steps before the last restart */
    double t_init;        /* s */
    const double *x_init; /* [2n]: u then v */
    const double *log;    /* [nlog][1 + n + 6] */
    size_t nlog;
} cvode_hist;
int cvode_history(const tg_cpg_cvode *c, cvode_hist *h);
int cvode_replay(tg_cpg_cvode *c, const tg_cpg *cpg, const cvode_hist *h, double *u, double *v);

#endif
