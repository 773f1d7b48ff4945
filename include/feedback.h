/* feedback.h: the sensory input S_i (feedback.c), free of ODE. */
#ifndef TAGA_FEEDBACK_H
#define TAGA_FEEDBACK_H

#include "params.h"
#include "sense.h"

/* Gate value (0 or 1) for the sensed state. */
double gate_value(const tg_gate *g, const tg_sense *s);
/* S_i = F sum_rows gain x feature x gate, [nneuron]. */
void feedback_compute(const tg_params *p, const tg_sense *s, double *S);

#endif
