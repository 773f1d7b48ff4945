/* schedule.c: changes during a run (params `schedule:`, c/README.md "Schedule").
 *
 * Each change fires at a time, or when the root point (the hip) passes a distance x, and is
 * a step or a linear ramp over `ramp` seconds:
 *   set      a parameter path (a value, a list or matrix: every number under it) to a value
 *   scale    a path or a named group (of the groups file, params/groups.yaml: groups.h)
 *            by a factor, from the values it had when it fired
 *   slope    world.slope (eq. 4.2);  gravity: world.g
 *   force    an external force at a point of a segment, for `duration` seconds
 *   add_mass a mass at a segment's centre of mass (its weight follows from g)
 * Paths are resolved through the registry the parameter binder fills: any number of the
 * files can change, except those that only matter at the start (initial, numerics but the
 * filter's alpha, run, outcome, and a segment's own mass: use add_mass). A contact point's
 * radius changes its ODE sphere too. (dt, the integrators and the modes change where a run goes
 * on from a state: snapshot.c.)
 */
#include "schedule.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "cpg.h"
#include "events.h"
#include "grow.h"
#include "snapio.h"

typedef struct {
    double *ptr;
    double base;
} target;

typedef struct {
    int fired, done;
    double t_fired;
    target *tg;
    size_t ntg, captg;
    int neural;       /* it changes a coefficient of the rhythm generator (neurons.*) */
    int radii;        /* it changes a contact point's radius (its ODE sphere follows) */
    double mass_base; /* add_mass: the body's mass when it fired */
} sched_state;

struct tg_schedule {
    sched_state st[TG_MAX_SCHED];
    int track_x;  /* an unfired change waits for a place: the furthest root x seen so far */
    double x_max;
};

static int forbidden(const char *path)
{
    static const char *fixed[] = { "initial", "numerics", "run", "outcome", "segments", "model", NULL };
    if (!strcmp(path, "numerics.angular_velocity_filter.alpha")) return 0; /* read at every step */
    for (int i = 0; fixed[i]; i++) {
        size_t n = strlen(fixed[i]);
        if (!strncmp(path, fixed[i], n) && (path[n] == '.' || !path[n])) return 1;
    }
    return 0;
}

/* e (a registry entry) is under path: equal, or path is a prefix ending at a dot. */
static int under(const char *entry, const char *path)
{
    size_t n = strlen(path);
    return !strncmp(entry, path, n) && (entry[n] == 0 || entry[n] == '.');
}

/* Registry entry e is a number change c acts on: in its group, or under its path. */
static int targets(const tg_sched *c, const tg_reg_entry *e)
{
    return c->group ? (e->group & c->group) != 0 : under(e->path, c->path);
}

/* Registry entry e lies within tg_params (the registry and the model agree). */
static int entry_fits(const tg_reg_entry *e)
{
    return e->off + (size_t)((e->rows - 1) * e->stride + e->cols) * sizeof(double) <= sizeof(tg_params);
}

/* The registry names each number by its place in the model; the schedule changes the same
 * number in the run's copy (s->cur), at the same offset, and never the model itself. */
static int add_targets(tg_sim *s, sched_state *st, const tg_reg_entry *e, yt_error *err)
{
    size_t add = (size_t)(e->rows * e->cols);
    if (!entry_fits(e)) {
        yt_fail(err, "schedule: %s is not a number of the model (the registry and the model disagree)", e->path);
        return -1;
    }
    if (add == 0) return 0;
    target *t = grow_to(st->tg, &st->captg, st->ntg + add, sizeof *st->tg, 16);
    if (!t) {
        yt_fail(err, "schedule: out of memory");
        return -1;
    }
    st->tg = t;
    double *cur = (double *)((char *)&s->cur + e->off);
    for (int r = 0; r < e->rows; r++)
        for (int c = 0; c < e->cols; c++) st->tg[st->ntg++].ptr = cur + r * e->stride + c;
    return 0;
}

