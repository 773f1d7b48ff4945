/* torque.h: the torques of eq. 2.3 (torque.c), free of ODE. */
#ifndef TAGA_TORQUE_H
#define TAGA_TORQUE_H

#include "params.h"
#include "sense.h"

/* Muscle torques T_mr (N m), [nmuscle], from the neuron outputs y [nneuron]. */
void muscles_compute(const tg_params *p, const double *y, const tg_sense *s, double *Tm);
/* Per joint (N m, [njoint]): rhythmic Tr, impedance Ti, passive limits Tp and their sum Tj. */
void joint_torques(const tg_params *p, const double *Tm, const tg_sense *s, double *Tr,
                   double *Ti, double *Tp, double *Tj);

/* The always-on viscosity's part of a joint's passive torque at joint rate jw (Taga 1995 b1, b2):
 * in Tp, and in the trace's Tv_<joint>. */
static inline double joint_viscosity_torque(const tg_joint *j, double jw) { return -j->viscosity * jw; }

#endif
