/* outcome.c: events (touchdowns, lift-offs, state changes, fall), the fall rule, and the gait
 * measures in summary.json.
 *
 * Fall rule (c/README.md, "Outcome"): the run has fallen at the first step where
 *   - a segment marked fall_contact touches the ground, or
 *   - the centre of mass of outcome.fall.height_segment drops below height_fraction of its
 *     height at the start, or
 *   - outcome.fall.tilt_segment tilts more than tilt_max from vertical (tilt_max > 0).
 * The run goes on for stop_after_fall seconds (contacts for every segment) and then stops.
 * It has exploded when a position or velocity is not finite, or a speed passes
 * outcome.explode.max_velocity (m/s) or max_angular_velocity (rad/s).
 * A walker that neither fell nor exploded has stalled when the run outlasts the start-up
 * (measure.settle_time) without a complete stride after it, or with a mean forward speed
 * since then below measure.min_speed; otherwise it is walking.
 * Contacts and states are debounced: a change counts once it has held for measure.debounce s.
 * Each right touchdown is also the gait's Poincare section (poincare.h): a stride carries the
 * reduced state at its start and the return-map distance to the state at its end; with
 * outcome.stop_when_converged the run ends at the section where the gait has converged
 * (measures_converged), and under the horizon rule once the horizon has passed.
 */
#include "outcome.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "events.h"
#include "ground.h"
#include "measures.h"
#include "poincare.h"

static int check_explode(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int i = 0; i < p->nseg; i++) {
        const dReal *x = dBodyGetPosition(s->body[i]);
        const dReal *v = dBodyGetLinearVel(s->body[i]);
        const dReal *w = dBodyGetAngularVel(s->body[i]);
        int bad = 0;
        for (int k = 0; k < 3; k++) bad |= !isfinite(x[k]) || !isfinite(v[k]) || !isfinite(w[k]);
        double sp = bad ? 0 : sqrt(v[0] * v[0] + v[1] * v[1]);
        double ws = bad ? 0 : fabs(w[2]);
        if (bad || sp > p->explode_v || ws > p->explode_w) {
            s->exploded = 1;
            sim_event(s, "exploded", "%s: %s", p->seg[i].name,
                      bad ? "non-finite state" : sp > p->explode_v ? "speed past max_velocity"
                                                                   : "angular speed past max");
            return 1;
        }
    }
    for (int i = 0; i < p->nneuron; i++)
        if (!isfinite(s->u[i]) || !isfinite(s->v[i])) {
            s->exploded = 1;
            sim_event(s, "exploded", "neuron %s: non-finite state", p->neuron[i]);
            return 1;
        }
    return 0;
}

static void close_stride(tg_sim *s, double t, double x)
{
    if (!s->cur_open) return;
    s->cur_stride.t1 = t;
    s->cur_stride.x1 = x;
    if (s->cur_stride.n > 0) {
        tg_stride *a = tg_grow(s->stride, &s->capstride, s->nstride, sizeof *s->stride);
        if (!a) { s->failure = "out of memory (strides)"; return; }
        s->stride = a;
        s->stride[s->nstride++] = s->cur_stride;
    }
    s->cur_open = 0;
}