/* "file:line" of scheduled change i (where the files name its target), or "". */
static const char *reg_where(const tg_registry *reg, int i)
{
    const char *at = reg && i >= 0 && i < TG_MAX_SCHED ? reg->sched_at[i] : "";
    return memchr(at, 0, sizeof reg->sched_at[0]) ? at : "";
}
#define AT_FMT "%s%s"
#define AT_ARGS(reg, i) reg_where(reg, i), reg_where(reg, i)[0] ? ": " : ""

int schedule_init(tg_sim *s, yt_error *err)
{
    const tg_params *p = s->p;
    if (p->nsched == 0) return 0;
    s->schedule = calloc(1, sizeof *s->schedule);
    if (!s->schedule) return -1;
    for (int i = 0; i < p->nsched; i++) {
        const tg_sched *c = &p->sched[i];
        sched_state *st = &s->schedule->st[i];
        if (c->action == SCH_ADD_MASS) {
            int seg = c->point.seg, alone = 1;
            for (int k = 0; k < p->nseg; k++) alone &= k == seg || s->body[k] != s->body[seg];
            if (!alone) {
                yt_fail(err, AT_FMT "schedule.%d (%s): add_mass needs a segment that is a body of its own ('%s' is "
                        "merged with another by a fixed joint)", AT_ARGS(s->reg, i), i, c->name, p->seg[seg].name);
                return -1;
            }
        }
        if (c->action != SCH_SET && c->action != SCH_SCALE) continue;
        if (c->path[0] && forbidden(c->path)) {
            yt_fail(err, AT_FMT "schedule.%d (%s): %s cannot change during a run (only world, neurons, feedback, "
                    "muscles, impedance, joints, global_angle, global_states and corrections can; a mass: "
                    "add_mass)", AT_ARGS(s->reg, i), i, c->name, c->path);
            return -1;
        }
        for (size_t k = 0; k < s->reg->n; k++) {
            const tg_reg_entry *e = &s->reg->e[k];
            if (targets(c, e)) {
                if (add_targets(s, st, e, err)) return -1;
                st->neural |= under(e->path, "neurons");
                size_t n = strlen(e->path);
                st->radii |= under(e->path, "contacts") && n > 7 && !strcmp(e->path + n - 7, ".radius");
            }
        }
        if (st->ntg == 0) {
            yt_fail(err, AT_FMT "schedule.%d (%s): %s names no number of the parameters", AT_ARGS(s->reg, i), i, c->name,
                    c->group ? "the group" : c->path);
            return -1;
        }
    }
    return 0;
}

void schedule_free(tg_sim *s)
{
    if (!s->schedule) return;
    for (int i = 0; i < TG_MAX_SCHED; i++) free(s->schedule->st[i].tg);
    free(s->schedule);
    s->schedule = NULL;
}

static double root_x(const tg_sim *s)
{
    double P[2];
    body_point(s, s->p->root.seg, s->p->root.frac, P);
    return P[0];
}

static void set_mass(tg_sim *s, int seg, double mass)
{
    dMass m;
    dBodyGetMass(s->body[seg], &m);
    m.mass = mass; /* a point mass at the centre of mass: the inertia is unchanged */
    dBodySetMass(s->body[seg], &m);
}

