/* snapshot.c: a run's whole state in a file (see include/snapshot.h for what it holds).
 *
 * The file: a text line "taga-state 2", then length-prefixed blocks: the program version, the
 * compatibility text, the parameters as the run began and as they are now, the simulation's
 * fields (one list, sim_io, for both directions), the ODE bodies, the schedule, the CVODE
 * histories and the trace so far, all packed as runs of zeros and literals (snapio.h: nine
 * tenths of the bytes are the parameter tables' unused zeros); last the SHA-256 of everything
 * before it, so that a truncated or altered file is refused instead of half loaded.
 */
#include "snapshot.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <openssl/evp.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomicfile.h"
#include "body.h"
#include "cpg.h"
#include "cpg_cvode.h"
#include "outcome.h"
#include "schedule.h"
#include "snapio.h"

#define MAGIC "taga-state 2\n"
#define MAX_STATE_BYTES (1ul << 30)
/* What a state's runs of zeros may unpack to beyond its fixed part: this many times the file's
 * length. Measured on the shipped 1995 walker, the part that grows with the run (events,
 * touchdowns, strides, CVODE's history, the trace) unpacks to 2.6 times its packed bytes (a
 * 60 s run without a trace), the whole trace-free state of 12 s to 5.3 times. */
#define STATE_GROWTH 32
/* Room for the small fields of a state (bodies, the collision space's order, the schedule,
 * flags and counts) besides the blocks state_max_bytes counts. */
#define STATE_SMALL_BYTES (1ul << 16)

/* A block of variable length (text, a parameter struct): its length, then its bytes. */
static void snap_blob(snap_io *io, void *ptr, size_t n)
{
    size_t len = n;
    SNAP(io, len);
    if (io->loading && len != n) { io->failed = 1; return; }
    snap_bytes(io, ptr, n);
}

/* Load only: a block of any length, allocated (NUL-terminated for text). */
static char *snap_read_blob(snap_io *io, size_t *n)
{
    size_t len = 0;
    SNAP(io, len);
    if (io->failed || len > io->len - io->pos) { io->failed = 1; return NULL; }
    char *b = malloc(len + 1);
    if (!b) { io->failed = 1; return NULL; }
    snap_bytes(io, b, len);
    b[len] = 0;
    *n = len;
    return b;
}

static void save_text(snap_io *io, const char *text, size_t n)
{
    SNAP(io, n);
    snap_bytes(io, (void *)text, n);
}

/* Every field of the simulation that carries over from one step to the next, apart from the
 * ODE world (bodies below), the schedule (schedule_io) and CVODE (histories below). The
 * fields derived from the parameters at build (axes, offsets, merged bodies) are rebuilt. */
static void sim_io(snap_io *io, tg_sim *s)
{
    SNAP(io, s->proj_cs);
    SNAP(io, s->rec);
    SNAP(io, s->nrec);
    SNAP(io, s->spring_active);
    SNAP(io, s->spring_anchor);
    SNAP(io, s->segment_touch);
    SNAP(io, s->u);
    SNAP(io, s->v);
    SNAP(io, s->y);
    SNAP(io, s->S);
    SNAP(io, s->cvode_state);
    SNAP(io, s->cpg_changed);
    SNAP(io, s->u_sh);
    SNAP(io, s->v_sh);
    SNAP(io, s->sh_sq);
    SNAP(io, s->sh_max);
    SNAP(io, s->sh_n);
    SNAP(io, s->sh_failed);
    SNAP(io, s->Tm);
    SNAP(io, s->Tr);
    SNAP(io, s->Ti);
    SNAP(io, s->Tp);
    SNAP(io, s->Tj);
    SNAP(io, s->th_raw);
    SNAP(io, s->w_raw);
    SNAP(io, s->w_filt);
    SNAP(io, s->s);
    SNAP(io, s->phi_prev);
    SNAP(io, s->dphi_filt);
    SNAP(io, s->t);
    SNAP(io, s->step);
    SNAP(io, s->start_height);
    SNAP(io, s->fallen);
    SNAP(io, s->exploded);
    SNAP(io, s->fall_time);
    SNAP(io, s->fall_rule);
    SNAP(io, s->deb_on);
    SNAP(io, s->raw_on_prev);
    SNAP(io, s->raw_on_since);
    SNAP(io, s->deb_state);
    SNAP(io, s->raw_state);
    SNAP(io, s->raw_state_since);
    snap_array(io, (void **)&s->td, &s->ntd, &s->captd, sizeof *s->td);
    snap_array(io, (void **)&s->stride, &s->nstride, &s->capstride, sizeof *s->stride);
    SNAP(io, s->cur_stride);
    SNAP(io, s->cur_open);
    snap_array(io, (void **)&s->seq, &s->nseq, &s->capseq, sizeof *s->seq);
    snap_array(io, (void **)&s->ev, &s->nev, &s->capev, sizeof *s->ev);
    SNAP(io, s->x_start);
    SNAP(io, s->x_settle);
    SNAP(io, s->flight_time);
    SNAP(io, s->have_settle);
    SNAP(io, s->stride_closed);
    SNAP(io, s->changed_at);
}

/* One ODE body as ODE holds it. */
typedef struct {
    dReal pos[3], q[4], R[12], lvel[3], avel[3];
    dMass mass;
} body_state;

static void body_get(dBodyID b, body_state *st)
{
    memset(st, 0, sizeof *st);
    memcpy(st->pos, dBodyGetPosition(b), sizeof st->pos);
    memcpy(st->q, dBodyGetQuaternion(b), sizeof st->q);
    memcpy(st->R, dBodyGetRotation(b), sizeof st->R);
    memcpy(st->lvel, dBodyGetLinearVel(b), sizeof st->lvel);
    memcpy(st->avel, dBodyGetAngularVel(b), sizeof st->avel);
    dBodyGetMass(b, &st->mass);
}

/* ODE renormalises a quaternion it is given (dBodySetQuaternion, dBodySetRotation), and not
 * every quaternion a step leaves is a fixed point of that normalisation: measured, a third to
 * two thirds of them are. With the projection (ball_projection) the run itself last set each
 * rotation from its planar angle, and setting it again the same way gives it back. With ODE
 * hinges the rotation is the step's own: it is set through ODE (which moves the body's geoms
 * and recomputes what depends on it) and then its saved bits are written back into the body's
 * quaternion and rotation matrix, which dBodyGetQuaternion and dBodyGetRotation point at.
 * Either way body_put compares the body with the saved one bit for bit and fails if ODE did not
 * keep it. */
static void put_rotation(const tg_sim *s, int seg, const body_state *st)
{
    dBodyID b = s->body[seg];
    if (s->p->planar == PLANAR_BALL_PROJECTION) {
        body_set_planar_rotation(b, s->proj_cs[seg]);
        return;
    }
    dBodySetQuaternion(b, st->q);
    memcpy((dReal *)dBodyGetQuaternion(b), st->q, sizeof st->q);
    memcpy((dReal *)dBodyGetRotation(b), st->R, sizeof st->R);
}