static void touchdown(tg_sim *s, int foot, double t)
{
    const tg_params *p = s->p;
    double a[2], b[2];
    body_point_at(s, &p->foot_ref[foot], a);
    body_point_at(s, &p->foot_ref[1 - foot], b);
    tg_touchdown *grown = tg_grow(s->td, &s->captd, s->ntd, sizeof *s->td);
    if (!grown) { s->failure = "out of memory (touchdowns)"; return; }
    s->td = grown;
    tg_touchdown *d = &s->td[s->ntd++];
    d->t = t;
    d->foot = foot;
    d->x_cog = s->s.cog[0];
    d->x_self = a[0];
    d->x_other = b[0];
    if (foot == 0) {
        /* the Poincare section: the reduced state at the heel strike that began this touchdown */
        double sec[TG_MAX_SEC], tsec = NAN;
        int ok = poincare_take(s, sec, &tsec);
        if (s->cur_open) {
            sec_layout L;
            poincare_layout(p, &L);
            s->cur_stride.rm_dist = ok && s->cur_stride.sec_ok ? poincare_distance(&L, s->cur_stride.sec, sec) : NAN;
            s->cur_stride.t_sec1 = ok ? tsec : NAN;
            s->cur_stride.t_close = s->t;
        }
        close_stride(s, t, s->s.cog[0]);
        tg_section_track keep = s->cur_stride.track;
        memset(&s->cur_stride, 0, sizeof s->cur_stride);
        s->cur_stride.track = keep;
        s->cur_stride.sec_ok = ok;
        if (ok) memcpy(s->cur_stride.sec, sec, sizeof sec);
        s->cur_stride.t_sec0 = ok ? tsec : NAN;
        s->cur_stride.t_sec1 = s->cur_stride.rm_dist = NAN;
        s->cur_stride.t0 = t;
        s->cur_stride.x0 = s->s.cog[0];
        s->cur_stride.phi_min = s->cur_stride.dphi_min = INFINITY;
        s->cur_stride.phi_max = s->cur_stride.dphi_max = -INFINITY;
        for (int j = 0; j < TG_MAX_JOINT; j++) { s->cur_stride.jmin[j] = INFINITY; s->cur_stride.jmax[j] = -INFINITY; }
        for (int i = 0; i < TG_MAX_SEG; i++) { s->cur_stride.smin[i] = INFINITY; s->cur_stride.smax[i] = -INFINITY; }
        s->cur_open = 1;
    }
}

static void track_contacts(tg_sim *s)
{
    const tg_params *p = s->p;
    double load[2];
    ground_foot_load(s, load);
    for (int k = 0; k < 2; k++) {
        int raw = load[k] > 0;
        if (s->step == 1) { s->deb_on[k] = s->raw_on_prev[k] = raw; s->raw_on_since[k] = 0; continue; }
        if (raw != s->raw_on_prev[k]) { s->raw_on_prev[k] = raw; s->raw_on_since[k] = s->t; }
        if (raw != s->deb_on[k] && s->t - s->raw_on_since[k] >= p->debounce) {
            s->deb_on[k] = raw;
            double t = s->raw_on_since[k];
            double save = s->t;
            s->t = t;
            sim_event(s, raw ? "touchdown" : "liftoff", "%s", k ? "left" : "right");
            s->t = save;
            if (raw) touchdown(s, k, t);
        }
    }
}

static void track_state(tg_sim *s)
{
    const tg_params *p = s->p;
    int raw = s->s.state;
    if (raw != s->raw_state) { s->raw_state = raw; s->raw_state_since = s->t - p->dt; }
    if (raw != s->deb_state && s->t - s->raw_state_since >= p->debounce) {
        s->deb_state = raw;
        double save = s->t;
        s->t = s->raw_state_since;
        sim_event(s, "state", raw ? "sg%d" : "none", raw);
        s->t = save;
        tg_state_change *a = tg_grow(s->seq, &s->capseq, s->nseq, sizeof *s->seq);
        if (!a) { s->failure = "out of memory (states)"; return; }
        s->seq = a;
        s->seq[s->nseq].state = raw;
        s->seq[s->nseq++].t = s->raw_state_since;
    }
}