void schedule_apply(tg_sim *s)
{
    const tg_params *p = s->p;
    if (!s->schedule) return;
    int neural = 0, radii = 0;
    for (int i = 0; i < p->nsched; i++) {
        const tg_sched *c = &p->sched[i];
        sched_state *st = &s->schedule->st[i];
        if (st->done) continue;
        if (!st->fired) {
            double x = c->at_x ? root_x(s) : 0;
            if (c->at_x) {
                if (!s->schedule->track_x || x > s->schedule->x_max) s->schedule->x_max = x;
                s->schedule->track_x = 1;
            }
            if (c->at_x ? x < c->at : s->t < c->at - 1e-12) continue;
            st->fired = 1;
            st->t_fired = s->t;
            for (size_t k = 0; k < st->ntg; k++) st->tg[k].base = *st->tg[k].ptr;
            if (c->action == SCH_ADD_MASS) {
                dMass m;
                dBodyGetMass(s->body[c->point.seg], &m);
                st->mass_base = m.mass;
            }
            sim_event(s, "schedule", "%s", c->name);
        }
        if (c->action == SCH_FORCE) {
            if (s->t >= st->t_fired + c->duration - 1e-12) {
                st->done = 1;
                sim_event(s, "schedule_end", "%s", c->name);
            }
            continue;
        }
        double f = c->ramp > 0 ? (s->t - st->t_fired) / c->ramp : 1.0;
        if (f >= 1) f = 1;
        for (size_t k = 0; k < st->ntg; k++) {
            double b = st->tg[k].base;
            *st->tg[k].ptr = c->action == SCH_SET ? b + f * (c->value - b) : b * (1 + f * (c->value - 1));
        }
        if (c->action == SCH_ADD_MASS) set_mass(s, c->point.seg, st->mass_base + f * c->value);
        neural |= st->neural;
        radii |= st->radii;
        if (f >= 1) {
            st->done = 1;
            if (c->ramp > 0) sim_event(s, "schedule_end", "%s", c->name);
        }
    }
    if (neural) {
        cpg_build(s->p, &s->cpg);
        s->cpg_changed = 1;
    }
    for (int c = 0; radii && c < p->ncontact; c++) dGeomSphereSetRadius(s->contact_geom[c], p->contact[c].radius);
}

void schedule_forces(tg_sim *s)
{
    const tg_params *p = s->p;
    if (!s->schedule) return;
    for (int i = 0; i < p->nsched; i++) {
        const tg_sched *c = &p->sched[i];
        const sched_state *st = &s->schedule->st[i];
        if (c->action != SCH_FORCE || !st->fired || st->done) continue;
        double P[2];
        body_point(s, c->point.seg, c->point.frac, P);
        dBodyAddForceAtPos(s->body[c->point.seg], c->force[0], c->force[1], 0, P[0], P[1], 0);
    }
}

double schedule_fired(const tg_sim *s, int i)
{
    if (!s->schedule || !s->schedule->st[i].fired) return -1;
    return s->schedule->st[i].t_fired;
}

double schedule_value(const tg_sim *s, int i)
{
    const tg_sched *c = &s->p->sched[i];
    const sched_state *st = s->schedule ? &s->schedule->st[i] : NULL;
    if (c->action == SCH_FORCE) return st && st->fired && !st->done ? 1.0 : 0.0;
    if (c->action == SCH_ADD_MASS) {
        dMass m;
        dBodyGetMass(s->body[c->point.seg], &m);
        return m.mass;
    }
    return st && st->ntg ? *st->tg[0].ptr : 0.0;
}

int schedule_would_fire(const tg_sim *s)
{
    const tg_params *p = s->p;
    if (!s->schedule) return 0;
    for (int i = 0; i < p->nsched; i++) {
        const tg_sched *c = &p->sched[i];
        const sched_state *st = &s->schedule->st[i];
        if (st->fired) continue;
        if (c->at_x ? root_x(s) >= c->at : s->t >= c->at - 1e-12) return 1;
    }
    return 0;
}

int schedule_fired_flag(const tg_sim *s, int i)
{
    return s->schedule && s->schedule->st[i].fired;
}

int schedule_x_max(const tg_sim *s, double *x)
{
    if (!s->schedule || !s->schedule->track_x) return 0;
    *x = s->schedule->x_max;
    return 1;
}

int schedule_copy_numbers(const tg_sim *s, tg_params *to, const tg_params *from, int nsched)
{
    if (!s->schedule) return 0;
    int finite = 1;
    for (int i = 0; i < nsched && i < s->p->nsched; i++) {
        const sched_state *st = &s->schedule->st[i];
        for (size_t k = 0; k < st->ntg; k++) {
            size_t off = (size_t)((const char *)st->tg[k].ptr - (const char *)&s->cur);
            double v;
            memcpy(&v, (const char *)from + off, sizeof v);
            finite &= isfinite(v) != 0;
            memcpy((char *)to + off, &v, sizeof v);
        }
    }
    return finite ? 0 : -1;
}

