/* floquet.c: Floquet multipliers of the gait by finite differences on its Poincare section,
 * and the `taga floquet` command (see include/floquet.h).
 *
 * The command: a first run from t = 0 saves its whole state (snapshot.c) at every crossing of
 * the section after `at` (DIR/.section-next.state) and keeps it as DIR/section.state once the
 * outcome module confirms the touchdown; it stops at the first such section where the gait
 * has converged (measures_converged), or at run.duration (then the last section is used and
 * floquet.json says it had not converged). Every map evaluation then loads that state into a
 * new simulation, bit for bit the run at the step of the crossing, writes the perturbed reduced
 * state into it, and steps until the second right touchdown after it: the first is the heel
 * strike the state is at, the second the next one, whose section state is P(x).
 */
#include "floquet.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomicfile.h"
#include "eig.h"
#include "measures.h"
#include "odeguard.h"
#include "poincare.h"
#include "sim.h"

int floquet_jacobian(floquet_map_fn f, floquet_project_fn proj, void *ctx, int n, int dep, const double *x,
                     const double *scale, double eps, double *J, int *bad_col)
{
    double *xp = malloc(3 * (size_t)n * sizeof *xp);
    if (!xp) return -1;
    double *yp = xp + n, *ym = xp + 2 * n;
    int m = dep >= 0 ? n - 1 : n, rc = 0;
    for (int c = 0, cj = 0; c < n && !rc; c++) {
        if (c == dep) continue;
        for (int sign = 1; sign >= -1 && !rc; sign -= 2) {
            memcpy(xp, x, (size_t)n * sizeof *xp);
            xp[c] = x[c] + sign * eps * scale[c];
            if ((proj && proj(ctx, xp)) || f(ctx, xp, sign > 0 ? yp : ym)) rc = -1;
        }
        if (rc) {
            if (bad_col) *bad_col = c;
            break;
        }
        for (int r = 0, ri = 0; r < n; r++)
            if (r != dep) J[ri++ * m + cj] = (yp[r] - ym[r]) / (2 * eps * scale[r]);
        cj++;
    }
    free(xp);
    return rc;
}

/* ---- the command ------------------------------------------------------------------------ */

typedef struct {
    const tg_params *p;
    tg_registry *reg;
    const snapshot_info *info;
    const char *state;   /* the section's saved state */
    sec_layout L;
    long max_steps;      /* a map evaluation gives up after this many steps */
    int phases;          /* P is averaged over this many phases of the orbit within a step */
    tg_sim *probe;       /* a simulation at the section, to measure the foot's height of a state */
    double h0;           /* that height at the base state */
    double step[TG_MAX_SEC]; /* the flow over one step at the section (unscaled) */
    int runs;            /* strides simulated */
    char why[YT_ERR_LEN]; /* the last failure */
} map_ctx;

/* A new simulation at the saved section, bit for bit the first run at its step. */
static tg_sim *at_section(map_ctx *m)
{
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(m->p, m->reg, &err);
    if (!s) {
        snprintf(m->why, sizeof m->why, "%s", err.msg);
        return NULL;
    }
    snapshot_loaded ld;
    if (snapshot_load(m->state, s, m->info, &ld, &err)) {
        snprintf(m->why, sizeof m->why, "%s", err.msg);
        sim_destroy(s);
        return NULL;
    }
    free(ld.trace);
    s->cur.stop_when_converged = 0; /* the evaluation decides where it stops */
    return s;
}

/* P(x) from one start: from the section state x to the reduced state at the next right heel
 * strike. */
static int return_map1(map_ctx *m, const double *x, double *y)
{
    tg_sim *s = at_section(m);
    if (!s) return -1;
    int rc = -1;
    if (poincare_write(s, &m->L, x)) {
        snprintf(m->why, sizeof m->why, "a perturbed state is not finite");
        goto done;
    }
    long end = s->step + m->max_steps;
    int seen = 0;
    m->runs++;
    while (s->step < end) {
        size_t ntd = s->ntd;
        int over = odeguard_step(s);
        if (s->failure) {
            snprintf(m->why, sizeof m->why, "%s", s->failure);
            goto done;
        }
        if (s->ntd > ntd && s->td[s->ntd - 1].foot == 0 && ++seen == 2) {
            if (!s->cur_stride.sec_ok) {
                snprintf(m->why, sizeof m->why, "the next heel strike's section could not be interpolated");
                goto done;
            }
            memcpy(y, s->cur_stride.sec, (size_t)m->L.n * sizeof *y);
            rc = 0;
            goto done;
        }
        if (over || s->fallen) {
            snprintf(m->why, sizeof m->why, "the perturbed walker %s at t = %.4f s", s->exploded ? "exploded" : "fell",
                     s->exploded ? s->t : s->fall_time);
            goto done;
        }
    }
    snprintf(m->why, sizeof m->why, "no next right heel strike within %.2f s", m->max_steps * m->p->dt);
done:
    sim_destroy(s);
    return rc;
}

