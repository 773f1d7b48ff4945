/* measures.c: the gait measures of a run (mean speed, stride, global-angle amplitudes over
 * strides), its outcome name, the one "stable" rule the whole project uses (by
 * outcome.measure.stable_rule: `hold` or `horizon`), and the gait's convergence onto its limit
 * cycle. */
#include "measures.h"

#include <math.h>
#include <string.h>

#include "body.h"
#include "poincare.h"
#include "schedule.h"

const char *measures_outcome(const tg_sim *s)
{
    if (s->exploded) return "exploded";
    if (s->fallen) return "fell";
    /* survived: walking, unless long enough to judge and no forward stride came after the
     * start-up (standing, stepping in place, or going backwards) */
    const tg_params *p = s->p;
    if (!s->have_settle || s->t <= p->settle_time) return "walking";
    tg_gait g = measures_gait(s, p->settle_time, s->t, p->last_cycles);
    double cog[2], cogv[2];
    body_cog(s, cog, cogv);
    double progress = (cog[0] - s->x_settle) / (s->t - p->settle_time);
    if (g.n == 0 || !(progress >= p->min_speed)) return "stalled";
    return "walking";
}

tg_gait measures_gait(const tg_sim *s, double t0, double t1, int last)
{
    tg_gait g;
    memset(&g, 0, sizeof g);
    g.period = g.speed = g.step_length = g.phi_amp = g.phi_mean = g.dphi_mean = g.dphi_amp = NAN;
    size_t first = s->nstride, end = 0;
    for (size_t i = 0; i < s->nstride; i++) {
        if (s->stride[i].t0 < t0 || s->stride[i].t1 > t1) continue;
        if (first == s->nstride) first = i;
        end = i + 1;
    }
    if (first >= end) return g;
    if (last > 0 && end - first > (size_t)last) first = end - (size_t)last;
    double per = 0, amp = 0, damp = 0, dsum = 0, mid = 0;
    long n = 0;
    for (size_t i = first; i < end; i++) {
        const tg_stride *st = &s->stride[i];
        per += st->t1 - st->t0;
        amp += (st->phi_max - st->phi_min) / 2;
        mid += (st->phi_max + st->phi_min) / 2;
        damp += (st->dphi_max - st->dphi_min) / 2;
        dsum += st->dphi_sum;
        n += st->n;
    }
    g.n = (int)(end - first);
    g.first = first;
    g.period = per / g.n;
    g.phi_amp = amp / g.n;
    g.phi_mean = mid / g.n;
    g.dphi_amp = damp / g.n;
    g.dphi_mean = dsum / (double)n;
    g.speed = (s->stride[end - 1].x1 - s->stride[first].x0) / (s->stride[end - 1].t1 - s->stride[first].t0);
    double sl = 0;
    int ns = 0;
    for (size_t k = 0; k < s->ntd; k++)
        if (s->td[k].t >= s->stride[first].t0 && s->td[k].t <= s->stride[end - 1].t1) {
            sl += s->td[k].x_self - s->td[k].x_other;
            ns++;
        }
    if (ns) g.step_length = sl / ns;
    return g;
}

/* When scheduled change i has finished changing (fired + ramp or duration), or -1. */
double measures_change_done(const tg_sim *s, int i)
{
    double t = schedule_fired(s, i);
    if (t < 0) return -1;
    const tg_sched *c = &s->p->sched[i];
    return t + (c->action == SCH_FORCE ? c->duration : c->ramp);
}

/* The definition of "stable" the whole project uses (c/README.md, "Outcome"): the walker neither
 * fell nor exploded until hold_time after the last scheduled change had finished (the start
 * when there is none), the run lasted that long, and it walked forward at min_speed or more
 * over the strides that began after_settle after that change. A run that ends earlier without
 * falling is too short to judge (null in summary.json). */
/* When the last scheduled change finished (the settle time when there is none), or -1 when
 * one has not come; *from: the start of the strides the rules judge after it. */
static double judged_from(const tg_sim *s, double *from)
{
    const tg_params *p = s->p;
    double t0 = p->settle_time;
    for (int i = 0; i < p->nsched; i++) {
        double d = measures_change_done(s, i);
        if (d < 0) { *from = -1; return -1; } /* a change that never came */
        if (d > t0) t0 = d;
    }
    if (s->changed_at > t0) t0 = s->changed_at; /* a state loaded with changes: a change at its time */
    *from = t0 > p->settle_time ? t0 + p->after_settle : t0;
    return t0;
}