/* The schedule's position: per change whether and when it fired, whether it is done, and the
 * values it started from. A change that had not fired when the state was saved takes its
 * numbers from the continuing run. */
int schedule_io(tg_sim *s, snap_io *io, int nsched_saved)
{
    if (nsched_saved == 0) return 0; /* a state without changes; this run may add some */
    if (!s->schedule) {
        if (!io->loading) return nsched_saved == 0 ? 0 : -1;
        if (nsched_saved) return -1;
        return 0;
    }
    struct tg_schedule *sc = s->schedule;
    SNAP(io, sc->track_x);
    SNAP(io, sc->x_max);
    for (int i = 0; i < nsched_saved; i++) {
        sched_state *st = &sc->st[i];
        sched_state tmp = *st;
        SNAP(io, tmp.fired);
        SNAP(io, tmp.done);
        SNAP(io, tmp.t_fired);
        SNAP(io, tmp.mass_base);
        size_t n = st->ntg;
        SNAP(io, n);
        if (io->loading && n != st->ntg) return -1;
        for (size_t k = 0; k < n; k++) {
            SNAP(io, st->tg[k].base);
            if (io->loading && !isfinite(st->tg[k].base)) return -1;
        }
        if (io->loading) {
            /* untrusted input: the flags as flags, the times and the mass as a run leaves them */
            if ((tmp.fired != 0 && tmp.fired != 1) || (tmp.done != 0 && tmp.done != 1) || (tmp.done && !tmp.fired) ||
                !isfinite(tmp.t_fired) || !isfinite(tmp.mass_base) || tmp.mass_base < 0)
                return -1;
            st->fired = tmp.fired;
            st->done = tmp.done;
            st->t_fired = tmp.t_fired;
            st->mass_base = tmp.mass_base;
        }
    }
    return io->failed ? -1 : 0;
}

/* ---- scheduled values under the reader's rules --------------------------------------------
 * A `set` or `scale` writes numbers the reader never saw. Before the run, each change's end
 * values are computed (set: its value; scale: the values it starts from times its factor, the
 * changes taken in the order they fire, each on what the earlier ones made), written into a
 * copy of the files' tree at their paths and bound again (params_bind, without the schedule):
 * a value the files could not hold is refused as they would refuse it (its range, finite, a
 * lower limit above the upper, ...). A ramp passes between the values it starts and ends at. */

/* The text of v that both readers take as v (c/README.md, "Numbers"): "1.0e+05", "0.5". */
static void number_text(double v, char *out, size_t n)
{
    char t[40];
    snprintf(t, sizeof t, "%.17g", v);
    char *e = strchr(t, 'e');
    if (!isfinite(v)) snprintf(out, n, "%s", t); /* the reader refuses it: not finite */
    else if (e) {
        const char *x = e + 1;
        char sign = *x == '-' || *x == '+' ? *x++ : '+';
        *e = 0;
        snprintf(out, n, "%s%se%c%s", t, strchr(t, '.') ? "" : ".0", sign, x);
    } else snprintf(out, n, "%s%s", t, strchr(t, '.') ? "" : ".0");
}

/* A new scalar of v where `at` was written (its file and line, for the reader's messages). */
static ynode *number_node(double v, const ynode *at)
{
    char text[48];
    number_text(v, text, sizeof text);
    return yt_new_scalar(text, at ? at->file : "schedule", at ? at->line : 0);
}

/* Registry entry e's numbers (in p) into the tree at its path, as new nodes in place of the old:
 * a number, or a list of them (also where the files gave one number for a whole list).
 * Matrices keep their text: their numbers are checked as numbers (finite, within
 * TG_MAX_MAGNITUDE). 0, or -1 out of memory. */