/* P(x), averaged over the orbit's phase within a time step: the simulation resolves contact
 * onsets, gate switches and limits to whole steps, so that P is a fine staircase (jumps of a
 * step's worth of an impulse wherever a perturbation moves an event across a step boundary).
 * Moving the start along the flow by a fraction of a step, x + (j + 1/2)/K f dt, leaves the
 * continuous map as it is (the next section is the same) but moves every event's phase; the
 * mean over K such starts spreads each jump into K smaller ones. */
static int return_map(void *ctx, const double *x, double *y)
{
    map_ctx *m = ctx;
    int n = m->L.n, K = m->phases;
    if (K <= 1) return return_map1(m, x, y);
    double xj[TG_MAX_SEC], yj[TG_MAX_SEC];
    for (int k = 0; k < n; k++) y[k] = 0;
    for (int j = 0; j < K; j++) {
        for (int k = 0; k < n; k++) xj[k] = x[k] + (j + 0.5) / K * m->step[k];
        if (return_map1(m, xj, yj)) return -1;
        for (int k = 0; k < n; k++) y[k] += yj[k] / K;
    }
    return 0;
}

static json_t *complex_json(double re, double im)
{
    return json_pack("{s:f, s:f, s:f}", "re", re, "im", im, "abs", hypot(re, im));
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The first run: to the first confirmed section after `at` where the gait has converged (or
 * the last one before run.duration). DIR/section.state holds the state at its crossing. */
typedef struct {
    int found, converged;
    double t_sec, t_confirm, converged_at, rm_dist, period;
    double x[TG_MAX_SEC];
} base_section;

static int find_section(map_ctx *m, const floquet_opts *o, const char *next, base_section *b, yt_error *err)
{
    const tg_params *p = m->p;
    memset(b, 0, sizeof *b);
    tg_sim *s = odeguard_create(p, m->reg, err);
    if (!s) return 2;
    s->cur.stop_when_converged = 0;
    long nsteps = lround(p->duration / p->dt);
    int have_next = 0, rc = 0;
    double next_t = NAN, seen_t = NAN;
    while (s->step < nsteps) {
        size_t ntd = s->ntd;
        int over = odeguard_step(s);
        if (s->failure) {
            yt_fail(err, "floquet: the run stopped at t = %.4f s: %s", s->t, s->failure);
            rc = 1;
            break;
        }
        const tg_section_track *k = &s->cur_stride.track;
        if (k->cand_ok && !(k->cand_t == seen_t) && k->cand_t >= o->at) { /* crossed in this step */
            seen_t = k->cand_t;
            if (snapshot_save(next, s, m->info, err)) { rc = 1; break; }
            have_next = 1;
            next_t = k->cand_t;
        }
        if (s->ntd > ntd && s->td[s->ntd - 1].foot == 0 && have_next && s->cur_stride.sec_ok &&
            s->cur_stride.t_sec0 == next_t) { /* its touchdown confirmed: the section */
            if (atomic_rename(next, m->state, err)) { /* over a regular file only */
                char inner[YT_ERR_LEN];
                snprintf(inner, sizeof inner, "%s", err->msg);
                yt_fail(err, "floquet: %s", inner);
                rc = 1;
                break;
            }
            have_next = 0;
            b->found = 1;
            b->t_sec = next_t;
            b->t_confirm = s->t;
            memcpy(b->x, s->cur_stride.sec, sizeof b->x);
            b->rm_dist = s->nstride ? s->stride[s->nstride - 1].rm_dist : NAN;
            b->period = s->nstride ? s->stride[s->nstride - 1].t1 - s->stride[s->nstride - 1].t0 : NAN;
            double at;
            if (measures_converged(s, &at) >= 0) {
                b->converged = 1;
                b->converged_at = at;
                break;
            }
        }
        if (over || s->fallen) {
            yt_fail(err, "floquet: the walker %s at t = %.4f s: there is no gait to analyse", s->exploded ? "exploded" : "fell",
                    s->exploded ? s->t : s->fall_time);
            rc = 1;
            break;
        }
    }
    if (have_next) unlink(next);
    if (!rc && !b->found) {
        yt_fail(err, "floquet: no right heel strike after t = %g s within run.duration = %g s (raise it with --duration)",
                o->at, p->duration);
        rc = 1;
    }
    sim_destroy(s);
    return rc;
}

/* The flow over one step at the section: the state one step on from the saved one. */
static int flow_step(map_ctx *m)
{
    tg_sim *s = at_section(m);
    if (!s) return -1;
    double a[TG_MAX_SEC], b[TG_MAX_SEC];
    poincare_read(s, &m->L, a);
    int rc = odeguard_step(s) || s->failure ? -1 : 0;
    if (rc) snprintf(m->why, sizeof m->why, "the run did not go on from the section");
    poincare_read(s, &m->L, b);
    for (int k = 0; k < m->L.n; k++) m->step[k] = b[k] - a[k];
    sim_destroy(s);
    return rc;
}

/* Back onto the section: the root's height (component 0) moved so that the right foot's
 * lowest contact point is as high above its contact height as at the base state. The height
 * is linear in the root's height with slope 1, so one correction is exact; a second checks. */
static int onto_section(void *ctx, double *x)
{
    map_ctx *m = ctx;
    for (int it = 0; it < 2; it++) {
        if (poincare_write(m->probe, &m->L, x)) {
            snprintf(m->why, sizeof m->why, "a perturbed state is not finite");
            return -1;
        }
        x[0] += m->h0 - poincare_height(m->probe, NULL);
    }
    return 0;
}

static int make_dir(const char *dir, yt_error *err)
{
    struct stat st;
    if (!stat(dir, &st)) {
        if (S_ISDIR(st.st_mode)) return 0;
        yt_fail(err, "floquet: --out %s is not a folder", dir);
        return -1;
    }
    if (mkdir(dir, 0777)) {
        yt_fail(err, "floquet: cannot create --out %s: %s", dir, strerror(errno));
        return -1;
    }
    return 0;
}

int floquet_command(const tg_params *p, tg_registry *reg, const snapshot_info *info, const floquet_opts *o,
                    json_t *out, yt_error *err)
{
    if (p->planar != PLANAR_BALL_PROJECTION) { /* refused before any step is simulated */
        yt_fail(err, "floquet needs numerics.planar: ball_projection (a perturbed state is placed as "
                "planar rotations of the bodies, poincare_write)");
        return 2;
    }
    if (make_dir(o->dir, err)) return 1;
    double t_start = now_s();
    char state[4096], next[4096];
    snprintf(state, sizeof state, "%s/section.state", o->dir);
    snprintf(next, sizeof next, "%s/.section-next.state", o->dir);
    map_ctx m;
    memset(&m, 0, sizeof m);
    m.p = p;
    m.reg = reg;
    m.info = info;
    m.state = state;
    m.phases = o->phases;
    poincare_layout(p, &m.L);
    base_section b;
    int rc = find_section(&m, o, next, &b, err);
    if (rc) return rc;
    int n = m.L.n, nm1 = n - 1;
    if (!o->quiet)
        fprintf(stderr, "taga floquet: section at t = %.4f s (%s), %d coordinates on it: %d strides to simulate\n",
                b.t_sec, b.converged ? "converged" : "not converged by run.duration", nm1, 2 * nm1 * m.phases);
    m.max_steps = lround((3 * (isfinite(b.period) ? b.period : 1.0) + 1.0) / p->dt);
    double *J = malloc(((size_t)nm1 * nm1 * 2 + 4 * (size_t)n) * sizeof *J);
    if (!J || !(m.probe = at_section(&m))) {
        yt_fail(err, "floquet: %s", J ? m.why : "out of memory");
        free(J);
        return 1;
    }
    double *Jc = J + (size_t)nm1 * nm1, *scale = Jc + (size_t)nm1 * nm1, *wr = scale + n, *wi = wr + n, *x = wi + n;
    for (int k = 0; k < n; k++) scale[k] = m.L.c[k].scale;
    m.h0 = poincare_height(m.probe, NULL); /* the state as saved is at the crossing's step: set it to x* */
    memcpy(x, b.x, (size_t)n * sizeof *x);
    if (poincare_write(m.probe, &m.L, x) == 0) m.h0 = poincare_height(m.probe, NULL);
    int bad = -1;
    if (flow_step(&m)) {
        yt_fail(err, "floquet: %s", m.why);
        rc = 1;
    } else if (floquet_jacobian(return_map, onto_section, &m, n, 0, x, scale, o->eps, J, &bad)) {
        char nm[96];
        poincare_name(p, &m.L.c[bad < 0 ? 0 : bad], nm, sizeof nm);
        yt_fail(err, "floquet: perturbing %s by +-%g of its scale: %s (a smaller --eps?)", nm, o->eps, m.why);
        rc = 1;
    } else {
        memcpy(Jc, J, (size_t)nm1 * nm1 * sizeof *J);
        if (eig_nonsym(nm1, Jc, wr, wi)) {
            yt_fail(err, "floquet: the eigenvalues of the Jacobian could not be found");
            rc = 1;
        }
    }
    sim_destroy(m.probe);
    if (rc) {
        free(J);
        return rc;
    }
    eig_sort(nm1, wr, wi);
    json_t *rows = json_array(), *names = json_array(), *coords = json_array(), *mult = json_array();
    for (int r = 0; r < nm1; r++) {
        json_t *row = json_array();
        for (int c = 0; c < nm1; c++) json_array_append_new(row, json_real(J[r * nm1 + c]));
        json_array_append_new(rows, row);
    }
    for (int k = 0; k < n; k++) {
        char nm[96];
        poincare_name(p, &m.L.c[k], nm, sizeof nm);
        if (k) json_array_append_new(names, json_string(nm));
        json_array_append_new(coords, json_pack("{s:s, s:f, s:f, s:b}", "name", nm, "scale", scale[k], "value", x[k],
                                                "perturbed", k != 0));
    }
    for (int k = 0; k < nm1; k++) json_array_append_new(mult, complex_json(wr[k], wi[k]));
    json_object_set_new(out, "model", json_string(p->model_name));
    json_object_set_new(out, "section", json_pack("{s:s, s:f, s:f, s:b, s:o, s:o, s:o, s:s}",
        "definition", "right heel strike: the right foot's lowest contact point comes down through its contact "
        "height (interpolated between steps), at a touchdown the outcome module confirms",
        "time", b.t_sec, "confirmed_at", b.t_confirm, "converged", b.converged,
        "converged_at", b.converged ? json_real(b.converged_at) : json_null(),
        "return_map_distance", isfinite(b.rm_dist) ? json_real(b.rm_dist) : json_null(),
        "stride_period", isfinite(b.period) ? json_real(b.period) : json_null(), "state", "section.state"));
    json_object_set_new(out, "at", json_real(o->at));
    json_object_set_new(out, "eps", json_real(o->eps));
    json_object_set_new(out, "phases", json_integer(m.phases));
    json_object_set_new(out, "coordinates", coords);
    json_object_set_new(out, "on_section", json_string(
        "every perturbation stays on the section: root.y is moved so that the right foot's lowest contact point "
        "stays at its height in x*, so root.y is not a coordinate of the Jacobian, and the flow direction (the "
        "trivial multiplier 1 of the flow) is not in it either"));
    json_object_set_new(out, "jacobian", json_pack("{s:s, s:o, s:o, s:o}", "units",
        "d (P(x)_r / scale_r) / d (x_c / scale_c): scaled by the coordinates' scales", "rows", names,
        "cols", json_deep_copy(names), "values", rows));
    json_object_set_new(out, "multipliers", mult);
    json_object_set_new(out, "max_abs_multiplier", json_real(hypot(wr[0], wi[0])));
    json_object_set_new(out, "strides_simulated", json_integer(m.runs));
    json_object_set_new(out, "wall_time", json_real(now_s() - t_start));
    free(J);
    return 0;
}
