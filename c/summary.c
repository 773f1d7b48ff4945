/* summary.c: summary.json of a run: the outcome, the gait measures after the start-up, the
 * ranges of joint and segment angles and torques over the measured strides, the state order,
 * each scheduled change with the gait before and after it, Euler's error against its CVODE
 * shadow, the stable rule that judged the run, and the gait's return map at right heel strike. */
#include "summary.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "body.h"
#include "measures.h"
#include "poincare.h"
#include "schedule.h"

static json_t *num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static json_t *gait_json(const tg_gait *g)
{
    return json_pack("{s:i, s:o, s:o, s:o, s:o, s:o, s:o}", "strides", g->n, "mean_speed", num(g->speed),
                     "stride_period", num(g->period), "phi_amplitude", num(g->phi_amp),
                     "phi_mean", num(g->phi_mean), "dphi_mean", num(g->dphi_mean),
                     "dphi_amplitude", num(g->dphi_amp));
}

/* The gait's return map at right heel strike (poincare.h): per closed stride the time of its
 * end section and the distance from its start section's reduced state; the last distance,
 * convergence (measures_converged) and whether the run stopped there. */
static void limit_cycle_json(const tg_sim *s, json_t *o)
{
    const tg_params *p = s->p;
    sec_layout L;
    poincare_layout(p, &L);
    json_t *times = json_array(), *dist = json_array();
    double last = NAN;
    for (size_t i = 0; i < s->nstride; i++) {
        json_array_append_new(times, num(s->stride[i].t_sec1));
        json_array_append_new(dist, num(s->stride[i].rm_dist));
        last = s->stride[i].rm_dist;
    }
    double at;
    long k = measures_converged(s, &at);
    json_object_set_new(o, "return_map", json_pack("{s:s, s:i, s:f, s:i, s:o, s:o}", "section", "right heel strike",
                        "components", L.n, "tol", p->lc_tol, "strides", p->lc_strides, "times", times,
                        "distances", dist));
    json_object_set_new(o, "return_map_distance", num(last));
    json_object_set_new(o, "converged", json_boolean(k >= 0));
    json_object_set_new(o, "converged_at", num(at));
    /* it stopped early when it ended at the step whose touchdown made it converge */
    int stopped = p->stop_when_converged && k >= 0 && !s->fallen && !s->exploded && fabs(s->t - at) < p->dt / 2;
    /* or at the end of the horizon (the horizon rule), before run.duration */
    int at_horizon = !stopped && p->stop_when_converged && !s->fallen && !s->exploded && measures_horizon_passed(s) &&
                     s->t < p->duration - 0.5 * p->dt;
    if (stopped || at_horizon) {
        char why[160];
        if (stopped)
            snprintf(why, sizeof why, "converged: return-map distance below %g for %d strides (outcome.stop_when_converged)",
                     p->lc_tol, p->lc_strides);
        else
            snprintf(why, sizeof why, "horizon: %g s after the last change, the verdict decided (outcome.stop_when_converged)",
                     p->horizon);
        json_object_set_new(o, "stopped_early", json_pack("{s:f, s:s}", "time", s->t, "reason", why));
    } else json_object_set_new(o, "stopped_early", json_null());
}

