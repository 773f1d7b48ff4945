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
/* "Stable" (README, "Outcome"): 1, 0, or -1 when the run is too short to judge; *since is
 * when the last change finished (the settle time when there is none, -1 if one never came). */
int measures_stable(const tg_sim *s, double *since);

#endif
