/* sense.c: step 1 of the step, what the neural system senses (thesis 2.3-2.4, 3.6.1): the
 * segment angles and their rates (filtered by eq. 3.2 when numerics.angular_velocity_filter
 * is `sensed`), the joint angles, the feet's contacts and the centre of pressure from the
 * ground forces of the last step, the centre of gravity, the global angle (eq. 4.1) and its
 * rate, which foot is in front, and the global state (eq. 4.3/4.4); with
 * global_angle.sensed = per_state the neurons sense each state's constants instead (4.5). */
#include "sense.h"

#include <math.h>

#include "body.h"
#include "globalstate.h"
#include "ground.h"
#include "run.h"

void sense_read(tg_sim *s)
{
    const tg_params *p = s->p;
    tg_sense *se = &s->s;
    body_read(s);
    for (int i = 0; i < p->nseg; i++) {
        se->th[i] = s->th_raw[i];
        if (p->filter == FILTER_SENSED && s->step > 0)
            s->w_filt[i] = p->filter_alpha * s->w_filt[i] + (1 - p->filter_alpha) * s->w_raw[i];
        else s->w_filt[i] = s->w_raw[i];
        se->w[i] = s->w_filt[i];
    }
    for (int j = 0; j < p->njoint; j++) {
        const tg_joint *jt = &p->joint[j];
        double t1 = jt->body1 == TG_GROUND ? 0 : se->th[jt->body1];
        double t2 = jt->body2 == TG_GROUND ? 0 : se->th[jt->body2];
        double w1 = jt->body1 == TG_GROUND ? 0 : se->w[jt->body1];
        double w2 = jt->body2 == TG_GROUND ? 0 : se->w[jt->body2];
        se->jth[j] = t1 - t2;
        se->jw[j] = w1 - w2;
    }
    /* contacts and centre of pressure from the ground forces of the last step */
    double fsum = 0, fx = 0, fy = 0;
    double load[2];
    ground_foot_load(s, load);
    for (int r = 0; r < s->nrec; r++) {
        const tg_ground_rec *g = &s->rec[r];
        if (g->contact < 0 || g->f[1] <= 0) continue;
        fsum += g->f[1];
        fx += g->f[1] * g->pos[0];
        fy += g->f[1] * g->pos[1];
    }
    se->on[0] = load[0] > 0;
    se->on[1] = load[1] > 0;
    if (fsum > 0) {
        se->cop[0] = fx / fsum;
        se->cop[1] = fy / fsum;
        se->have_cop = 1;
    }
    body_cog(s, se->cog, se->cogv);
    if (se->have_cop) {
        se->phi_meas = global_angle(se->cop, se->cog);
        double rate = p->dphi_kind == DPHI_COG_VELOCITY ? global_angle_rate(se->cop, se->cog, se->cogv)
                                                        : (s->step > 0 ? (se->phi_meas - s->phi_prev) / p->dt : 0);
        if (p->dphi_filter_tau > 0 && s->step > 0)
            s->dphi_filt += p->dt / (p->dphi_filter_tau + p->dt) * (rate - s->dphi_filt);
        else s->dphi_filt = rate;
        se->dphi_meas = s->dphi_filt;
    }
    s->phi_prev = se->phi_meas;
    double xr[2], xl[2];
    body_point_at(s, &p->foot_ref[0], xr);
    body_point_at(s, &p->foot_ref[1], xl);
    se->right_front = xr[0] > xl[0];
    se->state = global_states(p, se->on, se->right_front, se->phi_meas, se->sg);
    se->phi = se->phi_meas;
    se->dphi = se->dphi_meas;
    if (p->phi_source == PHI_PER_STATE && se->state > 0 && s->t >= p->per_state_from - 1e-12) {
        se->phi = p->phi_const[se->state - 1];
        se->dphi = p->dphi_const[se->state - 1];
    }
}