static int put_entry(ynode *tree, const tg_reg_entry *e, const tg_params *p)
{
    const double *v = (const double *)((const char *)p + e->off);
    if (e->rows > 1) return 0;
    const ynode *node = yt_find_path(tree, e->path);
    yt_error err = { { 0 } };
    if (e->cols == 1) return yt_set_path(tree, e->path, number_node(v[0], node), &err) ? -1 : 0;
    if (node && node->kind != YT_SCALAR && !(node->kind == YT_SEQ && node->n == (size_t)e->cols)) return 0;
    ynode *seq = yt_new_seq(node ? node->file : "schedule", node ? node->line : 0);
    for (int k = 0; seq && k < e->cols; k++) {
        const ynode *at = node && node->kind == YT_SEQ ? node->items[k] : node;
        if (yt_seq_push(seq, number_node(v[k], at))) {
            yt_free(seq);
            return -1;
        }
    }
    return yt_set_path(tree, e->path, seq, &err) ? -1 : 0;
}

/* The order changes fire in: by time, then those that wait for a place, as listed. */
static void firing_order(const tg_params *p, int *order)
{
    int n = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < p->nsched; i++)
            if (p->sched[i].at_x == pass) order[n++] = i;
    for (int i = 1; i < n; i++) /* insertion sort, stable: the times of the first pass */
        for (int k = i; k > 0 && !p->sched[order[k]].at_x && !p->sched[order[k - 1]].at_x &&
                        p->sched[order[k - 1]].at > p->sched[order[k]].at; k--) {
            int t = order[k];
            order[k] = order[k - 1];
            order[k - 1] = t;
        }
}

int schedule_check_values(const ynode *root, const tg_params *p, const tg_registry *reg, yt_error *err)
{
    if (p->nsched == 0) return 0;
    tg_params *cur = malloc(sizeof *cur), *again = malloc(sizeof *again);
    ynode *tree = yt_clone(root);
    int rc = -1, order[TG_MAX_SCHED];
    if (!cur || !again || !tree) {
        yt_fail(err, "out of memory");
        goto done;
    }
    memcpy(cur, p, sizeof *cur);
    yt_remove(tree, "schedule");
    firing_order(p, order);
    for (int n = 0; n < p->nsched; n++) {
        int i = order[n];
        const tg_sched *c = &p->sched[i];
        if ((c->action != SCH_SET && c->action != SCH_SCALE) || (c->path[0] && forbidden(c->path))) continue;
        for (size_t k = 0; k < reg->n; k++) {
            const tg_reg_entry *e = &reg->e[k];
            if (!targets(c, e) || !entry_fits(e)) continue;
            double *v = (double *)((char *)cur + e->off);
            for (int r = 0; r < e->rows; r++)
                for (int q = 0; q < e->cols; q++) {
                    double *x = v + r * e->stride + q;
                    *x = c->action == SCH_SET ? c->value : *x * c->value;
                    if (!isfinite(*x) || fabs(*x) > TG_MAX_MAGNITUDE) {
                        yt_fail(err, AT_FMT "schedule.%d (%s) would make %s %g (allowed: finite, at most %g in "
                                "magnitude)", AT_ARGS(reg, i), i, c->name, e->path, *x, TG_MAX_MAGNITUDE);
                        goto done;
                    }
                }
            if (put_entry(tree, e, cur)) {
                yt_fail(err, "out of memory");
                goto done;
            }
        }
        yt_error why = { { 0 } };
        if (params_bind(tree, NULL, again, NULL, &why)) { /* no schedule: no group named */
            yt_fail(err, AT_FMT "schedule.%d (%s) sets %s to values the parameters refuse: %s", AT_ARGS(reg, i),
                    i, c->name, c->group ? "its group" : c->path, why.msg);
            goto done;
        }
    }
    rc = 0;
done:
    yt_free(tree);
    free(cur);
    free(again);
    return rc;
}
