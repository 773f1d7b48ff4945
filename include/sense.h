/* sense.h: what the neural system and the controllers sense at a step (sense.c).
 *
 * Plain data, free of ODE, so that the pure blocks (feedback, torques, global states) can be
 * computed and tested on a posed state. Angles follow Taga's convention (c/README.md,
 * "Conventions"): from the forward horizontal, clockwise, pi/2 vertical.
 */
#ifndef TAGA_SENSE_H
#define TAGA_SENSE_H

#include "params.h"

typedef struct {
    double th[TG_MAX_SEG];     /* segment angles (rad), [nseg] */
    double w[TG_MAX_SEG];      /* their rates (rad/s), filtered by eq. 3.2 when the filter is `sensed`, [nseg] */
    double jth[TG_MAX_JOINT];  /* joint angles angle(body1) - angle(body2) (rad), [njoint] */
    double jw[TG_MAX_JOINT];   /* their rates (rad/s), [njoint] */
    int on[2];                 /* foot loaded by the ground in the last step: s_ron, s_lon */
    int right_front;           /* s_r: the right foot's reference point is ahead of the left's */
    double phi, dphi;          /* global angle (rad) and rate (rad/s) as the neurons sense them */
    double phi_meas, dphi_meas; /* as measured (eq. 4.1), before any per-state replacement (4.5) */
    double sg[TG_NSTATE];      /* s_g1..s_g6 (0 or 1) */
    int state;                 /* the active global state 1..6, 0 when none holds */
    double cop[2];             /* centre of pressure (m), x and y */
    double cog[2], cogv[2];    /* centre of gravity (m) and its velocity (m/s) */
    int have_cop;              /* a centre of pressure has been seen (cop holds the last one) */
} tg_sense;

struct tg_sim;
/* Step 1 of the step: the bodies and the ground forces of the last step into s->s. */
void sense_read(struct tg_sim *s);

#endif
