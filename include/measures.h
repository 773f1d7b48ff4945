/* measures.h: the gait measures of a run and the one "stable" rule (measures.c). */
#ifndef TAGA_MEASURES_H
#define TAGA_MEASURES_H

#include "run.h"

typedef struct {
    int n;            /* strides used */
    size_t first;     /* index of the first of them in s->stride */
    double period;    /* s */
    double speed;     /* m/s, of the centre of gravity */
    double step_length; /* m */
    double phi_amp, phi_mean; /* rad: half the mean peak-to-peak, mean of the stride midpoints */
    double dphi_mean, dphi_amp; /* rad/s */
} tg_gait;

/* Gait measures over strides that start at or after t0 and end at or before t1 (the last
 * `last` of them when last > 0); NaN where there is none. */
tg_gait measures_gait(const tg_sim *s, double t0, double t1, int last);
/* The walker's outcome: exploded, fell, stalled or walking. */
const char *measures_outcome(const tg_sim *s);
/* When scheduled change i has finished changing (fired + ramp or duration), or -1. */
double measures_change_done(const tg_sim *s, int i);
/* "Stable" (c/README.md, "Outcome"): 1, 0, or -1 when the run is too short to judge; *since is
 * when the last change finished (the settle time when there is none, -1 if one never came).
 * By outcome.measure.stable_rule: `hold` (the default) or `horizon`. */
int measures_stable(const tg_sim *s, double *since);
/* The same, and *early (may be NULL): 1 when the horizon rule judged the run at its
 * convergence, before the horizon had passed. */
int measures_stable_rule(const tg_sim *s, double *since, int *early);
/* The gait's convergence onto its limit cycle (outcome.limit_cycle): the index of the stride
 * at whose end the return-map distance had been below tol for `strides` consecutive strides,
 * all beginning after the start-up and after the last scheduled change had finished (as the
 * stable rule counts them), and *at the time that closing touchdown was confirmed; -1 (and
 * *at NaN) if it never was, or a scheduled change has not come yet. at may be NULL. */
long measures_converged(const tg_sim *s, double *at);
/* With stable_rule horizon: when the horizon ends (the last change finished plus
 * outcome.measure.horizon), the time from which nothing changes the verdict; -1 under the hold
 * rule or while a scheduled change has not come or not finished. */
double measures_horizon_end(const tg_sim *s);
/* The horizon has passed (within half a step: a run of that length ends on the step nearest to
 * it), so that the horizon rule's verdict is decided; 0 under the hold rule or before. */
int measures_horizon_passed(const tg_sim *s);
/* Global states over [t0, t1] (the state before t0 counts as where it starts): the changes that
 * do not go to the next state (*violations) and the whole cycles sg1..sg6 (*cycles), as
 * summary.json counts state_order_violations and state_cycles. */
void measures_state_order(const tg_sim *s, double t0, double t1, int *violations, int *cycles);
/* 1 when over [t0, t1] every change goes to the next state and at least one whole cycle happened. */
int measures_states_in_order(const tg_sim *s, double t0, double t1);

#endif