json_t *summary_json(const tg_sim *s)
{
    const tg_params *p = s->p;
    json_t *o = json_object();
    json_object_set_new(o, "outcome", json_string(measures_outcome(s)));
    if (s->fallen) {
        json_object_set_new(o, "fall", json_pack("{s:s, s:f}", "rule", s->fall_rule, "time", s->fall_time));
    } else json_object_set_new(o, "fall", json_null());
    if (s->exploded) {
        const char *why = "";
        for (size_t i = 0; i < s->nev; i++)
            if (!strcmp(s->ev[i].kind, "exploded")) why = s->ev[i].detail;
        json_object_set_new(o, "explosion", json_pack("{s:s, s:f}", "reason", why, "time", s->t));
    } else json_object_set_new(o, "explosion", json_null());
    double cog[2], cogv[2];
    body_cog(s, cog, cogv);
    json_object_set_new(o, "simulated_time", json_real(s->t));
    json_object_set_new(o, "steps", json_integer(s->step));
    json_object_set_new(o, "distance", num(cog[0] - s->x_start));

    double tend = s->fallen ? s->fall_time : s->t;
    tg_gait g = measures_gait(s, p->settle_time, tend, p->last_cycles);
    int cycles = 0;
    for (size_t i = 0; i < s->nstride; i++)
        if (s->stride[i].t0 >= p->settle_time && s->stride[i].t1 <= tend) cycles++;
    json_object_set_new(o, "cycles", json_integer(cycles));
    json_object_set_new(o, "mean_speed", num(g.speed));
    json_object_set_new(o, "stride_period", num(g.period));
    json_object_set_new(o, "step_length", num(g.step_length));
    json_object_set_new(o, "phi_amplitude", num(g.phi_amp));
    json_object_set_new(o, "phi_mean", num(g.phi_mean));
    json_object_set_new(o, "dphi_mean", num(g.dphi_mean));
    json_object_set_new(o, "dphi_amplitude", num(g.dphi_amp));
    json_object_set_new(o, "measured_strides", json_integer(g.n));
    json_object_set_new(o, "flight_time", json_real(s->flight_time));

    /* global states after the start-up: every change must go to the next state */
    int viol, ordered;
    measures_state_order(s, p->settle_time, tend, &viol, &ordered);
    /* ranges over the measured strides: joint and segment angles, joint torques */
    if (g.n > 0) {
        json_t *jr = json_object(), *tr = json_object(), *sr = json_object();
        long n = 0;
        double hat = 0;
        for (int k = 0; k < g.n; k++) { n += s->stride[g.first + k].n; hat += s->stride[g.first + k].hat_dev; }
        for (int j = 0; j < p->njoint; j++) {
            double lo = INFINITY, hi = -INFINITY, sq = 0, pk = 0;
            for (int k = 0; k < g.n; k++) {
                const tg_stride *st = &s->stride[g.first + k];
                if (st->jmin[j] < lo) lo = st->jmin[j];
                if (st->jmax[j] > hi) hi = st->jmax[j];
                sq += st->tsq[j];
                if (st->tpeak[j] > pk) pk = st->tpeak[j];
            }
            json_object_set_new(jr, p->joint[j].name, json_pack("[f,f]", lo, hi));
            json_object_set_new(tr, p->joint[j].name, json_pack("{s:f,s:f}", "rms", sqrt(sq / (double)n), "peak", pk));
        }
        for (int i = 0; i < p->nseg; i++) {
            double lo = INFINITY, hi = -INFINITY;
            for (int k = 0; k < g.n; k++) {
                const tg_stride *st = &s->stride[g.first + k];
                if (st->smin[i] < lo) lo = st->smin[i];
                if (st->smax[i] > hi) hi = st->smax[i];
            }
            json_object_set_new(sr, p->seg[i].name, json_pack("[f,f]", lo, hi));
        }
        json_object_set_new(o, "joint_angle_range", jr);
        json_object_set_new(o, "segment_angle_range", sr);
        json_object_set_new(o, "joint_torque", tr);
        json_object_set_new(o, "tilt_mean", json_real(hat / (double)n));
    } else {
        json_object_set_new(o, "joint_angle_range", json_null());
        json_object_set_new(o, "segment_angle_range", json_null());
        json_object_set_new(o, "joint_torque", json_null());
        json_object_set_new(o, "tilt_mean", json_null());
    }
    double since;
    int early = 0;
    int st = measures_stable_rule(s, &since, &early);
    json_object_set_new(o, "stable", st < 0 ? json_null() : json_boolean(st));
    json_object_set_new(o, "stable_since", num(since));
    json_object_set_new(o, "stable_rule", json_string(p->stable_rule == STABLE_HORIZON ? "horizon" : "hold"));
    json_object_set_new(o, "stable_horizon", json_real(p->stable_rule == STABLE_HORIZON ? p->horizon : p->hold_time));
    json_object_set_new(o, "stable_early", json_boolean(early));
    limit_cycle_json(s, o);
    /* scheduled changes: the gait before and after each, and when it failed */
    json_t *ch = json_array();
    for (int i = 0; i < p->nsched; i++) {
        const tg_sched *c = &p->sched[i];
        double tf = schedule_fired(s, i), td = measures_change_done(s, i);
        if (td > s->t) td = -1; /* the run ended before the change was complete */
        static const char *act[] = { "set", "scale", "force", "add_mass" };
        json_t *e = json_pack("{s:s, s:s, s:o, s:o}", "name", c->name, "action", act[c->action],
                              "fired", num(tf >= 0 ? tf : NAN), "finished", num(td >= 0 ? td : NAN));
        if (tf >= 0) {
            tg_gait before = measures_gait(s, 0, tf, p->last_cycles);
            tg_gait after = measures_gait(s, td + p->after_settle, tend, p->last_cycles);
            json_object_set_new(e, "before", gait_json(&before));
            json_object_set_new(e, "after", gait_json(&after));
            json_object_set_new(e, "failed_after", num(s->fallen && s->fall_time >= tf ? s->fall_time - tf : NAN));
        }
        json_array_append_new(ch, e);
    }
    json_object_set_new(o, "changes", ch);
    if (p->cpg_shadow) {
        json_t *rms = json_object(), *mx = json_object();
        double all_sq = 0, all_max = 0;
        for (int i = 0; i < p->nneuron; i++) {
            double r = s->sh_n ? sqrt(s->sh_sq[i] / (double)s->sh_n) : NAN;
            json_object_set_new(rms, p->neuron[i], num(r));
            json_object_set_new(mx, p->neuron[i], num(s->sh_n ? s->sh_max[i] : NAN));
            all_sq += s->sh_sq[i];
            if (s->sh_max[i] > all_max) all_max = s->sh_max[i];
        }
        double n = (double)s->sh_n * p->nneuron;
        json_object_set_new(o, "cpg_shadow", json_pack("{s:b, s:o, s:o, s:o, s:o}", "failed", s->sh_failed,
                            "rms", n > 0 ? json_real(sqrt(all_sq / n)) : json_null(),
                            "max", s->sh_n ? json_real(all_max) : json_null(), "rms_per_neuron", rms,
                            "max_per_neuron", mx));
    }
    json_object_set_new(o, "state_cycles", json_integer(ordered));
    json_object_set_new(o, "state_order_violations", json_integer(viol));
    json_object_set_new(o, "states_in_order", json_boolean(viol == 0 && ordered > 0));
    return o;
}