/* Put a body back: -1 if ODE did not reproduce it bit for bit. */
static int body_put(const tg_sim *s, int seg, const body_state *st)
{
    dBodyID b = s->body[seg];
    int same = !memcmp(dBodyGetQuaternion(b), st->q, sizeof st->q) && !memcmp(dBodyGetRotation(b), st->R, sizeof st->R);
    if (same) {
        /* as built (a state saved before the first step): setting it would turn 0 into -0 */
    } else put_rotation(s, seg, st);
    dBodySetPosition(b, st->pos[0], st->pos[1], st->pos[2]);
    dBodySetLinearVel(b, st->lvel[0], st->lvel[1], st->lvel[2]);
    dBodySetAngularVel(b, st->avel[0], st->avel[1], st->avel[2]);
    dMass m = st->mass;
    dBodySetMass(b, &m);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
    body_state back;
    body_get(b, &back);
    return memcmp(&back, st, sizeof back) ? -1 : 0;
}

/* ODE's simple space keeps its geoms in a list that a geom moves to the front of when it is
 * marked moved, and collision reports contacts in the list's order, which decides the order of
 * the contact rows in the next step. The order is therefore part of the state: saved as the
 * geoms' tags, front first, and rebuilt by cleaning every geom (a collision pass with no
 * callback work) and then marking them moved back to front. */
#define MAX_GEOMS (TG_MAX_SEG + TG_MAX_CONTACT)

static void space_order_get(const tg_sim *s, int tags[MAX_GEOMS], int *n)
{
    *n = dSpaceGetNumGeoms(s->space);
    if (*n > MAX_GEOMS) *n = MAX_GEOMS;
    for (int i = 0; i < *n; i++) tags[i] = (int)(intptr_t)dGeomGetData(dSpaceGetGeom(s->space, i));
}

static dGeomID geom_of(const tg_sim *s, int tag)
{
    return tag >= 0 ? (tag < s->p->ncontact ? s->contact_geom[tag] : NULL)
                    : (-1 - tag < s->p->nseg ? s->seg_geom[-1 - tag] : NULL);
}

static void no_pairs(void *data, dGeomID a, dGeomID b)
{
    (void)data; (void)a; (void)b;
}

static int space_order_put(tg_sim *s, const int tags[MAX_GEOMS], int n)
{
    if (n != dSpaceGetNumGeoms(s->space)) return -1;
    dSpaceCollide(s->space, NULL, no_pairs);
    for (int i = n - 1; i >= 0; i--) {
        dGeomID g = geom_of(s, tags[i]);
        if (!g) return -1;
        dVector3 off;
        dGeomCopyOffsetPosition(g, off);
        dGeomSetOffsetPosition(g, off[0], off[1], off[2]);
    }
    int now[MAX_GEOMS], m;
    space_order_get(s, now, &m);
    return m == n && !memcmp(now, tags, (size_t)n * sizeof *now) ? 0 : -1;
}

/* A CVODE history: whether there is one, then its counters, start and input rows. */
static void save_history(snap_io *io, const tg_cpg_cvode *c, int n)
{
    cvode_hist h;
    cvode_history(c, &h);
    SNAP(io, h.started);
    if (!h.started) return;
    SNAP(io, h.steps_before);
    SNAP(io, h.t_init);
    snap_bytes(io, (void *)h.x_init, 2 * (size_t)n * sizeof *h.x_init);
    SNAP(io, h.nlog);
    snap_bytes(io, (void *)h.log, h.nlog * (1 + (size_t)n + TG_NSTATE) * sizeof *h.log);
}

static int all_finite(const double *x, size_t n);
#define FINITE(a) all_finite((const double *)(a), sizeof(a) / sizeof(double))
#define IN(v, lo, hi) ((v) >= (lo) && (v) <= (hi))

/* Load a history and replay it into a new solver *c; u, v must come out as saved. */
static int load_history(snap_io *io, tg_sim *s, tg_cpg_cvode **c, double *u, double *v, yt_error *err,
                        const char *what, double t_state, long step_state, double dt, int replay)
{
    const tg_params *p = s->p;
    int n = p->nneuron;
    cvode_hist h;
    memset(&h, 0, sizeof h);
    SNAP(io, h.started);
    if (io->failed || !h.started) return io->failed ? -1 : 0;
    SNAP(io, h.steps_before);
    SNAP(io, h.t_init);
    size_t row = 1 + (size_t)n + TG_NSTATE;
    double *x = malloc(2 * (size_t)n * sizeof *x);
    if (!x) return -1;
    snap_bytes(io, x, 2 * (size_t)n * sizeof *x);
    SNAP(io, h.nlog);
    if (io->failed || h.nlog > (io->len - io->pos) / (row * sizeof(double))) {
        free(x);
        io->failed = 1;
        return -1;
    }
    h.x_init = x;
    double *log = malloc(h.nlog * row * sizeof *log + 1);
    if (!log) { free(x); return -1; }
    snap_bytes(io, log, h.nlog * row * sizeof *log);
    h.log = log;
    /* untrusted input: a replay from far times, or to them, would run for ever. The history is
     * of this run: it starts at or before the state's time, and each row is one physics step
     * (dt) on from the last, with finite inputs. */
    int ok = (h.started == 1) && h.steps_before >= 0 && isfinite(h.t_init) && h.t_init >= 0 &&
             h.t_init <= t_state + dt && h.nlog <= (size_t)step_state + 1 && all_finite(x, 2 * (size_t)n);
    double t0 = h.t_init;
    for (size_t k = 0; ok && k < h.nlog; k++) {
        const double *r = log + k * row;
        ok = isfinite(r[0]) && r[0] > t0 && r[0] - t0 <= 2 * dt && r[0] <= t_state + dt && all_finite(r + 1, row - 1);
        t0 = r[0];
    }
    if (!ok) {
        free(x);
        free(log);
        yt_fail(err, "the %s's CVODE history is not one of this run (damaged or altered)", what);
        return -1;
    }
    if (!replay) { /* another solver, tolerance or step at the load: a new solver from u and v */
        free(x);
        free(log);
        s->cpg_changed = 1;
        return 0;
    }
    if (!*c) *c = cvode_create(n, p->cvode_rtol, p->cvode_atol, p->cvode_diagonal);
    double uu[TG_MAX_NEURON], vv[TG_MAX_NEURON];
    int rc = *c ? cvode_replay(*c, &s->cpg, &h, uu, vv) : -1;
    free(x);
    free(log);
    if (rc) {
        yt_fail(err, "the %s's CVODE history could not be replayed (%s)", what, cvode_failure(*c));
        return -1;
    }
    if (memcmp(uu, u, (size_t)n * sizeof *u) || memcmp(vv, v, (size_t)n * sizeof *v)) {
        yt_fail(err, "the %s's CVODE history, replayed, does not reach the saved neuron state", what);
        return -1;
    }
    return 0;
}

