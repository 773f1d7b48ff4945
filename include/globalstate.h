/* globalstate.h: the global angle (eq. 4.1) and the global states (eq. 4.3/4.4), free of ODE. */
#ifndef TAGA_GLOBALSTATE_H
#define TAGA_GLOBALSTATE_H

#include "params.h"

double global_angle(const double cop[2], const double cog[2]);                       /* rad */
double global_angle_rate(const double cop[2], const double cog[2], const double cogv[2]); /* rad/s */
/* Fills sg[6] (0 or 1) and returns the active state (1..6) or 0. */
int global_states(const tg_params *p, const int on[2], int right_front, double phi, double *sg);

#endif