double measures_horizon_end(const tg_sim *s)
{
    double from, t0 = s->p->stable_rule == STABLE_HORIZON ? judged_from(s, &from) : -1;
    return t0 < 0 ? -1 : t0 + s->p->horizon;
}

int measures_horizon_passed(const tg_sim *s)
{
    double he = measures_horizon_end(s);
    return he >= 0 && s->t >= he - 0.5 * s->p->dt;
}

long measures_converged(const tg_sim *s, double *at)
{
    double from;
    long k = judged_from(s, &from) < 0 ? -1 : poincare_converged(s, from, s->p->lc_tol, s->p->lc_strides);
    if (at) *at = k >= 0 ? s->stride[k].t_close : NAN;
    return k;
}

void measures_state_order(const tg_sim *s, double t0, double t1, int *violations, int *cycles)
{
    int viol = 0, ordered = 0, run = 0, prev = -1;
    for (size_t i = 0; i < s->nseq; i++) {
        if (s->seq[i].t < t0 || s->seq[i].t > t1) { prev = s->seq[i].state; continue; }
        int st = s->seq[i].state;
        if (prev >= 0) {
            if (prev >= 1 && st == prev % 6 + 1) {
                run = st == 1 ? 1 : run + (run > 0);
                if (st == 6 && run == 6) ordered++;
            } else {
                viol++;
                run = st == 1 ? 1 : 0;
            }
        } else run = st == 1 ? 1 : 0;
        prev = st;
    }
    *violations = viol;
    *cycles = ordered;
}

int measures_states_in_order(const tg_sim *s, double t0, double t1)
{
    int viol, ordered;
    measures_state_order(s, t0, t1, &viol, &ordered);
    return viol == 0 && ordered > 0;
}

/* The horizon rule: no fall and no explosion for outcome.measure.horizon seconds
 * after the last change had finished (t0), and over the strides from `from` to the end of what
 * is judged: forward speed >= min_speed, and in the last last_cycles of them the global states
 * in order and no flight. A run that ends before the horizon without falling is judged at its
 * end if its gait had converged by then (early: it may stop there), else it is too short. */
static int stable_horizon(const tg_sim *s, double t0, double from, int *early)
{
    const tg_params *p = s->p;
    /* half a step of slack: a run of duration t0 + horizon ends on the step nearest to it */
    double end = s->fallen ? s->fall_time : s->t, h = t0 + p->horizon, w, slack = 0.5 * p->dt;
    if (s->exploded || (s->fallen && end < h - slack)) return 0;
    if (end >= h - slack) w = h;
    else {
        double at;
        if (measures_converged(s, &at) < 0 || at > end) return -1;
        w = end;
        *early = 1;
    }
    tg_gait g = measures_gait(s, from, w, 0);
    if (g.n == 0 || !(g.speed >= p->min_speed)) return 0;
    tg_gait last = measures_gait(s, from, w, p->last_cycles);
    double flight = 0;
    for (int k = 0; k < last.n; k++) flight += s->stride[last.first + k].flight;
    const tg_stride *a = &s->stride[last.first], *b = &s->stride[last.first + last.n - 1];
    return flight == 0 && measures_states_in_order(s, a->t0, b->t1);
}

int measures_stable(const tg_sim *s, double *since) /* 1, 0, or -1: too short to judge */
{
    return measures_stable_rule(s, since, NULL);
}

int measures_stable_rule(const tg_sim *s, double *since, int *early)
{
    const tg_params *p = s->p;
    int early_ = 0;
    if (!early) early = &early_;
    *early = 0;
    double from;
    double t0 = judged_from(s, &from);
    *since = t0;
    if (t0 < 0) return 0;
    if (p->stable_rule == STABLE_HORIZON) return stable_horizon(s, t0, from, early);
    double end = s->fallen ? s->fall_time : s->t;
    if (!s->fallen && !s->exploded && end < t0 + p->hold_time - 1e-9) return -1;
    if (s->exploded || end < t0 + p->hold_time - 1e-9) return 0;
    tg_gait g = measures_gait(s, from, end, 0);
    return g.n > 0 && g.speed >= p->min_speed;
}