static void track_fall(tg_sim *s)
{
    const tg_params *p = s->p;
    if (s->fallen) return;
    const char *rule = NULL;
    char buf[64];
    for (int i = 0; i < p->nseg && !rule; i++)
        if (s->segment_touch[i]) {
            snprintf(buf, sizeof buf, "segment_contact:%s", p->seg[i].name);
            rule = buf;
        }
    if (!rule) {
        double P[2];
        int hs = p->fall_height_seg;
        body_point(s, hs, p->seg[hs].com, P);
        if (P[1] < p->fall_height_fraction * s->start_height) {
            snprintf(buf, sizeof buf, "height:%s", p->seg[hs].name);
            rule = buf;
        }
    }
    if (!rule && p->fall_tilt_max > 0 && fabs(s->th_raw[p->fall_tilt_seg] - M_PI / 2) > p->fall_tilt_max) {
        snprintf(buf, sizeof buf, "tilt:%s", p->seg[p->fall_tilt_seg].name);
        rule = buf;
    }
    if (rule) {
        s->fallen = 1;
        s->fall_time = s->t;
        snprintf(s->fall_rule, sizeof s->fall_rule, "%s", rule);
        sim_event(s, "fall", "%s", rule);
    }
}

int outcome_track(tg_sim *s)
{
    if (check_explode(s)) return 1;
    poincare_track(s);
    size_t strides = s->nstride;
    track_contacts(s);
    track_state(s);
    if (s->cur_open) {
        tg_stride *c = &s->cur_stride;
        double ph = s->s.phi_meas, dp = s->s.dphi_meas;
        if (ph < c->phi_min) c->phi_min = ph;
        if (ph > c->phi_max) c->phi_max = ph;
        if (dp < c->dphi_min) c->dphi_min = dp;
        if (dp > c->dphi_max) c->dphi_max = dp;
        c->dphi_sum += dp;
        c->n++;
        const tg_params *p = s->p;
        for (int j = 0; j < p->njoint; j++) {
            double a = s->s.jth[j], T = s->Tj[j];
            if (a < c->jmin[j]) c->jmin[j] = a;
            if (a > c->jmax[j]) c->jmax[j] = a;
            c->tsq[j] += T * T;
            if (fabs(T) > c->tpeak[j]) c->tpeak[j] = fabs(T);
        }
        for (int i = 0; i < p->nseg; i++) {
            double a = s->th_raw[i];
            if (a < c->smin[i]) c->smin[i] = a;
            if (a > c->smax[i]) c->smax[i] = a;
        }
        c->hat_dev += fabs(s->th_raw[p->fall_tilt_seg] - M_PI / 2);
    }
    track_fall(s);
    if (s->t >= s->p->settle_time && !s->fallen && !s->deb_on[0] && !s->deb_on[1]) s->flight_time += s->p->dt;
    if (s->cur_open && !s->fallen && !s->deb_on[0] && !s->deb_on[1]) s->cur_stride.flight += s->p->dt;
    if (!s->have_settle && s->t >= s->p->settle_time) {
        s->have_settle = 1;
        s->x_settle = s->s.cog[0];
    }
    s->stride_closed = s->nstride > strides;
    if (s->fallen && s->t - s->fall_time >= s->p->stop_after_fall) return 1;
    s->stop_reason = outcome_stop_rule(s);
    return s->stop_reason != STOP_NONE;
}

int outcome_stop_rule(const tg_sim *s)
{
    const tg_params *p = s->p;
    if (!p->stop_when_converged || s->fallen || s->exploded) return STOP_NONE;
    /* the run ends at the section where the gait has converged */
    if (s->stride_closed && measures_converged(s, NULL) == (long)s->nstride - 1) return STOP_CONVERGED;
    /* and, under the horizon rule, once the horizon has passed: the verdict is then decided */
    if (measures_horizon_passed(s)) return STOP_HORIZON;
    return STOP_NONE;
}

void outcome_finish(tg_sim *s)
{
    /* an open stride is incomplete: it is not a stride */
    s->cur_open = 0;
    if (s->stop_reason == STOP_CONVERGED)
        sim_event(s, "stop", "converged: distance < %g for %d strides", s->p->lc_tol, s->p->lc_strides);
    else if (s->stop_reason == STOP_HORIZON)
        sim_event(s, "stop", "horizon: %g s after the last change", s->p->horizon);
}

