/* globalstate.c: the global angle (thesis 2.3, eq. 4.1) and the six global states (2.6).
 *
 * Phi is the angle between the horizontal and the line from the centre of pressure (COP) of
 * the feet to the centre of gravity (COG): Phi = acos((x_COP - x_COG) / |COG - COP|), pi/2
 * when the COG is above the COP, growing as the COG passes ahead of it. Its rate is the
 * angular velocity of the COG about the COP (global_angle.rate = cog_velocity) or the
 * difference of successive values (difference).
 */
#include "globalstate.h"

#include <math.h>

double global_angle(const double cop[2], const double cog[2])
{
    double dx = cop[0] - cog[0], dy = cop[1] - cog[1];
    double r = sqrt(dx * dx + dy * dy);
    if (r <= 0) return M_PI / 2;
    double c = dx / r;
    if (c > 1) c = 1;
    if (c < -1) c = -1;
    return acos(c);
}

double global_angle_rate(const double cop[2], const double cog[2], const double cogv[2])
{
    double X = cog[0] - cop[0], Y = cog[1] - cop[1];
    double r2 = X * X + Y * Y;
    if (r2 <= 0) return 0;
    return (Y * cogv[0] - X * cogv[1]) / r2;
}

int global_states(const tg_params *p, const int on[2], int right_front, double phi, double *sg)
{
    int ron = on[0] != 0, lon = on[1] != 0;
    int sr = right_front != 0, sl = !sr;
    int before = phi < p->phi_threshold, after = phi > p->phi_threshold;
    if (p->states_def == STATES_EQ44) { before = sr; after = sl; }
    /* eq. 4.3; eq. 4.4 replaces 1(pi/2 - Phi) by s_r in single right support, by s_l in left */
    sg[0] = ron && lon && sr;
    sg[1] = ron && !lon && before;
    sg[2] = ron && !lon && after;
    sg[3] = lon && ron && sl;
    if (p->states_def == STATES_EQ44) { before = sl; after = sr; }
    sg[4] = lon && !ron && before;
    sg[5] = lon && !ron && after;
    for (int k = 0; k < TG_NSTATE; k++)
        if (sg[k] != 0) return k + 1;
    return 0;
}