/* ---- a loaded state is untrusted input ----------------------------------------------------
 * A state file's SHA-256 only says that it is whole: anyone who can write the file can also
 * seal it again. So nothing in it is used as a count, an index, a size or a flag before it is
 * checked against this run. The parameter blocks are not checked field by field (fields are
 * added to tg_params over time): the continuing run's own parameters, bound from its files,
 * are the reference. The state's compatibility text equals this run's (checked first), so the
 * saved blocks must equal this run's model byte for byte, apart from the fields the
 * compatibility text leaves out (run.*, the schedule, outcome.measure.horizon,
 * outcome.stop_when_converged: FREE below), and, in the block as the schedule made it, the
 * numbers the schedule changes (schedule_copy_numbers), which must be finite. */
static const struct {
    size_t off, len;
} FREE[] = {
    { offsetof(tg_params, duration), sizeof(double) },
    { offsetof(tg_params, trace_every), sizeof(double) },
    { offsetof(tg_params, horizon), sizeof(double) },
    { offsetof(tg_params, stop_when_converged), sizeof(int) },
    { offsetof(tg_params, nsched), sizeof(int) },
    { offsetof(tg_params, sched), sizeof(((tg_params *)0)->sched) },
};

/* What a run that goes on from a state may also change there (c/README.md, "State
 * snapshots"): the numerics and contact values of LOAD_CHANGE, each a byte range of tg_params
 * named by its parameter path, and the contact points' radii; and what acts only at the start
 * (START_ONLY: the initial state, which the state replaces, and the model's name; CORRECTIONS:
 * the start-up corrections, which must have ended by the state's time). The compatibility text
 * leaves the same paths out (snapshot_compat_text); the blocks are checked byte for byte but for
 * these. */
typedef struct {
    const char *path;
    size_t off, len;
    int numbers; /* doubles (else ints: enums, counts, flags, or text) */
} free_field;
#define FF(path, m) { path, offsetof(tg_params, m), sizeof(((tg_params *)0)->m), 0 }
#define FD(path, m) { path, offsetof(tg_params, m), sizeof(((tg_params *)0)->m), 1 }
static const free_field LOAD_CHANGE[] = {
    FD("numerics.dt", dt),
    FF("numerics.cpg_integrator", cpg_integrator),
    FF("numerics.cpg_substeps", cpg_substeps),
    FF("numerics.cpg_shadow", cpg_shadow),
    FD("numerics.cvode.rtol", cvode_rtol),
    FD("numerics.cvode.atol", cvode_atol),
    FF("numerics.cvode.linear_solver", cvode_diagonal),
    FF("numerics.angular_velocity_filter.mode", filter),
    FD("numerics.angular_velocity_filter.alpha", filter_alpha),
    FF("world.gravity", grav_mode),
    FD("world.ground.k", ground_k),
    FD("world.ground.b", ground_b),
    FD("world.ground.mu", ground_mu),
    FF("global_states.definition", states_def),
    FF("global_angle.sensed", phi_source),
    FD("global_angle.per_state_from", per_state_from),
    FD("global_angle.per_state.phi", phi_const),
    FD("global_angle.per_state.dphi", dphi_const),
    /* the rhythmic input (Taga 1995 Part II): a cycle goes on with the drive on */
    FF("neurons.rhythmic_input", rin_enabled),
    FD("neurons.rhythmic_input.amplitude", rin_amplitude),
    FD("neurons.rhythmic_input.period", rin_period),
    FD("neurons.rhythmic_input.phase", rin_phase),
    FD("neurons.rhythmic_input.weights", rin_weight),
};
/* the start-up corrections of thesis 3.7: they may differ only if they have ended (correction_after) */
static const free_field CORRECTIONS[] = {
    FF("corrections.forces", nforce),
    FF("corrections.forces", force),
    FF("corrections.stance_hold", hold_enabled),
    FF("corrections.stance_hold.force", hold_force),
    FF("corrections.stance_hold.until", hold_until),
    FF("corrections.stance_hold.at", hold_contact),
};
/* what the state replaces (the model's description is text, not in tg_params: "model" goes whole) */
static const free_field START_ONLY[] = {
    FF("model", model_name),
    FF("initial.root.position", root_pos),
    FF("initial.root.velocity", root_vel),
    FF("initial.angles", angle0),
    FF("initial.angular_velocities", angvel0),
    FF("neurons.initial.u", u_init),
    FF("neurons.initial.v", v_init),
};
#define NFF(t) (sizeof(t) / sizeof(t[0]))
#define RADIUS_OFF(c) (offsetof(tg_params, contact) + (size_t)(c) * sizeof(tg_contact) + offsetof(tg_contact, radius))

/* The saved values of those fields are not this run's, but they are untrusted input all the same:
 * each within what the reader allows (an enum or flag among its values, a count within its
 * array, every number finite), as the run's own were checked. NULL, or the path of the first
 * that is not. */
static const char *free_fields_bad(const tg_params *p)
{
    static const struct {
        const char *path;
        size_t off;
        int lo, hi;
    } INTS[] = {
        { "numerics.cpg_integrator", offsetof(tg_params, cpg_integrator), 0, 1 },
        { "numerics.cpg_substeps", offsetof(tg_params, cpg_substeps), 1, TG_MAX_CPG_SUBSTEPS },
        { "numerics.cpg_shadow", offsetof(tg_params, cpg_shadow), 0, 1 },
        { "numerics.cvode.linear_solver", offsetof(tg_params, cvode_diagonal), 0, 1 },
        { "numerics.angular_velocity_filter.mode", offsetof(tg_params, filter), 0, 2 },
        { "world.gravity", offsetof(tg_params, grav_mode), 0, 1 },
        { "global_states.definition", offsetof(tg_params, states_def), 0, 1 },
        { "global_angle.sensed", offsetof(tg_params, phi_source), 0, 1 },
        { "neurons.rhythmic_input", offsetof(tg_params, rin_enabled), 0, 1 },
        { "corrections.forces", offsetof(tg_params, nforce), 0, TG_MAX_FORCE },
        { "corrections.stance_hold", offsetof(tg_params, hold_enabled), 0, 1 },
        { "corrections.stance_hold.at", offsetof(tg_params, hold_contact[0]), 0, TG_MAX_CONTACT - 1 },
        { "corrections.stance_hold.at", offsetof(tg_params, hold_contact[1]), 0, TG_MAX_CONTACT - 1 },
    };
    for (size_t i = 0; i < NFF(INTS); i++) {
        int v;
        memcpy(&v, (const char *)p + INTS[i].off, sizeof v);
        if (v < INTS[i].lo || v > INTS[i].hi) return INTS[i].path;
    }
    if (!memchr(p->model_name, 0, sizeof p->model_name)) return "model.name";
    for (size_t i = 0; i < NFF(LOAD_CHANGE); i++) /* the numbers among them: finite */
        if (LOAD_CHANGE[i].numbers &&
            !all_finite((const double *)((const char *)p + LOAD_CHANGE[i].off), LOAD_CHANGE[i].len / sizeof(double)))
            return LOAD_CHANGE[i].path;
    for (int c = 0; c < TG_MAX_CONTACT; c++)
        if (!isfinite(p->contact[c].radius)) return "contacts.*.radius";
    for (int k = 0; k < p->nforce; k++)
        if (!IN(p->force[k].seg, 0, TG_MAX_SEG - 1) || !isfinite(p->force[k].frac) || !FINITE(p->force[k].f) ||
            !isfinite(p->force[k].start) || !isfinite(p->force[k].duration))
            return "corrections.forces";
    if (!isfinite(p->hold_until) || !FINITE(p->hold_force) || !FINITE(p->root_pos) || !FINITE(p->root_vel) ||
        !FINITE(p->angle0) || !FINITE(p->angvel0) || !FINITE(p->u_init) || !FINITE(p->v_init))
        return "initial or corrections";
    return NULL;
}

