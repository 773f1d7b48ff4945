/* torque.c: generation of torques (thesis 2.5, eq. 2.3).
 *
 * Rhythmic force controller: each muscle's torque T_mr is a sum of terms gain x f(u_j)
 * (or x f(u_j) f(u_k)), the gain fixed or chosen by the global state, each term gated.
 * Muscles add into the joints they cross, each with a sign. Impedance controller: per joint
 * and gate, -k (angle - set) - b d(angle)/dt, on the joint angle or on the absolute angle of
 * a segment (then signed so that it turns that segment's side of the joint back), or one-sided
 * (each part only where it has the row's sign: Taga 1995's knee). Passive torques (Fig. 2.4): a
 * spring and damper past each limit angle (the upper limit may have its own), plus an always-on
 * viscosity where a joint has one (Taga 1995 b1, b2). Joint torque = rhythmic + impedance + passive.
 */
#include <math.h>

#include "torque.h"

#include "feedback.h"

void muscles_compute(const tg_params *p, const double *y, const tg_sense *s, double *Tm)
{
    for (int m = 0; m < p->nmuscle; m++) {
        const tg_muscle *mu = &p->muscle[m];
        double T = 0;
        for (int k = 0; k < mu->nterm; k++) {
            const tg_term *t = &mu->term[k];
            double g = gate_value(&t->gate, s);
            if (g == 0) continue;
            double gain = t->gain[0];
            if (t->per_state) {
                gain = 0;
                for (int q = 0; q < TG_NSTATE; q++) gain += s->sg[q] * t->gain[q];
            }
            double out = y[t->n1];
            if (t->n2 >= 0) out *= y[t->n2];
            T += gain * out * g;
        }
        Tm[m] = T;
    }
}

static double limit_torque(const tg_limit *l, double th, double w)
{
    if (!l->enabled) return 0;
    double pen = 0;
    if (l->has_upper && th > l->upper) pen = th - l->upper;       /* > 0: push back down */
    else if (l->has_lower && th < l->lower) pen = th - l->lower;  /* < 0: push back up */
    else return 0;
    double spring = l->spring_step ? (pen > 0 ? 1 : -1) : pen;
    double damp = l->damping_proportional ? fabs(pen) : 1;
    double k = pen > 0 && l->has_k_upper ? l->k_upper : l->k;
    double b = pen > 0 && l->has_b_upper ? l->b_upper : l->b;
    return -k * spring - b * damp * w;
}

void joint_torques(const tg_params *p, const double *Tm, const tg_sense *s, double *Tr,
                   double *Ti, double *Tp, double *Tj)
{
    for (int j = 0; j < p->njoint; j++) Tr[j] = Ti[j] = 0;
    for (int m = 0; m < p->nmuscle; m++) {
        const tg_muscle *mu = &p->muscle[m];
        for (int k = 0; k < mu->njoint; k++) Tr[mu->joint[k]] += mu->sign[k] * Tm[m];
    }
    for (int r = 0; r < p->nimp; r++) {
        const tg_impedance *im = &p->imp[r];
        double g = gate_value(&im->gate, s);
        if (g == 0) continue;
        double th = im->angle == IMP_SEGMENT ? s->th[im->seg] : s->jth[im->joint];
        double w = im->angle == IMP_SEGMENT ? s->w[im->seg] : s->jw[im->joint];
        double dev = th - im->set;
        double bscale = im->damping_abs_dev ? fabs(dev) : 1;
        /* on a segment's own angle, the torque turns that segment's side of the joint back */
        if (!im->one_sided) {
            Ti[im->joint] += g * im->side * (-im->k * dev - im->b * bscale * w);
            continue;
        }
        /* one-sided: the stiffness and the damping part each only where it has that sign */
        double tk = im->side * -im->k * dev, tb = im->side * -im->b * bscale * w;
        if (tk * im->one_sided < 0) tk = 0;
        if (tb * im->one_sided < 0) tb = 0;
        Ti[im->joint] += g * (tk + tb);
    }
    for (int j = 0; j < p->njoint; j++) {
        Tp[j] = limit_torque(&p->joint[j].limit, s->jth[j], s->jw[j]);
        if (p->joint[j].viscosity != 0) Tp[j] += joint_viscosity_torque(&p->joint[j], s->jw[j]);
        Tj[j] = Tr[j] + Ti[j] + Tp[j];
    }
}
