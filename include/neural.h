/* neural.h: the rhythm generator's physics step with the configured integrator (neural.c). */
#ifndef TAGA_NEURAL_H
#define TAGA_NEURAL_H

#include "run.h"

/* Advance u, v over dt: Euler with numerics.cpg_substeps sub-steps (and CVODE's shadow beside
 * it), or CVODE. Returns 0, or -1 when the integrator failed. */
int neural_advance(tg_sim *s, double dt);

#endif