/* Copy the fields a loaded state may differ in from `from` into `to`. */
static void copy_free(tg_params *to, const tg_params *from)
{
    for (size_t i = 0; i < NFF(FREE); i++)
        memcpy((char *)to + FREE[i].off, (const char *)from + FREE[i].off, FREE[i].len);
    for (size_t i = 0; i < NFF(LOAD_CHANGE); i++)
        memcpy((char *)to + LOAD_CHANGE[i].off, (const char *)from + LOAD_CHANGE[i].off, LOAD_CHANGE[i].len);
    for (size_t i = 0; i < NFF(START_ONLY); i++)
        memcpy((char *)to + START_ONLY[i].off, (const char *)from + START_ONLY[i].off, START_ONLY[i].len);
    for (size_t i = 0; i < NFF(CORRECTIONS); i++)
        memcpy((char *)to + CORRECTIONS[i].off, (const char *)from + CORRECTIONS[i].off, CORRECTIONS[i].len);
    for (int c = 0; c < TG_MAX_CONTACT; c++)
        memcpy((char *)to + RADIUS_OFF(c), (const char *)from + RADIUS_OFF(c), sizeof(double));
}

static int differs(const tg_params *a, const tg_params *b, size_t off, size_t len)
{
    return memcmp((const char *)a + off, (const char *)b + off, len) != 0;
}

/* The paths of LOAD_CHANGE and the radii in which this run's model differs from the state's
 * run as it began, comma-separated into out: their count. */
static void append_path(char *out, size_t n, const char *a, const char *b, const char *c)
{
    size_t len = strlen(out);
    if (len < n) snprintf(out + len, n - len, "%s%s%s%s", len ? "," : "", a, b, c);
}

static int load_changes(const tg_params *saved, const tg_params *p, char *out, size_t n)
{
    int count = 0;
    out[0] = 0;
    for (size_t i = 0; i < NFF(LOAD_CHANGE); i++)
        if (differs(saved, p, LOAD_CHANGE[i].off, LOAD_CHANGE[i].len)) {
            append_path(out, n, LOAD_CHANGE[i].path, "", "");
            count++;
        }
    for (int c = 0; c < p->ncontact; c++)
        if (differs(saved, p, RADIUS_OFF(c), sizeof(double))) {
            append_path(out, n, "contacts.", p->contact[c].name, ".radius");
            count++;
        }
    return count;
}

/* A start-up correction of p that still acts at time t or later (the name of its path into
 * what, else -1). */
static int correction_after(const tg_params *p, double t, char *what, size_t n)
{
    for (int k = 0; k < p->nforce; k++)
        if (p->force[k].duration > 0 && p->force[k].start + p->force[k].duration > t + 1e-12) {
            snprintf(what, n, "corrections.forces.%d (until %g s)", k, p->force[k].start + p->force[k].duration);
            return k;
        }
    if (p->hold_enabled && p->hold_until > t + 1e-12) {
        snprintf(what, n, "corrections.stance_hold (until %g s)", p->hold_until);
        return 0;
    }
    return -1;
}

/* Where a saved parameter block differs from what this run expects of it: -1 where it does
 * not, else the byte offset; *nonfinite when a changed number is not finite. `want` is this
 * run's model with the saved block's free fields (and the numbers its nsched changes made) put
 * in. */
static long params_mismatch(const tg_sim *s, const tg_params *saved, int numbers, int nsched, int *nonfinite)
{
    tg_params *want = malloc(sizeof *want);
    if (!want) return 0;
    memcpy(want, s->model, sizeof *want);
    copy_free(want, saved);
    *nonfinite = numbers && schedule_copy_numbers(s, want, saved, nsched) != 0;
    const unsigned char *a = (const unsigned char *)want, *b = (const unsigned char *)saved;
    long at = -1;
    for (size_t i = 0; i < sizeof *want; i++)
        if (a[i] != b[i]) {
            at = (long)i;
            break;
        }
    free(want);
    return at;
}

/* The parameter path of byte `off` of tg_params, for the message (the registry's numbers). */
static void describe_offset(const tg_sim *s, long off, char *out, size_t n)
{
    for (size_t k = 0; s->reg && k < s->reg->n; k++) {
        const tg_reg_entry *e = &s->reg->e[k];
        size_t end = e->off + ((size_t)(e->rows - 1) * (size_t)e->stride + (size_t)e->cols) * sizeof(double);
        if ((size_t)off >= e->off && (size_t)off < end) {
            snprintf(out, n, "byte %ld (in %s)", off, e->path);
            return;
        }
    }
    snprintf(out, n, "byte %ld", off);
}

static int check_params_block(const tg_sim *s, const tg_params *saved, int numbers, int nsched, const char *which,
                              const char *path, yt_error *err)
{
    int nonfinite = 0;
    long at = params_mismatch(s, saved, numbers, nsched, &nonfinite);
    if (at < 0 && !nonfinite) return 0;
    char where[160];
    if (at >= 0) describe_offset(s, at, where, sizeof where);
    yt_fail(err, "--load-state %s: damaged or altered: the state's parameters %s %s", path, which,
            at >= 0 ? "differ from this run's at " : "hold a number that is not finite");
    if (at >= 0) {
        size_t len = strlen(err->msg);
        snprintf(err->msg + len, sizeof err->msg - len, "%s", where);
    }
    return -1;
}

/* The text fields of saved schedule entries end inside their arrays (they are compared with
 * this run's as text). */
static int sched_texts_ok(const tg_params *saved, int nsched)
{
    for (int i = 0; i < nsched; i++)
        if (!memchr(saved->sched[i].name, 0, sizeof saved->sched[i].name) ||
            !memchr(saved->sched[i].path, 0, sizeof saved->sched[i].path))
            return 0;
    return 1;
}

static int all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

#define FLAG(v) ((v) == 0 || (v) == 1)

/* The simulation's fields as sim_io loaded them: each count within its array, each index
 * within what it indexes, each flag a flag, each text ended, the time on this run's step grid,
 * and (for a run that goes on) the numbers the next step starts from finite. NULL, or what is
 * wrong. */
static const char *sim_fields_bad(const tg_sim *s, int goes_on, double dt)
{
    const tg_params *p = s->p;
    if (s->step < 0 || s->t != s->step * dt) return "its step and time disagree";
    if (!IN(s->nrec, 0, TG_MAX_GROUND_REC)) return "a count of ground contacts out of range";
    for (int r = 0; r < s->nrec; r++)
        if (!IN(s->rec[r].contact, -p->nseg, p->ncontact - 1)) return "a ground contact of no contact point";
    for (int c = 0; c < TG_MAX_CONTACT; c++)
        if (!FLAG(s->spring_active[c])) return "a flag that is not 0 or 1";
    for (int i = 0; i < TG_MAX_SEG; i++)
        if (!FLAG(s->segment_touch[i])) return "a flag that is not 0 or 1";
    if (!IN(s->cvode_state, 0, TG_NSTATE) || !IN(s->s.state, 0, TG_NSTATE) || !IN(s->deb_state, -1, TG_NSTATE) ||
        !IN(s->raw_state, -1, TG_NSTATE))
        return "a global state out of 0..6";
    if (!FLAG(s->cpg_changed) || !FLAG(s->sh_failed) || !FLAG(s->fallen) || !FLAG(s->exploded) ||
        !FLAG(s->have_settle) || !FLAG(s->stride_closed) || !FLAG(s->cur_open) || !FLAG(s->s.on[0]) ||
        !FLAG(s->s.on[1]) || !FLAG(s->s.right_front) || !FLAG(s->s.have_cop) || !FLAG(s->deb_on[0]) ||
        !FLAG(s->deb_on[1]) || !FLAG(s->raw_on_prev[0]) || !FLAG(s->raw_on_prev[1]))
        return "a flag that is not 0 or 1";
    if (s->sh_n < 0 || s->sh_n > s->step) return "a count of steps out of range";
    if (!memchr(s->fall_rule, 0, sizeof s->fall_rule)) return "a text that does not end";
    if (!(s->changed_at == -1 || (s->changed_at >= 0 && s->changed_at <= s->t))) return "a time out of range";
    if (goes_on && (!FINITE(s->proj_cs) || !FINITE(s->spring_anchor) || !FINITE(s->u) || !FINITE(s->v) || !FINITE(s->y) ||
        !FINITE(s->S) || !FINITE(s->u_sh) || !FINITE(s->v_sh) || !FINITE(s->w_filt) || !isfinite(s->phi_prev) ||
        !isfinite(s->dphi_filt) || !isfinite(s->start_height) || !isfinite(s->x_start)))
        return "a number that is not finite";
    for (int i = 0; goes_on && i < p->nseg; i++) {
        double c2 = s->proj_cs[i][0] * s->proj_cs[i][0] + s->proj_cs[i][1] * s->proj_cs[i][1];
        if (p->planar == PLANAR_BALL_PROJECTION && s->primary[i] && !(fabs(c2 - 1) < 1e-6))
            return "a rotation that is not one";
    }
    for (size_t i = 0; i < s->ntd; i++)
        if (!FLAG(s->td[i].foot)) return "a touchdown of no foot";
    for (size_t i = 0; i < s->nseq; i++)
        if (!IN(s->seq[i].state, 0, TG_NSTATE)) return "a global state out of 0..6";
    for (size_t i = 0; i < s->nstride; i++)
        if (!FLAG(s->stride[i].sec_ok) || s->stride[i].n < 0) return "a stride out of range";
    if (!FLAG(s->cur_stride.sec_ok) || s->cur_stride.n < 0 || !FLAG(s->cur_stride.track.have_h) ||
        !FLAG(s->cur_stride.track.prev_ok) || !FLAG(s->cur_stride.track.cand_ok))
        return "a stride out of range";
    for (size_t i = 0; i < s->nev; i++)
        if (!memchr(s->ev[i].kind, 0, sizeof s->ev[i].kind) || !memchr(s->ev[i].detail, 0, sizeof s->ev[i].detail))
            return "a text that does not end";
    return NULL;
}

/* A saved body of segment seg: as this run built it but for what a run changes, and within
 * what a run that goes on can hold: finite, a unit quaternion (ODE keeps it one), no faster
 * than the explosion rule lets a run go on, its inertia and centre of mass as built and its
 * mass too, unless a scheduled add_mass changes it (then positive, as ODE requires). */
static int body_state_ok(const tg_sim *s, int seg, const body_state *st, int goes_on)
{
    const tg_params *p = s->p;
    dMass built;
    dBodyGetMass(s->body[seg], &built);
    if (memcmp(st->mass.c, built.c, sizeof built.c) || memcmp(st->mass.I, built.I, sizeof built.I)) return 0;
    int adds = 0;
    for (int k = 0; k < p->nsched; k++) adds |= p->sched[k].action == SCH_ADD_MASS && p->sched[k].point.seg == seg;
    if (adds ? !(isfinite(st->mass.mass) && st->mass.mass > 0) : memcmp(&st->mass.mass, &built.mass, sizeof built.mass))
        return 0;
    if (!goes_on) return 1;
    if (!FINITE(st->pos) || !FINITE(st->q) || !FINITE(st->R) || !FINITE(st->lvel) || !FINITE(st->avel)) return 0;
    double q2 = st->q[0] * st->q[0] + st->q[1] * st->q[1] + st->q[2] * st->q[2] + st->q[3] * st->q[3];
    if (!(fabs(q2 - 1) < 1e-6)) return 0;
    double vmax = fmax(p->explode_v, TG_MAX_VELOCITY), wmax = fmax(p->explode_w, TG_MAX_ANGVEL);
    double xmax = TG_MAX_POSITION + vmax * (s->t + 1);
    for (int k = 0; k < 3; k++)
        if (fabs(st->lvel[k]) > vmax || fabs(st->avel[k]) > wmax || fabs(st->pos[k]) > xmax) return 0;
    return 1;
}

/* Remove the dotted path from the tree, if it is there. */
static void drop(ynode *root, const char *path)
{
    char parent[128];
    const char *dot = strrchr(path, '.');
    ynode *m = root;
    if (dot) {
        snprintf(parent, sizeof parent, "%.*s", (int)(dot - path), path);
        m = yt_find_path(root, parent);
    }
    if (m && m->kind == YT_MAP) yt_remove(m, dot ? dot + 1 : path);
}

char *snapshot_compat_text(const ynode *root)
{
    ynode *c = yt_clone(root);
    if (!c) return NULL;
    yt_remove(c, "run");
    yt_remove(c, "schedule");
    /* what only judges the run or decides where it ends: no step depends on them */
    drop(c, "outcome.stop_when_converged");
    drop(c, "outcome.measure.horizon");
    /* what a run may change where it goes on from a state, and what acts only at the start: the
     * paths of LOAD_CHANGE, START_ONLY and CORRECTIONS, compared as numbers with their rules */
    for (size_t i = 0; i < NFF(LOAD_CHANGE); i++) drop(c, LOAD_CHANGE[i].path);
    for (size_t i = 0; i < NFF(START_ONLY); i++) drop(c, START_ONLY[i].path);
    for (size_t i = 0; i < NFF(CORRECTIONS); i++) drop(c, CORRECTIONS[i].path);
    ynode *contacts = yt_get(c, "contacts");
    for (size_t i = 0; contacts && contacts->kind == YT_MAP && i < contacts->n; i++)
        if (contacts->items[i]->kind == YT_MAP) yt_remove(contacts->items[i], "radius");
    size_t len;
    char *text = yt_emit_string(c, 0, &len);
    yt_free(c);
    return text;
}

static int digest(const unsigned char *buf, size_t n, unsigned char md[32])
{
    unsigned int mdlen = 0;
    return EVP_Digest(buf, n, md, &mdlen, EVP_sha256(), NULL) && mdlen == 32 ? 0 : -1;
}

/* The file in whole or not at all (atomicfile.c), its messages under --save-state. */
static int write_all(const char *path, const unsigned char *buf, size_t n, yt_error *err)
{
    if (atomic_write(path, buf, n, 1, err) == 0) return 0;
    char inner[YT_ERR_LEN];
    snprintf(inner, sizeof inner, "%s", err->msg);
    yt_fail(err, "--save-state %s: %s", path, inner);
    return -1;
}

int snapshot_save(const char *path, tg_sim *s, const snapshot_info *info, yt_error *err)
{
    const tg_params *p = s->p;
    snap_io io = { 0 };
    save_text(&io, info->version, strlen(info->version));
    save_text(&io, info->compat, strlen(info->compat));
    snap_blob(&io, (void *)s->model, sizeof *s->model);
    snap_blob(&io, (void *)p, sizeof *p);
    int over = info->over;
    SNAP(&io, over);
    sim_io(&io, s);
    for (int i = 0; i < p->nseg; i++) {
        if (!s->primary[i]) continue;
        body_state st;
        body_get(s->body[i], &st);
        SNAP(&io, st);
    }
    int tags[MAX_GEOMS], ngeom;
    space_order_get(s, tags, &ngeom);
    SNAP(&io, ngeom);
    SNAP(&io, tags);
    int nsched = p->nsched;
    SNAP(&io, nsched);
    if (schedule_io(s, &io, nsched)) io.failed = 1;
    unsigned long seed = dRandGetSeed();
    SNAP(&io, seed);
    save_history(&io, s->cvode, p->nneuron);
    save_history(&io, s->shadow, p->nneuron);
    int has_trace = info->trace != NULL;
    SNAP(&io, has_trace);
    if (has_trace) save_text(&io, info->trace, info->trace_len);
    /* the file: the magic line, the rest as runs of zeros and literals, the SHA-256 */
    size_t mlen = strlen(MAGIC), plen = 0;
    unsigned char *packed = NULL, md[32];
    snap_io file = { 0 };
    if (!io.failed && !zeros_pack(io.buf, io.len, &packed, &plen)) {
        snap_bytes(&file, MAGIC, mlen);
        snap_bytes(&file, packed, plen);
        if (!file.failed && !digest(file.buf, file.len, md)) snap_bytes(&file, md, sizeof md);
        else file.failed = 1;
    } else file.failed = 1;
    free(packed);
    free(io.buf);
    int rc = -1;
    if (file.failed) yt_fail(err, "--save-state %s: out of memory", path);
    else rc = write_all(path, file.buf, file.len, err);
    free(file.buf);
    return rc;
}

/* A node's text for a message: a scalar's text, else what it is. */
static const char *shown(const ynode *x)
{
    return !x ? "(absent)" : x->kind == YT_SCALAR ? x->text : x->kind == YT_MAP ? "(a mapping)" : "(a list)";
}

/* The first parameter path where trees a and b differ, with both values, into out: 1, or 0
 * when they are the same. */
static int tree_difference(const ynode *a, const ynode *b, char *path, size_t plen, char *out, size_t n)
{
    if (!a || !b || a->kind != b->kind || (a->kind == YT_SCALAR && strcmp(a->text, b->text)) ||
        (a->kind == YT_SEQ && a->n != b->n)) {
        const char *sa = shown(a), *sb = shown(b);
        if (a && b && a->kind == YT_SEQ && b->kind == YT_SEQ) {
            snprintf(out, n, "%s: saved a list of %zu, this run a list of %zu", path[0] ? path : "(top)", a->n, b->n);
            return 1;
        }
        snprintf(out, n, "%s: saved '%.80s', this run '%.80s'", path[0] ? path : "(top)", sa, sb);
        return 1;
    }
    size_t at = strlen(path);
    for (int pass = 0; pass < 2 && a->kind != YT_SCALAR; pass++) { /* a's keys or items, then b's extra keys */
        const ynode *x = pass ? b : a, *y = pass ? a : b;
        for (size_t i = 0; i < x->n; i++) {
            const ynode *xi = x->items[i], *yi;
            if (x->kind == YT_MAP) {
                yi = yt_get(y, x->keys[i]);
                if (pass && yi) continue;
                snprintf(path + at, plen - at, "%s%s", at ? "." : "", x->keys[i]);
            } else {
                if (pass) break;
                yi = y->items[i];
                snprintf(path + at, plen - at, "%s%zu", at ? "." : "", i);
            }
            if (tree_difference(pass ? yi : xi, pass ? xi : yi, path, plen, out, n)) return 1;
            path[at] = 0;
        }
    }
    return 0;
}

/* Where two compatibility texts differ, as a parameter path and both values (the texts are
 * YAML the program wrote; a text that does not parse is named as damaged). */
static void first_difference(const char *a, const char *b, char *out, size_t n)
{
    yt_error e1 = { { 0 } }, e2 = { { 0 } };
    ynode *ta = yt_parse_string(a, "state", 1, &e1), *tb = yt_parse_string(b, "this run", 1, &e2);
    char path[256] = "";
    if (!ta || !tb || !tree_difference(ta, tb, path, sizeof path, out, n))
        snprintf(out, n, "%s", ta ? "its parameters' text (damaged or altered)" : "its parameters' text, which does not parse");
    yt_free(ta);
    yt_free(tb);
}

/* The continuing run may change what the state's run had not done yet: a scheduled change
 * that had not fired, in its numbers only, and only if it would not have fired already. */
static int check_schedule(const tg_sim *s, const tg_params *saved0, const int *fired, double x_max,
                          int have_x, const char *path, yt_error *err)
{
    const tg_params *p = s->p;
    if (p->nsched < saved0->nsched) {
        yt_fail(err, "--load-state %s: the state's run had %d scheduled changes, this run has %d (a run that goes "
                "on from a state keeps its changes and may add more after them)", path, saved0->nsched, p->nsched);
        return -1;
    }
    double t_last = s->step > 0 ? (s->step - 1) * p->dt : -1; /* the last time the schedule looked */
    double P[2];
    body_point(s, p->root.seg, p->root.frac, P);
    for (int i = saved0->nsched; i < p->nsched; i++) { /* added here: they fire after the state */
        const tg_sched *b = &p->sched[i];
        if (!b->at_x && t_last >= b->at - 1e-12) {
            yt_fail(err, "--load-state %s: schedule.%d (%s) is added to the state's run and fires at t = %g s, "
                    "not after the state's time %.9g s (allowed: at.time >= %.9g)", path, i, b->name, b->at, s->t, s->t);
            return -1;
        }
        if (b->at_x && b->at <= P[0]) {
            yt_fail(err, "--load-state %s: schedule.%d (%s) is added to the state's run and fires at x = %g m, "
                    "which the walker had passed (its x is %g m at the state's time)", path, i, b->name, b->at, P[0]);
            return -1;
        }
    }
    for (int i = 0; i < saved0->nsched; i++) {
        const tg_sched *a = &saved0->sched[i], *b = &p->sched[i];
        if (fired[i]) {
            if (memcmp(a, b, sizeof *a)) {
                yt_fail(err, "--load-state %s: schedule.%d (%s) had already fired in the state's run and "
                        "must not change", path, i, a->name);
                return -1;
            }
            continue;
        }
        if (strcmp(a->name, b->name) || a->action != b->action || a->at_x != b->at_x ||
            strcmp(a->path, b->path) || a->group != b->group || a->point.seg != b->point.seg ||
            a->point.frac != b->point.frac) {
            yt_fail(err, "--load-state %s: schedule.%d is '%s' in the state's run and '%s' here: only its "
                    "numbers (at, value, ramp, force, duration) may differ", path, i, a->name, b->name);
            return -1;
        }
        if (!b->at_x && t_last >= b->at - 1e-12) {
            yt_fail(err, "--load-state %s: schedule.%d (%s) fires at t = %g s, before the state's time "
                    "%g s, so the state's run would not have been its prefix", path, i, b->name, b->at, s->t);
            return -1;
        }
        if (b->at_x && (!have_x || x_max >= b->at)) {
            yt_fail(err, "--load-state %s: schedule.%d (%s) fires at x = %g m, %s", path, i, b->name, b->at,
                    have_x ? "which the walker had already passed in the state's run"
                           : "and the state's run did not follow the walker's x");
            return -1;
        }
    }
    return 0;
}

static unsigned char *read_file(const char *path, size_t *n, yt_error *err)
{
    FILE *f = yt_open_regular(path, err); /* a FIFO would wait for a writer */
    if (!f) {
        char inner[YT_ERR_LEN];
        snprintf(inner, sizeof inner, "%s", err->msg);
        yt_fail(err, "--load-state %s", inner);
        return NULL;
    }
    struct stat st;
    if (fstat(fileno(f), &st) || st.st_size < 0 || (unsigned long)st.st_size > MAX_STATE_BYTES) {
        yt_fail(err, "--load-state %s: not a state file (size past %lu bytes)", path, MAX_STATE_BYTES);
        fclose(f);
        return NULL;
    }
    size_t len = (size_t)st.st_size;
    unsigned char *b = malloc(len ? len : 1);
    if (!b || fread(b, 1, len, f) != len) {
        yt_fail(err, "--load-state %s: cannot read: %s", path, b ? "short read" : "out of memory");
        free(b);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *n = len;
    return b;
}

int snapshot_load(const char *path, tg_sim *s, const snapshot_info *info, snapshot_loaded *out,
                  yt_error *err)
{
    memset(out, 0, sizeof *out);
    size_t len = 0;
    unsigned char *file = read_file(path, &len, err);
    if (!file) return -1;
    int rc = snapshot_load_bytes(path, file, len, s, info, out, err);
    free(file);
    return rc;
}

/* The most bytes a state of this run can unpack to: its fixed part (the version and the
 * compatibility text this run has, the parameters twice, at most the whole simulation, the
 * small fields) and STATE_GROWTH times the file for what grows with the run. A file that
 * declares more is refused before anything is allocated (a re-sealed file of 61 bytes
 * declared 1 GiB of zeros and took 7 s to fill them). */
static size_t state_max_bytes(const snapshot_info *info, size_t file_len)
{
    size_t fixed = strlen(info->version) + strlen(info->compat) + 2 * sizeof(tg_params) + sizeof(tg_sim) +
                   STATE_SMALL_BYTES;
    size_t max = file_len > (MAX_STATE_BYTES - fixed) / STATE_GROWTH ? MAX_STATE_BYTES : fixed + STATE_GROWTH * file_len;
    return max < MAX_STATE_BYTES ? max : MAX_STATE_BYTES;
}

int snapshot_load_bytes(const char *path, const unsigned char *file, size_t len, tg_sim *s,
                        const snapshot_info *info, snapshot_loaded *out, yt_error *err)
{
    memset(out, 0, sizeof *out);
    unsigned char *buf = NULL;
    tg_params *saved0 = NULL, *now = NULL;
    snap_io io = { .loading = 1 };
    unsigned char md[32];
    size_t mlen = strlen(MAGIC);
    if (len < mlen + 32 || memcmp(file, MAGIC, mlen)) {
        yt_fail(err, "--load-state %s: not a taga state file of this layout (it must start with '%.*s')",
                path, (int)mlen - 1, MAGIC);
        goto fail;
    }
    if (digest(file, len - 32, md) || memcmp(md, file + len - 32, 32)) {
        yt_fail(err, "--load-state %s: damaged (its SHA-256 does not match: truncated or altered)", path);
        goto fail;
    }
    size_t max = state_max_bytes(info, len);
    uint64_t declared = 0;
    for (int k = 0; k < 8 && mlen + k < len - 32; k++) declared |= (uint64_t)file[mlen + k] << (8 * k);
    if (declared > max) {
        yt_fail(err, "--load-state %s: damaged or altered (it declares %llu unpacked bytes; a state of this run "
                "unpacks to at most %zu from a file of %zu bytes)", path, (unsigned long long)declared, max, len);
        goto fail;
    }
    if (zeros_unpack(file + mlen, len - 32 - mlen, max, &buf, &io.len)) {
        yt_fail(err, "--load-state %s: damaged or out of memory (its runs of bytes do not unpack)", path);
        goto fail;
    }
    io.buf = buf;
    size_t n;
    char *version = snap_read_blob(&io, &n);
    if (version && strcmp(version, info->version)) {
        yt_fail(err, "--load-state %s: saved by taga %.200s; this is taga %s (a state continues only on the "
                "build that saved it)", path, version, info->version);
        free(version);
        goto fail;
    }
    free(version);
    char *compat = snap_read_blob(&io, &n);
    if (compat && strcmp(compat, info->compat)) {
        char diff[400];
        first_difference(compat, info->compat, diff, sizeof diff);
        yt_fail(err, "--load-state %s: this run's parameters differ from the state's run at %s (a run may go on "
                "from a state with other run.*, changes to come, numerics, contact values and start-up values: "
                "c/README.md, \"State snapshots\")", path, diff);
        free(compat);
        goto fail;
    }
    free(compat);
    saved0 = calloc(1, sizeof *saved0);
    now = calloc(1, sizeof *now);
    if (!saved0 || !now) {
        yt_fail(err, "--load-state %s: out of memory", path);
        goto fail;
    }
    snap_blob(&io, saved0, sizeof *saved0);
    snap_blob(&io, now, sizeof *now);
    int over = 0;
    SNAP(&io, over);
    const tg_params *p = s->p;
    if (io.failed) goto fail_msg;
    /* untrusted input (see FREE): the blocks are this run's model but for what may differ */
    if (check_params_block(s, saved0, 0, 0, "as its run began", path, err) ||
        check_params_block(s, now, 1, saved0->nsched, "as its schedule made them", path, err))
        goto fail;
    if (!(saved0->dt > 0) || !isfinite(saved0->dt) || !IN(saved0->nsched, 0, TG_MAX_SCHED)) {
        yt_fail(err, "--load-state %s: damaged or altered (its time step or schedule out of range)", path);
        goto fail;
    }
    const char *bad_free = free_fields_bad(saved0);
    if (!bad_free) bad_free = free_fields_bad(now);
    if (bad_free) {
        yt_fail(err, "--load-state %s: damaged or altered: the state's parameters hold a value no file can give "
                "at %s", path, bad_free);
        goto fail;
    }
    /* the schedule never writes its own entries: they are those the run began with */
    if (!sched_texts_ok(saved0, saved0->nsched) || now->nsched != saved0->nsched ||
        memcmp(now->sched, saved0->sched, sizeof now->sched) || (over != 0 && over != 1 && over != SNAPSHOT_STOPPED)) {
        yt_fail(err, "--load-state %s: damaged or altered (its schedule or end out of range)", path);
        goto fail;
    }
    /* the saved run's values (what the schedule made of them) in this run's parameters: the
     * numbers the schedule changes; everything else is this run's own (equal but for its
     * duration, trace interval, schedule, horizon and stop rule) */
    schedule_copy_numbers(s, &s->cur, now, saved0->nsched);
    cpg_build(p, &s->cpg);
    free(now);
    now = NULL;
    sim_io(&io, s);
    if (io.failed) goto fail_msg;
    /* a run that had ended (a fall, an explosion) only ends again: its numbers may be NaN */
    int goes_on = over != 1;
    const char *bad = sim_fields_bad(s, goes_on, saved0->dt);
    if (bad) {
        yt_fail(err, "--load-state %s: damaged or altered (%s)", path, bad);
        goto fail;
    }
    /* what this run changes where it goes on (LOAD_CHANGE, added changes), and the start-up
     * values it may hold otherwise if they have ended */
    int changes = load_changes(saved0, s->model, out->changed, sizeof out->changed);
    int corrections_differ = 0;
    for (size_t i = 0; i < NFF(CORRECTIONS); i++)
        corrections_differ |= differs(saved0, s->model, CORRECTIONS[i].off, CORRECTIONS[i].len);
    char what[96];
    if (corrections_differ && (correction_after(s->model, s->t, what, sizeof what) >= 0 ||
                          correction_after(saved0, s->t, what, sizeof what) >= 0)) {
        yt_fail(err, "--load-state %s: the start-up corrections differ from the state's run, and %s acts after the "
                "state's time %g s (allowed: corrections that have ended)", path, what, s->t);
        goto fail;
    }
    double t_saved = s->t, hist_dt = saved0->dt;
    long step_saved = s->step;
    if (saved0->dt != p->dt) { /* the clock on this run's step grid: at most half a step on */
        s->step = lround(s->t / p->dt);
        s->t = s->step * p->dt;
        out->time_shift = s->t - t_saved;
    }
    int replay_cvode = saved0->cvode_rtol == p->cvode_rtol && saved0->cvode_atol == p->cvode_atol &&
                       saved0->cvode_diagonal == p->cvode_diagonal && saved0->dt == p->dt;
    long nsteps = lround(p->duration / p->dt);
    if (s->step > nsteps) {
        yt_fail(err, "--load-state %s: the state was saved at t = %g s, past this run's end (run.duration %g s)",
                path, s->t, p->duration);
        goto fail;
    }
    int bad_body = -1;
    for (int i = 0; i < p->nseg && !io.failed; i++) {
        if (!s->primary[i]) continue;
        body_state st;
        SNAP(&io, st);
        if (io.failed) break;
        if (!body_state_ok(s, i, &st, goes_on)) {
            yt_fail(err, "--load-state %s: damaged or altered (body '%s' is not a body ODE can take)", path,
                    p->seg[i].name);
            goto fail;
        }
        if (body_put(s, i, &st) && bad_body < 0) bad_body = i;
    }
    int tags[MAX_GEOMS], ngeom = 0;
    SNAP(&io, ngeom);
    SNAP(&io, tags);
    if (!io.failed && (ngeom < 0 || ngeom > MAX_GEOMS || space_order_put(s, tags, ngeom))) {
        yt_fail(err, "--load-state %s: the collision space's order could not be rebuilt", path);
        goto fail;
    }
    s->ngeom_order = 0; /* ground.c reads the rebuilt order again */
    int nsaved = 0, nsched = p->nsched;
    SNAP(&io, nsaved);
    int fired[TG_MAX_SCHED] = { 0 };
    if (!io.failed && (nsaved != saved0->nsched || nsaved > nsched || schedule_io(s, &io, nsaved))) {
        yt_fail(err, "--load-state %s: the state's schedule (%d changes) does not fit this run's (%d), or is "
                "damaged", path, nsaved, nsched);
        goto fail;
    }
    for (int i = 0; i < nsched; i++) fired[i] = schedule_fired_flag(s, i);
    double x_max = 0;
    int have_x = schedule_x_max(s, &x_max);
    if (!io.failed && check_schedule(s, saved0, fired, x_max, have_x, path, err)) goto fail;
    int added = p->nsched - saved0->nsched;
    int cvode_same = saved0->cpg_integrator == p->cpg_integrator, shadow_same = saved0->cpg_shadow == p->cpg_shadow;
    free(saved0);
    saved0 = NULL;
    unsigned long seed = 0;
    SNAP(&io, seed);
    if (!io.failed) dRandSetSeed(seed);
    if (!io.failed && bad_body >= 0) {
        yt_fail(err, "--load-state %s: ODE did not restore body '%s' bit for bit", path, p->seg[bad_body].name);
        goto fail;
    }
    if (!io.failed && load_history(&io, s, &s->cvode, s->u, s->v, err, "integrator", t_saved, step_saved, hist_dt,
                                   replay_cvode && cvode_same && p->cpg_integrator == CPG_CVODE)) goto fail_msg;
    if (!io.failed && load_history(&io, s, &s->shadow, s->u_sh, s->v_sh, err, "shadow", t_saved, step_saved, hist_dt,
                                   replay_cvode && shadow_same && p->cpg_shadow)) goto fail_msg;
    SNAP(&io, out->has_trace);
    if (!io.failed && out->has_trace) out->trace = snap_read_blob(&io, &out->trace_len);
    if (io.failed || io.pos != io.len || !FLAG(out->has_trace)) {
        yt_fail(err, "--load-state %s: damaged or of another layout (it ends %s)", path,
                io.failed ? "too early" : "with unread bytes");
        goto fail;
    }
    /* a run that changes something here is judged from here, as after a scheduled change */
    out->changes = changes + added;
    if (out->changes > 0) s->changed_at = s->t;
    /* a run the stop rule ended goes on when this run's rule would not have ended it there */
    if (over == SNAPSHOT_STOPPED) {
        s->stop_reason = outcome_stop_rule(s);
        over = s->stop_reason != STOP_NONE;
    }
    out->over = over;
    out->t = s->t;
    out->step = s->step;
    free(buf);
    return 0;
fail_msg:
    if (io.failed) yt_fail(err, "--load-state %s: damaged (it ends too early)", path);
fail:
    free(out->trace);
    out->trace = NULL;
    free(saved0);
    free(now);
    free(buf);
    return -1;
}
