/* params.c: bind the resolved YAML tree to tg_params, checking every key, type and range.
 *
 * Every error names the file and line, the parameter path, what was found and what is
 * allowed. Unknown keys are errors. `source` keys (the provenance of values) are allowed in
 * every mapping and are checked to be text.
 */
#include "params.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "ynum.h"

typedef struct {
    yt_error *err;
    int failed;
    const char *stack[16];
    int depth;
    tg_registry *reg;
    tg_params *p;
} B;

static void path_of(const B *b, const char *key, char *out, size_t n)
{
    out[0] = 0;
    size_t len = 0;
    for (int i = 0; i < b->depth; i++)
        len += (size_t)snprintf(out + len, len < n ? n - len : 0, "%s%s", i ? "." : "", b->stack[i]);
    if (key) snprintf(out + (len < n ? len : n), len < n ? n - len : 0, "%s%s", b->depth ? "." : "", key);
}

static void bfail(B *b, const ynode *at, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void bfail(B *b, const ynode *at, const char *key, const char *fmt, ...)
{
    if (b->failed) return;
    b->failed = 1;
    char path[256], msg[600];
    path_of(b, key, path, sizeof path);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (at && at->line > 0) yt_fail(b->err, "%s:%d: %s: %s", at->file, at->line, path, msg);
    else yt_fail(b->err, "%s: %s: %s", at ? at->file : "?", path, msg);
}

static void push(B *b, const char *k) { if (b->depth < 16) b->stack[b->depth++] = k; }
static void pop(B *b) { if (b->depth > 0) b->depth--; }

static const char *kind_name(const ynode *n)
{
    return n->kind == YT_MAP ? "a mapping" : n->kind == YT_SEQ ? "a list" : "a single value";
}

/* Every key of map must be in the space-separated list `allowed` (or be `source`). */
static void allow(B *b, const ynode *map, const char *allowed)
{
    if (!map || map->kind != YT_MAP || b->failed) return;
    for (size_t i = 0; i < map->n; i++) {
        const char *k = map->keys[i];
        if (!strcmp(k, "source")) {
            const ynode *s = map->items[i];
            int ok = s->kind == YT_SCALAR;
            if (s->kind == YT_MAP) {
                ok = 1;
                for (size_t j = 0; j < s->n; j++)
                    if (s->items[j]->kind != YT_SCALAR || yt_index(map, s->keys[j]) < 0) ok = 0;
            }
            if (!ok)
                bfail(b, s, k, "a source is text, or a mapping from this block's keys to text");
            continue;
        }
        size_t kl = strlen(k);
        int found = 0;
        for (const char *a = allowed; *a;) {
            const char *e = strchr(a, ' ');
            size_t al = e ? (size_t)(e - a) : strlen(a);
            if (al == kl && !strncmp(a, k, kl)) { found = 1; break; }
            a += al;
            while (*a == ' ') a++;
        }
        if (!found) {
            ynode at = *map->items[i];
            at.line = map->key_lines[i];
            bfail(b, &at, k, "unknown key (allowed here: %s)", allowed);
            return;
        }
    }
}

static const ynode *child(B *b, const ynode *map, const char *key, yt_kind kind, int required)
{
    if (b->failed) return NULL;
    const ynode *n = yt_get(map, key);
    if (!n || (yt_is_null(n) && kind != YT_SCALAR)) {
        if (required) bfail(b, map, key, "missing (required)");
        return NULL;
    }
    if (n->kind != kind) {
        bfail(b, n, key, "expected %s, found %s",
              kind == YT_MAP ? "a mapping" : kind == YT_SEQ ? "a list" : "a single value",
              kind_name(n));
        return NULL;
    }
    return n;
}

static const ynode *bmap(B *b, const ynode *map, const char *key, const char *allowed, int required)
{
    const ynode *n = child(b, map, key, YT_MAP, required);
    if (n) {
        push(b, key);
        allow(b, n, allowed);
        pop(b);
    }
    return n;
}

/* A number as both readers read it (include/ynum.h); why gets the reason it is not one. */
static int parse_double_why(const ynode *n, double *out, char *why, size_t wn)
{
    if (why) why[0] = 0;
    if (n->kind != YT_SCALAR) return -1;
    if (n->quoted) {
        if (why && yn_number(n->text, out, NULL, 0) == 0)
            snprintf(why, wn, "it is written as text (quoted or !!str): write it without quotes");
        return -1;
    }
    if (yn_number(n->text, out, why, wn)) return -1;
    if (fabs(*out) > TG_MAX_MAGNITUDE) {
        if (why) snprintf(why, wn, "out of range: every number is at most %g in magnitude", TG_MAX_MAGNITUDE);
        return -1;
    }
    return 0;
}

static int parse_double(const ynode *n, double *out) { return parse_double_why(n, out, NULL, 0); }

enum { R_ANY = 0, R_POS = 1, R_NONNEG = 2, R_UNIT = 3, R_OPEN_UNIT = 4 };

static int check_range(B *b, const ynode *n, const char *key, double v, int range)
{
    const char *need = NULL;
    switch (range) {
    case R_POS: if (!(v > 0)) need = "> 0"; break;
    case R_NONNEG: if (!(v >= 0)) need = ">= 0"; break;
    case R_UNIT: if (!(v >= 0 && v <= 1)) need = "between 0 and 1"; break;
    case R_OPEN_UNIT: if (!(v >= 0 && v < 1)) need = ">= 0 and < 1"; break;
    default: break;
    }
    if (need) {
        bfail(b, n, key, "%s is out of range (allowed: %s)", n->text, need);
        return -1;
    }
    return 0;
}

/* v must lie in [lo, hi] (unit for the message); the node at map[key] is blamed. */
static void bound(B *b, const ynode *map, const char *key, double v, double lo, double hi, const char *unit)
{
    if (b->failed || (v >= lo && v <= hi)) return;
    const ynode *n = yt_get(map, key);
    bfail(b, n ? n : map, key, "%s is out of range (allowed: %g to %g%s%s)", n && n->kind == YT_SCALAR ? n->text : "the value",
          lo, hi, unit[0] ? " " : "", unit);
}

/* Both entries of a [x, y] list at map[key] within [-hi, hi]. */
static void bound2(B *b, const ynode *map, const char *key, const double v[2], double hi, const char *unit)
{
    if (b->failed) return;
    for (int i = 0; i < 2; i++)
        if (!(fabs(v[i]) <= hi)) {
            const ynode *n = yt_get(map, key);
            bfail(b, n ? n : map, key, "%g is out of range (allowed: each of the two within -%g to %g %s)", v[i], hi,
                  hi, unit);
            return;
        }
}

static double num_node(B *b, const ynode *n, const char *key, int range)
{
    double v = 0;
    char why[300];
    if (b->failed) return 0;
    if (parse_double_why(n, &v, why, sizeof why)) {
        bfail(b, n, key, "expected a number, found %s%s%s%s%s%s", n->kind == YT_SCALAR ? "'" : "",
              n->kind == YT_SCALAR ? n->text : kind_name(n), n->kind == YT_SCALAR ? "'" : "", why[0] ? " (" : "",
              why, why[0] ? ")" : "");
        return 0;
    }
    check_range(b, n, key, v, range);
    return v;
}

static void reg(B *b, const char *key, double *ptr, int rows, int cols, int stride, unsigned group)
{
    if (!b->reg || b->failed) return;
    if (b->reg->n >= TG_MAX_REG) return;
    tg_reg_entry *e = &b->reg->e[b->reg->n++];
    path_of(b, key, e->path, sizeof e->path);
    e->ptr = ptr;
    e->rows = rows;
    e->cols = cols;
    e->stride = stride;
    e->group = (int)group;
}

static double bnum(B *b, const ynode *map, const char *key, int range, double *dst, unsigned group)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    if (yt_is_null(n)) { bfail(b, n, key, "expected a number, found null"); return 0; }
    double v = num_node(b, n, key, range);
    if (dst) {
        *dst = v;
        reg(b, key, dst, 1, 1, 1, group);
    }
    return v;
}

static int bint(B *b, const ynode *map, const char *key, int lo, int hi)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return lo;
    double v;
    char why[300];
    if (parse_double_why(n, &v, why, sizeof why) || v != floor(v)) {
        bfail(b, n, key, "expected a whole number, found '%s'%s%s%s", n->text, why[0] ? " (" : "", why,
              why[0] ? ")" : "");
        return lo;
    }
    if (v < lo || v > hi) {
        bfail(b, n, key, "%s is out of range (allowed: %d to %d)", n->text, lo, hi);
        return lo;
    }
    return (int)v;
}

static int bbool(B *b, const ynode *map, const char *key)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    const char *t = n->text;
    int v;
    if (!n->quoted && yn_bool(t, &v) == 0) return v;
    bfail(b, n, key, "expected true or false, found '%s'", t);
    return 0;
}

/* choices: "a|b|c"; returns the index */
static int benum(B *b, const ynode *map, const char *key, const char *choices)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    int idx = 0;
    size_t tl = strlen(n->text);
    for (const char *c = choices; *c; idx++) {
        const char *e = strchr(c, '|');
        size_t cl = e ? (size_t)(e - c) : strlen(c);
        if (cl == tl && !strncmp(c, n->text, cl)) return idx;
        c += cl;
        if (*c == '|') c++;
    }
    bfail(b, n, key, "'%s' is not one of: %s", n->text, choices);
    return 0;
}

static void bname(B *b, const ynode *map, const char *key, char *dst)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return;
    if (strlen(n->text) >= TG_NAME) { bfail(b, n, key, "name longer than %d characters", TG_NAME - 1); return; }
    snprintf(dst, TG_NAME, "%s", n->text);
}

int params_segment(const tg_params *p, const char *name)
{
    for (int i = 0; i < p->nseg; i++) if (!strcmp(p->seg[i].name, name)) return i;
    return -1;
}
int params_joint(const tg_params *p, const char *name)
{
    for (int i = 0; i < p->njoint; i++) if (!strcmp(p->joint[i].name, name)) return i;
    return -1;
}
int params_neuron(const tg_params *p, const char *name)
{
    for (int i = 0; i < p->nneuron; i++) if (!strcmp(p->neuron[i], name)) return i;
    return -1;
}
static int params_contact(const tg_params *p, const char *name)
{
    for (int i = 0; i < p->ncontact; i++) if (!strcmp(p->contact[i].name, name)) return i;
    return -1;
}

static void list_names(char *out, size_t n, int count, const char *(*get)(const tg_params *, int),
                       const tg_params *p)
{
    size_t len = 0;
    out[0] = 0;
    for (int i = 0; i < count && len < n; i++)
        len += (size_t)snprintf(out + len, n - len, "%s%s", i ? ", " : "", get(p, i));
}
static const char *seg_name(const tg_params *p, int i) { return p->seg[i].name; }
static const char *joint_name(const tg_params *p, int i) { return p->joint[i].name; }
static const char *neuron_name(const tg_params *p, int i) { return p->neuron[i]; }
static const char *contact_name(const tg_params *p, int i) { return p->contact[i].name; }

typedef enum { REF_SEG, REF_SEG_OR_GROUND, REF_JOINT, REF_NEURON, REF_CONTACT } ref_kind;

static int resolve_ref(B *b, const ynode *n, const char *key, ref_kind kind)
{
    if (b->failed || !n) return -1;
    if (n->kind != YT_SCALAR) { bfail(b, n, key, "expected a name, found %s", kind_name(n)); return -1; }
    const tg_params *p = b->p;
    int i = -1;
    const char *what = "segment";
    char names[1024];
    switch (kind) {
    case REF_SEG_OR_GROUND:
        if (!strcmp(n->text, "ground")) return TG_GROUND;
        /* fall through */
    case REF_SEG:
        i = params_segment(p, n->text);
        list_names(names, sizeof names, p->nseg, seg_name, p);
        break;
    case REF_JOINT:
        what = "joint";
        i = params_joint(p, n->text);
        list_names(names, sizeof names, p->njoint, joint_name, p);
        break;
    case REF_NEURON:
        what = "neuron";
        i = params_neuron(p, n->text);
        list_names(names, sizeof names, p->nneuron, neuron_name, p);
        break;
    case REF_CONTACT:
        what = "contact point";
        i = params_contact(p, n->text);
        list_names(names, sizeof names, p->ncontact, contact_name, p);
        break;
    }
    if (i < 0)
        bfail(b, n, key, "unknown %s '%s' (known: %s%s)", what, n->text,
              kind == REF_SEG_OR_GROUND ? "ground, " : "", names);
    return i;
}

static int bref(B *b, const ynode *map, const char *key, ref_kind kind)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    return n ? resolve_ref(b, n, key, kind) : -1;
}

/* A point on a segment: top | bottom | com | fraction from the top. */
static double point_frac(B *b, const ynode *map, const char *key, int seg)
{
    const ynode *n = child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    if (!strcmp(n->text, "top")) return 0;
    if (!strcmp(n->text, "bottom")) return 1;
    if (!strcmp(n->text, "com")) return seg >= 0 ? b->p->seg[seg].com : 0.5;
    double v;
    if (parse_double(n, &v) || v < 0 || v > 1) {
        bfail(b, n, key, "'%s' is not a point (allowed: top, bottom, com, or a fraction 0..1 from the top)",
              n->text);
        return 0;
    }
    return v;
}

static void bpoint(B *b, const ynode *map, const char *seg_key, const char *at_key, tg_point *pt)
{
    pt->seg = bref(b, map, seg_key, REF_SEG);
    pt->frac = point_frac(b, map, at_key, pt->seg);
}

static void bvec2(B *b, const ynode *map, const char *key, double out[2])
{
    const ynode *n = child(b, map, key, YT_SEQ, 1);
    if (!n) return;
    if (n->n != 2) { bfail(b, n, key, "expected a list of 2 numbers [x, y], found %zu", n->n); return; }
    push(b, key);
    for (int i = 0; i < 2; i++) out[i] = num_node(b, n->items[i], i ? "1" : "0", R_ANY);
    pop(b);
}

/* A list of exactly count numbers, or one number for all. */
static void blist(B *b, const ynode *map, const char *key, int count, double *dst, int range,
                  unsigned group)
{
    const ynode *n = yt_get(map, key);
    if (b->failed) return;
    if (!n) { bfail(b, map, key, "missing (required)"); return; }
    if (n->kind == YT_SCALAR) {
        double v = num_node(b, n, key, range);
        for (int i = 0; i < count; i++) dst[i] = v;
    } else if (n->kind == YT_SEQ) {
        if ((int)n->n != count) {
            bfail(b, n, key, "expected a list of %d numbers (one per neuron), found %zu", count, n->n);
            return;
        }
        push(b, key);
        char idx[24];
        for (int i = 0; i < count; i++) {
            snprintf(idx, sizeof idx, "%d", i);
            dst[i] = num_node(b, n->items[i], idx, range);
        }
        pop(b);
    } else {
        bfail(b, n, key, "expected a number or a list of numbers, found a mapping");
        return;
    }
    reg(b, key, dst, 1, count, count, group);
}

/* A matrix of the neurons: a dense list of N rows of N numbers, or {entries: [[to, from, w]]}
 * with neuron names or 1-based indices. Entry (i, j) is the weight from neuron j to neuron i. */
static void bmatrix(B *b, const ynode *n, const char *key, double m[TG_MAX_NEURON][TG_MAX_NEURON])
{
    int N = b->p->nneuron;
    for (int i = 0; i < TG_MAX_NEURON; i++)
        for (int j = 0; j < TG_MAX_NEURON; j++) m[i][j] = 0;
    if (b->failed) return;
    push(b, key);
    if (n->kind == YT_SEQ) {
        if ((int)n->n != N) {
            pop(b);
            bfail(b, n, key, "a matrix of the wrong size: %zu rows, expected %d (one per neuron)", n->n, N);
            return;
        }
        char idx[24];
        for (int i = 0; i < N && !b->failed; i++) {
            const ynode *row = n->items[i];
            snprintf(idx, sizeof idx, "%d", i);
            if (row->kind != YT_SEQ || (int)row->n != N) {
                bfail(b, row, idx, "a matrix of the wrong size: row %d has %zu entries, expected %d", i,
                      row->kind == YT_SEQ ? row->n : 1, N);
                break;
            }
            push(b, idx);
            char jdx[24];
            for (int j = 0; j < N; j++) {
                snprintf(jdx, sizeof jdx, "%d", j);
                m[i][j] = num_node(b, row->items[j], jdx, R_ANY);
            }
            pop(b);
        }
    } else if (n->kind == YT_MAP) {
        allow(b, n, "entries");
        const ynode *e = child(b, n, "entries", YT_SEQ, 1);
        push(b, "entries");
        char idx[24];
        for (size_t k = 0; e && k < e->n && !b->failed; k++) {
            const ynode *t = e->items[k];
            snprintf(idx, sizeof idx, "%zu", k);
            if (t->kind != YT_SEQ || t->n != 3) {
                bfail(b, t, idx, "an entry is [to, from, weight]");
                break;
            }
            int ij[2];
            for (int q = 0; q < 2; q++) {
                const ynode *x = t->items[q];
                double v = 0;
                if (x->kind == YT_SCALAR && !parse_double(x, &v)) {
                    if (v != floor(v)) { bfail(b, x, idx, "a neuron index is a whole number"); break; }
                    if (v < 1 || v > N) { bfail(b, x, idx, "neuron index %s out of range 1..%d", x->text, N); break; }
                    ij[q] = (int)v - 1;
                } else {
                    ij[q] = resolve_ref(b, x, idx, REF_NEURON);
                }
            }
            if (b->failed) break;
            if (m[ij[0]][ij[1]] != 0) {
                bfail(b, t, idx, "entry [%s, %s] is given twice", b->p->neuron[ij[0]], b->p->neuron[ij[1]]);
                break;
            }
            m[ij[0]][ij[1]] = num_node(b, t->items[2], idx, R_ANY);
        }
        pop(b);
    } else {
        bfail(b, n, NULL, "expected a matrix: a list of rows or {entries: [[to, from, weight], ...]}");
    }
    pop(b);
    reg(b, key, &m[0][0], N, N, TG_MAX_NEURON, TG_GROUP_WEIGHTS);
}

static void bgate(B *b, const ynode *map, const char *key, tg_gate *g)
{
    g->kind = GATE_ALWAYS;
    const ynode *n = yt_get(map, key);
    if (!n || b->failed) return; /* an absent gate is "always" */
    if (n->kind == YT_SCALAR) {
        if (strcmp(n->text, "always"))
            bfail(b, n, key, "'%s' is not a gate (allowed: always, {contact: right|left}, "
                  "{no_contact: right|left}, {states: [1..6]})", n->text);
        return;
    }
    if (n->kind != YT_MAP) { bfail(b, n, key, "a gate is always or a mapping"); return; }
    push(b, key);
    allow(b, n, "contact no_contact states");
    if (yt_get(n, "contact")) {
        g->kind = GATE_CONTACT;
        g->foot = benum(b, n, "contact", "right|left");
    } else if (yt_get(n, "no_contact")) {
        g->kind = GATE_NO_CONTACT;
        g->foot = benum(b, n, "no_contact", "right|left");
    } else if (yt_get(n, "states")) {
        g->kind = GATE_STATE;
        const ynode *s = child(b, n, "states", YT_SEQ, 1);
        g->states = 0;
        for (size_t i = 0; s && i < s->n; i++) {
            double v = num_node(b, s->items[i], "states", R_ANY);
            if (v != floor(v) || v < 1 || v > TG_NSTATE) {
                bfail(b, s->items[i], "states", "global states are numbered 1 to 6");
                break;
            }
            g->states |= 1u << ((int)v - 1);
        }
    } else {
        bfail(b, n, NULL, "a gate mapping needs contact, no_contact or states");
    }
    pop(b);
}

/* ---- blocks ----------------------------------------------------------------------------- */

static void bind_world(B *b, const ynode *root, tg_params *p)
{
    const ynode *w = bmap(b, root, "world", "g slope gravity ground", 1);
    if (!w) return;
    push(b, "world");
    bnum(b, w, "g", R_NONNEG, &p->g, 0);
    bound(b, w, "g", p->g, 0, TG_MAX_G, "m/s^2");
    bnum(b, w, "slope", R_ANY, &p->slope, 0);
    if (!b->failed && fabs(p->slope) >= M_PI / 2) bfail(b, yt_get(w, "slope"), "slope", "a slope is between -pi/2 and pi/2 (radians)");
    p->grav_mode = (tg_grav_mode)benum(b, w, "gravity", "world|per_body");
    const ynode *g = bmap(b, w, "ground", "model k b mu", 1);
    push(b, "ground");
    p->ground = (tg_ground_model)benum(b, g, "model", "ode_contact|spring");
    bnum(b, g, "k", R_POS, &p->ground_k, 0);
    bnum(b, g, "b", R_NONNEG, &p->ground_b, 0);
    bnum(b, g, "mu", R_NONNEG, &p->ground_mu, 0);
    pop(b);
    pop(b);
}

static void bind_numerics(B *b, const ynode *root, tg_params *p)
{
    const ynode *n = bmap(b, root, "numerics",
                          "dt stepper fixed_joints planar quickstep_iterations cpg_integrator cpg_substeps cpg_shadow cvode v_update "
                          "angular_velocity_filter", 1);
    if (!n) return;
    push(b, "numerics");
    bnum(b, n, "dt", R_POS, &p->dt, 0);
    if (!b->failed && p->dt > 0.05) bfail(b, yt_get(n, "dt"), "dt", "%g s is out of range (allowed: > 0 and <= 0.05)", p->dt);
    p->stepper = (tg_stepper)benum(b, n, "stepper", "world_step|quick_step");
    p->fixed_joints = (tg_fixed_mode)benum(b, n, "fixed_joints", "merge|joint");
    p->planar = (tg_planar_mode)benum(b, n, "planar", "ball_projection|hinge_plane2d");
    p->quick_iterations = bint(b, n, "quickstep_iterations", 1, 10000);
    p->cpg_integrator = (tg_cpg_integrator)benum(b, n, "cpg_integrator", "euler|cvode");
    p->cpg_substeps = bint(b, n, "cpg_substeps", 1, 100000);
    p->cpg_shadow = benum(b, n, "cpg_shadow", "off|cvode");
    const ynode *c = bmap(b, n, "cvode", "rtol atol linear_solver", 1);
    push(b, "cvode");
    bnum(b, c, "rtol", R_POS, &p->cvode_rtol, 0);
    bnum(b, c, "atol", R_POS, &p->cvode_atol, 0);
    p->cvode_diagonal = benum(b, c, "linear_solver", "dense|diagonal");
    pop(b);
    p->v_update = (tg_vupd)benum(b, n, "v_update", "tau_prime|tau");
    const ynode *f = bmap(b, n, "angular_velocity_filter", "mode alpha", 1);
    push(b, "angular_velocity_filter");
    p->filter = (tg_filter)benum(b, f, "mode", "off|bodies|sensed");
    bnum(b, f, "alpha", R_OPEN_UNIT, &p->filter_alpha, 0);
    pop(b);
    pop(b);
}

static void bind_segments(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "segments", YT_MAP, 1);
    if (!s) return;
    push(b, "segments");
    if (s->n == 0 || s->n > TG_MAX_SEG) bfail(b, s, NULL, "between 1 and %d segments are allowed, found %zu", TG_MAX_SEG, s->n);
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        const char *name = s->keys[i];
        if (!strcmp(name, "source")) continue;
        const ynode *m = bmap(b, s, name, "mass length radius com inertia fall_contact", 1);
        if (!m) break;
        tg_segment *sg = &p->seg[p->nseg];
        if (strlen(name) >= TG_NAME || !strcmp(name, "ground")) { bfail(b, m, name, "not a usable segment name"); break; }
        snprintf(sg->name, TG_NAME, "%s", name);
        push(b, name);
        bnum(b, m, "mass", R_POS, &sg->mass, 0);
        bound(b, m, "mass", sg->mass, TG_MIN_MASS, TG_MAX_MASS, "kg");
        bnum(b, m, "length", R_NONNEG, &sg->length, 0);
        bound(b, m, "length", sg->length, 0, TG_MAX_SIZE, "m");
        bnum(b, m, "radius", R_POS, &sg->radius, 0);
        bound(b, m, "radius", sg->radius, TG_MIN_SIZE, TG_MAX_SIZE, "m");
        bnum(b, m, "com", R_UNIT, &sg->com, 0);
        const ynode *in = child(b, m, "inertia", YT_SCALAR, 1);
        if (in && !strcmp(in->text, "cylinder"))
            sg->inertia = sg->mass * (3 * sg->radius * sg->radius + sg->length * sg->length) / 12.0;
        else if (in && !strcmp(in->text, "rod"))
            sg->inertia = sg->mass * sg->length * sg->length / 12.0;
        else if (in) {
            double v;
            if (parse_double(in, &v) || v <= 0)
                bfail(b, in, "inertia", "'%s' is not an inertia (allowed: a number > 0 in kg m^2, "
                      "cylinder = m(3r^2+L^2)/12, rod = mL^2/12)", in->text);
            sg->inertia = v;
            reg(b, "inertia", &sg->inertia, 1, 1, 1, 0);
        }
        /* ODE needs a positive-definite inertia: refuse what it would abort on */
        if (in && !b->failed && !(sg->inertia >= TG_MIN_INERTIA && sg->inertia <= TG_MAX_INERTIA))
            bfail(b, in, "inertia", "%s gives %g kg m^2 with mass %g kg, length %g m, radius %g m (allowed: %g to %g "
                  "kg m^2; rod = mL^2/12 needs a length > 0)", in->text, sg->inertia, sg->mass, sg->length,
                  sg->radius, TG_MIN_INERTIA, TG_MAX_INERTIA);
        sg->fall_contact = bbool(b, m, "fall_contact");
        pop(b);
        p->nseg++;
    }
    pop(b);
}

static void bind_joints(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "joints", YT_MAP, 1);
    if (!s) return;
    push(b, "joints");
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        const char *name = s->keys[i];
        if (!strcmp(name, "source")) continue;
        if (p->njoint >= TG_MAX_JOINT) { bfail(b, s, name, "at most %d joints", TG_MAX_JOINT); break; }
        const ynode *m = bmap(b, s, name, "type body1 at1 body2 at2 reaction limit", 1);
        if (!m) break;
        tg_joint *j = &p->joint[p->njoint];
        if (strlen(name) >= TG_NAME) { bfail(b, m, name, "name too long"); break; }
        snprintf(j->name, TG_NAME, "%s", name);
        push(b, name);
        j->type = (tg_jtype)benum(b, m, "type", "hinge|fixed|torque");
        ref_kind rk = j->type == TG_TORQUE ? REF_SEG_OR_GROUND : REF_SEG;
        j->body1 = bref(b, m, "body1", rk);
        j->body2 = bref(b, m, "body2", rk);
        if (!b->failed && j->body1 == j->body2) bfail(b, m, "body2", "a joint joins two different bodies");
        if (j->type != TG_TORQUE) {
            j->p1.seg = j->body1;
            j->p1.frac = point_frac(b, m, "at1", j->body1);
            j->p2.seg = j->body2;
            j->p2.frac = point_frac(b, m, "at2", j->body2);
        } else if (yt_get(m, "at1") || yt_get(m, "at2")) {
            bfail(b, m, "at1", "a torque joint has no anchor points (remove at1/at2)");
        }
        j->reaction = bbool(b, m, "reaction");
        const ynode *l = bmap(b, m, "limit", "lower upper k b damping spring", 0);
        j->limit.enabled = l != NULL;
        if (l) {
            push(b, "limit");
            const ynode *lo = child(b, l, "lower", YT_SCALAR, 1), *hi = child(b, l, "upper", YT_SCALAR, 1);
            j->limit.has_lower = lo && !yt_is_null(lo);
            j->limit.has_upper = hi && !yt_is_null(hi);
            if (j->limit.has_lower) { j->limit.lower = num_node(b, lo, "lower", R_ANY); reg(b, "lower", &j->limit.lower, 1, 1, 1, 0); }
            if (j->limit.has_upper) { j->limit.upper = num_node(b, hi, "upper", R_ANY); reg(b, "upper", &j->limit.upper, 1, 1, 1, 0); }
            if (!b->failed && j->limit.has_lower && j->limit.has_upper && j->limit.lower > j->limit.upper)
                bfail(b, lo, "lower", "lower limit %g is above the upper limit %g", j->limit.lower, j->limit.upper);
            bnum(b, l, "k", R_NONNEG, &j->limit.k, 0);
            bnum(b, l, "b", R_NONNEG, &j->limit.b, 0);
            j->limit.damping_proportional = benum(b, l, "damping", "constant|proportional");
            j->limit.spring_step = benum(b, l, "spring", "linear|step");
            pop(b);
        }
        pop(b);
        p->njoint++;
    }
    pop(b);
}

static void bind_contacts(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "contacts", YT_MAP, 1);
    if (!s) return;
    push(b, "contacts");
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        const char *name = s->keys[i];
        if (!strcmp(name, "source")) continue;
        if (p->ncontact >= TG_MAX_CONTACT) { bfail(b, s, name, "at most %d contact points", TG_MAX_CONTACT); break; }
        const ynode *m = bmap(b, s, name, "segment at radius foot", 1);
        if (!m) break;
        tg_contact *c = &p->contact[p->ncontact];
        snprintf(c->name, TG_NAME, "%.*s", TG_NAME - 1, name);
        push(b, name);
        bpoint(b, m, "segment", "at", &c->at);
        bnum(b, m, "radius", R_POS, &c->radius, 0);
        bound(b, m, "radius", c->radius, TG_MIN_SIZE, TG_MAX_SIZE, "m");
        c->foot = benum(b, m, "foot", "right|left");
        pop(b);
        p->ncontact++;
    }
    pop(b);
    const ynode *f = bmap(b, root, "feet", "right left", 1);
    push(b, "feet");
    static const char *side[2] = { "right", "left" };
    for (int k = 0; k < 2 && f; k++) {
        const ynode *m = bmap(b, f, side[k], "segment at", 1);
        push(b, side[k]);
        if (m) bpoint(b, m, "segment", "at", &p->foot_ref[k]);
        pop(b);
        int has = 0;
        for (int c = 0; c < p->ncontact; c++) has |= p->contact[c].foot == k;
        if (!b->failed && !has) bfail(b, f, side[k], "this foot has no contact point in contacts");
    }
    pop(b);
}

static void bind_neurons(B *b, const ynode *root, tg_params *p)
{
    const ynode *n = bmap(b, root, "neurons", "names tau tau_prime beta u0 w0 wk initial feedback_scale", 1);
    if (!n) return;
    push(b, "neurons");
    const ynode *names = child(b, n, "names", YT_SEQ, 1);
    if (names) {
        if (names->n == 0 || names->n > TG_MAX_NEURON)
            bfail(b, names, "names", "between 1 and %d neurons, found %zu", TG_MAX_NEURON, names->n);
        for (size_t i = 0; i < names->n && !b->failed; i++) {
            const ynode *x = names->items[i];
            if (x->kind != YT_SCALAR || strlen(x->text) >= TG_NAME) { bfail(b, x, "names", "a neuron name is a short word"); break; }
            snprintf(p->neuron[i], TG_NAME, "%s", x->text);
            for (size_t j = 0; j < i; j++)
                if (!strcmp(p->neuron[j], x->text)) bfail(b, x, "names", "neuron '%s' is named twice", x->text);
            p->nneuron++;
        }
    }
    int N = p->nneuron;
    blist(b, n, "tau", N, p->tau, R_POS, TG_GROUP_TIME);
    blist(b, n, "tau_prime", N, p->tau_prime, R_POS, TG_GROUP_TIME);
    bnum(b, n, "beta", R_NONNEG, &p->beta, 0);
    bnum(b, n, "u0", R_ANY, &p->u0, 0);
    bound(b, n, "u0", p->u0, -TG_MAX_U0, TG_MAX_U0, "");
    bnum(b, n, "feedback_scale", R_NONNEG, &p->feedback_scale, TG_GROUP_FEEDBACK);
    const ynode *w0 = yt_get(n, "w0");
    if (!w0 && !b->failed) bfail(b, n, "w0", "missing (required)");
    else if (w0) bmatrix(b, w0, "w0", p->w0);
    const ynode *wk = bmap(b, n, "wk", "sg1 sg2 sg3 sg4 sg5 sg6", 1);
    push(b, "wk");
    static const char *sg[TG_NSTATE] = { "sg1", "sg2", "sg3", "sg4", "sg5", "sg6" };
    for (int k = 0; k < TG_NSTATE; k++) {
        const ynode *m = wk ? yt_get(wk, sg[k]) : NULL;
        if (m) bmatrix(b, m, sg[k], p->wk[k]);
        else memset(p->wk[k], 0, sizeof p->wk[k]);
    }
    pop(b);
    const ynode *ini = bmap(b, n, "initial", "u v", 1);
    push(b, "initial");
    if (ini) {
        blist(b, ini, "u", N, p->u_init, R_ANY, 0);
        blist(b, ini, "v", N, p->v_init, R_ANY, 0);
    }
    pop(b);
    pop(b);
}

static void bind_feature(B *b, const ynode *m, tg_feature *f)
{
    f->kind = (tg_feat_kind)benum(b, m, "feature", "angle|angular_velocity|joint_angle|joint_velocity|phi|dphi|const");
    f->seg = f->joint = -1;
    f->ref = 0;
    int wants_seg = f->kind == FEAT_ANGLE || f->kind == FEAT_ANGVEL;
    int wants_joint = f->kind == FEAT_JOINT_ANGLE || f->kind == FEAT_JOINT_VEL;
    int wants_ref = f->kind == FEAT_ANGLE || f->kind == FEAT_JOINT_ANGLE || f->kind == FEAT_PHI;
    if (wants_seg) f->seg = bref(b, m, "segment", REF_SEG);
    else if (yt_get(m, "segment")) bfail(b, m, "segment", "this feature takes no segment");
    if (wants_joint) f->joint = bref(b, m, "joint", REF_JOINT);
    else if (yt_get(m, "joint")) bfail(b, m, "joint", "this feature takes no joint");
    if (wants_ref) bnum(b, m, "ref", R_ANY, &f->ref, 0);
    else if (yt_get(m, "ref")) bfail(b, m, "ref", "this feature takes no reference (only angle, joint_angle and phi do)");
}

static void bind_feedback(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "feedback", YT_SEQ, 1);
    if (!s) return;
    push(b, "feedback");
    char idx[24];
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%zu", i);
        if (p->nfeed >= TG_MAX_FEED) { bfail(b, s, idx, "at most %d feedback rows", TG_MAX_FEED); break; }
        const ynode *m = s->items[i];
        if (m->kind != YT_MAP) { bfail(b, m, idx, "a feedback row is a mapping"); break; }
        push(b, idx);
        allow(b, m, "neuron gain feature segment joint ref gate");
        tg_feed *fd = &p->feed[p->nfeed];
        fd->neuron = bref(b, m, "neuron", REF_NEURON);
        bnum(b, m, "gain", R_ANY, &fd->gain, 0);
        bind_feature(b, m, &fd->feat);
        bgate(b, m, "gate", &fd->gate);
        pop(b);
        p->nfeed++;
    }
    pop(b);
}

static void bind_muscles(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "muscles", YT_MAP, 1);
    if (!s) return;
    push(b, "muscles");
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        const char *name = s->keys[i];
        if (!strcmp(name, "source")) continue;
        if (p->nmuscle >= TG_MAX_MUSCLE) { bfail(b, s, name, "at most %d muscles", TG_MAX_MUSCLE); break; }
        const ynode *m = bmap(b, s, name, "joints terms", 1);
        if (!m) break;
        tg_muscle *mu = &p->muscle[p->nmuscle];
        snprintf(mu->name, TG_NAME, "%.*s", TG_NAME - 1, name);
        push(b, name);
        const ynode *js = child(b, m, "joints", YT_MAP, 1);
        push(b, "joints");
        for (size_t k = 0; js && k < js->n && !b->failed; k++) {
            if (!strcmp(js->keys[k], "source")) continue;
            if (mu->njoint >= TG_MAX_MJOINT) { bfail(b, js, js->keys[k], "a muscle crosses at most %d joints", TG_MAX_MJOINT); break; }
            ynode key = *js->items[k];
            key.text = js->keys[k];
            key.kind = YT_SCALAR;
            mu->joint[mu->njoint] = resolve_ref(b, &key, js->keys[k], REF_JOINT);
            mu->sign[mu->njoint] = num_node(b, js->items[k], js->keys[k], R_ANY);
            mu->njoint++;
        }
        pop(b);
        if (!b->failed && mu->njoint == 0) bfail(b, m, "joints", "a muscle acts on at least one joint");
        const ynode *ts = child(b, m, "terms", YT_SEQ, 1);
        push(b, "terms");
        char idx[24];
        for (size_t k = 0; ts && k < ts->n && !b->failed; k++) {
            snprintf(idx, sizeof idx, "%zu", k);
            if (mu->nterm >= TG_MAX_TERM) { bfail(b, ts, idx, "at most %d terms", TG_MAX_TERM); break; }
            const ynode *t = ts->items[k];
            if (t->kind != YT_MAP) { bfail(b, t, idx, "a term is a mapping"); break; }
            push(b, idx);
            allow(b, t, "neuron neurons gain gain_per_state gate");
            tg_term *tm = &mu->term[mu->nterm];
            tm->n2 = -1;
            if (yt_get(t, "neuron")) tm->n1 = bref(b, t, "neuron", REF_NEURON);
            else {
                const ynode *ns = child(b, t, "neurons", YT_SEQ, 1);
                if (ns && ns->n != 2) bfail(b, ns, "neurons", "a product term names exactly 2 neurons");
                else if (ns) {
                    tm->n1 = resolve_ref(b, ns->items[0], "neurons", REF_NEURON);
                    tm->n2 = resolve_ref(b, ns->items[1], "neurons", REF_NEURON);
                }
            }
            if (yt_get(t, "gain_per_state")) {
                if (yt_get(t, "gain")) bfail(b, t, "gain", "give gain or gain_per_state, not both");
                tm->per_state = 1;
                const ynode *g = child(b, t, "gain_per_state", YT_SEQ, 1);
                if (g && g->n != TG_NSTATE) bfail(b, g, "gain_per_state", "expected 6 gains (one per global state), found %zu", g->n);
                for (int q = 0; g && q < TG_NSTATE && !b->failed; q++) tm->gain[q] = num_node(b, g->items[q], "gain_per_state", R_ANY);
                reg(b, "gain_per_state", tm->gain, 1, TG_NSTATE, TG_NSTATE, TG_GROUP_RHYTHMIC);
            } else {
                tm->per_state = 0;
                bnum(b, t, "gain", R_ANY, &tm->gain[0], TG_GROUP_RHYTHMIC);
            }
            bgate(b, t, "gate", &tm->gate);
            pop(b);
            mu->nterm++;
        }
        pop(b);
        pop(b);
        p->nmuscle++;
    }
    pop(b);
}

/* Which side of joint j segment seg hangs on: +1 body1, -1 body2, 0 neither (through the
 * hinge and fixed joints other than j). */
static int joint_side(const tg_params *p, int j, int seg)
{
    const tg_joint *jt = &p->joint[j];
    if (seg == jt->body1) return 1;
    if (seg == jt->body2) return -1;
    int seen[TG_MAX_SEG] = { 0 }, stack[TG_MAX_SEG], n = 0;
    stack[n++] = seg;
    seen[seg] = 1;
    while (n > 0) {
        int s = stack[--n];
        for (int k = 0; k < p->njoint; k++) {
            const tg_joint *o = &p->joint[k];
            if (k == j || o->type == TG_TORQUE) continue;
            int other = o->body1 == s ? o->body2 : o->body2 == s ? o->body1 : -1;
            if (other < 0 || seen[other]) continue;
            if (other == jt->body1) return 1;
            if (other == jt->body2) return -1;
            seen[other] = 1;
            stack[n++] = other;
        }
    }
    return 0;
}

static void bind_impedance(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = child(b, root, "impedance", YT_SEQ, 1);
    if (!s) return;
    push(b, "impedance");
    char idx[24];
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%zu", i);
        if (p->nimp >= TG_MAX_IMP) { bfail(b, s, idx, "at most %d impedance rows", TG_MAX_IMP); break; }
        const ynode *m = s->items[i];
        if (m->kind != YT_MAP) { bfail(b, m, idx, "an impedance row is a mapping"); break; }
        push(b, idx);
        allow(b, m, "joint k b set angle segment damping gate");
        tg_impedance *im = &p->imp[p->nimp];
        im->joint = bref(b, m, "joint", REF_JOINT);
        bnum(b, m, "k", R_ANY, &im->k, TG_GROUP_IMPEDANCE);
        bnum(b, m, "b", R_ANY, &im->b, TG_GROUP_IMPEDANCE);
        bnum(b, m, "set", R_ANY, &im->set, 0);
        im->angle = (tg_imp_angle)benum(b, m, "angle", "joint|segment");
        im->seg = -1;
        im->side = 1;
        if (im->angle == IMP_SEGMENT) {
            im->seg = bref(b, m, "segment", REF_SEG);
            if (!b->failed && im->joint >= 0 && im->seg >= 0) {
                int side = joint_side(p, im->joint, im->seg);
                if (!side) bfail(b, m, "segment", "segment '%s' is on neither side of joint '%s'",
                                 p->seg[im->seg].name, p->joint[im->joint].name);
                im->side = side;
            }
        } else if (yt_get(m, "segment")) bfail(b, m, "segment", "only angle: segment takes a segment");
        im->damping_abs_dev = benum(b, m, "damping", "constant|abs_deviation");
        bgate(b, m, "gate", &im->gate);
        pop(b);
        p->nimp++;
    }
    pop(b);
}

static void bind_global(B *b, const ynode *root, tg_params *p)
{
    const ynode *g = bmap(b, root, "global_angle", "rate rate_filter_tau sensed per_state_from per_state", 1);
    push(b, "global_angle");
    if (g) {
        p->dphi_kind = (tg_dphi_kind)benum(b, g, "rate", "cog_velocity|difference");
        bnum(b, g, "rate_filter_tau", R_NONNEG, &p->dphi_filter_tau, 0);
        p->phi_source = (tg_phi_source)benum(b, g, "sensed", "measured|per_state");
        bnum(b, g, "per_state_from", R_NONNEG, &p->per_state_from, 0);
        const ynode *ps = bmap(b, g, "per_state", "phi dphi", 1);
        push(b, "per_state");
        if (ps) {
            const ynode *a = child(b, ps, "phi", YT_SEQ, 1), *d = child(b, ps, "dphi", YT_SEQ, 1);
            if (a && a->n != TG_NSTATE) bfail(b, a, "phi", "expected 6 values (one per global state), found %zu", a->n);
            if (d && d->n != TG_NSTATE) bfail(b, d, "dphi", "expected 6 values (one per global state), found %zu", d->n);
            for (int k = 0; k < TG_NSTATE && !b->failed; k++) {
                p->phi_const[k] = num_node(b, a->items[k], "phi", R_ANY);
                p->dphi_const[k] = num_node(b, d->items[k], "dphi", R_ANY);
            }
            reg(b, "phi", p->phi_const, 1, TG_NSTATE, TG_NSTATE, 0);
            reg(b, "dphi", p->dphi_const, 1, TG_NSTATE, TG_NSTATE, 0);
        }
        pop(b);
    }
    pop(b);
    const ynode *s = bmap(b, root, "global_states", "definition phi_threshold", 1);
    push(b, "global_states");
    if (s) {
        p->states_def = (tg_states_def)benum(b, s, "definition", "eq4.3|eq4.4");
        bnum(b, s, "phi_threshold", R_ANY, &p->phi_threshold, 0);
    }
    pop(b);
}

static void bind_corrections(B *b, const ynode *root, tg_params *p)
{
    const ynode *c = bmap(b, root, "corrections", "forces stance_hold", 1);
    if (!c) return;
    push(b, "corrections");
    const ynode *fs = child(b, c, "forces", YT_SEQ, 1);
    push(b, "forces");
    char idx[24];
    for (size_t i = 0; fs && i < fs->n && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%zu", i);
        if (p->nforce >= TG_MAX_FORCE) { bfail(b, fs, idx, "at most %d correcting forces", TG_MAX_FORCE); break; }
        const ynode *m = fs->items[i];
        if (m->kind != YT_MAP) { bfail(b, m, idx, "a correcting force is a mapping"); break; }
        push(b, idx);
        allow(b, m, "segment at force start duration");
        tg_force *f = &p->force[p->nforce];
        tg_point pt;
        bpoint(b, m, "segment", "at", &pt);
        f->seg = pt.seg;
        f->frac = pt.frac;
        bvec2(b, m, "force", f->f);
        reg(b, "force", f->f, 1, 2, 2, 0);
        bnum(b, m, "start", R_NONNEG, &f->start, 0);
        bnum(b, m, "duration", R_NONNEG, &f->duration, 0);
        pop(b);
        p->nforce++;
    }
    pop(b);
    const ynode *h = bmap(b, c, "stance_hold", "enabled force until at", 1);
    push(b, "stance_hold");
    if (h) {
        p->hold_enabled = bbool(b, h, "enabled");
        bvec2(b, h, "force", p->hold_force);
        reg(b, "force", p->hold_force, 1, 2, 2, 0);
        bnum(b, h, "until", R_NONNEG, &p->hold_until, 0);
        const ynode *at = bmap(b, h, "at", "right left", 1);
        push(b, "at");
        if (at) {
            p->hold_contact[0] = bref(b, at, "right", REF_CONTACT);
            p->hold_contact[1] = bref(b, at, "left", REF_CONTACT);
            for (int k = 0; k < 2 && !b->failed; k++)
                if (p->contact[p->hold_contact[k]].foot != k)
                    bfail(b, at, k ? "left" : "right", "the hold acts at a contact point of that foot");
        }
        pop(b);
    }
    pop(b);
    pop(b);
}

static void bind_initial(B *b, const ynode *root, tg_params *p)
{
    const ynode *in = bmap(b, root, "initial", "root angles angular_velocities", 1);
    if (!in) return;
    push(b, "initial");
    const ynode *r = bmap(b, in, "root", "segment at position velocity", 1);
    push(b, "root");
    if (r) {
        bpoint(b, r, "segment", "at", &p->root);
        bvec2(b, r, "position", p->root_pos);
        bound2(b, r, "position", p->root_pos, TG_MAX_POSITION, "m");
        bvec2(b, r, "velocity", p->root_vel);
        bound2(b, r, "velocity", p->root_vel, TG_MAX_VELOCITY, "m/s");
    }
    p->plane_root = p->root.seg;
    pop(b);
    static const char *keys[2] = { "angles", "angular_velocities" };
    for (int q = 0; q < 2; q++) {
        double *dst = q ? p->angvel0 : p->angle0;
        const ynode *a = child(b, in, keys[q], YT_MAP, 1);
        if (!a) break;
        push(b, keys[q]);
        for (int s = 0; s < p->nseg && !b->failed; s++)
            if (!yt_get(a, p->seg[s].name)) bfail(b, a, p->seg[s].name, "missing: every segment needs one");
        for (size_t k = 0; k < a->n && !b->failed; k++) {
            if (!strcmp(a->keys[k], "source")) continue;
            ynode key = *a->items[k];
            key.text = a->keys[k];
            key.kind = YT_SCALAR;
            int s = resolve_ref(b, &key, a->keys[k], REF_SEG);
            if (s >= 0) bnum(b, a, a->keys[k], R_ANY, &dst[s], 0);
            if (s >= 0 && q) bound(b, a, a->keys[k], dst[s], -TG_MAX_ANGVEL, TG_MAX_ANGVEL, "rad/s");
        }
        pop(b);
    }
    pop(b);
}

static void bind_outcome(B *b, const ynode *root, tg_params *p)
{
    const ynode *o = bmap(b, root, "outcome", "fall explode stop_after_fall measure", 1);
    if (!o) return;
    push(b, "outcome");
    const ynode *f = bmap(b, o, "fall", "height_segment height_fraction tilt_segment tilt_max", 1);
    push(b, "fall");
    if (f) {
        p->fall_height_seg = bref(b, f, "height_segment", REF_SEG);
        bnum(b, f, "height_fraction", R_UNIT, &p->fall_height_fraction, 0);
        p->fall_tilt_seg = bref(b, f, "tilt_segment", REF_SEG);
        bnum(b, f, "tilt_max", R_NONNEG, &p->fall_tilt_max, 0);
    }
    pop(b);
    const ynode *e = bmap(b, o, "explode", "max_velocity max_angular_velocity", 1);
    push(b, "explode");
    if (e) {
        bnum(b, e, "max_velocity", R_POS, &p->explode_v, 0);
        bnum(b, e, "max_angular_velocity", R_POS, &p->explode_w, 0);
    }
    pop(b);
    bnum(b, o, "stop_after_fall", R_NONNEG, &p->stop_after_fall, 0);
    const ynode *m = bmap(b, o, "measure", "settle_time debounce last_cycles min_speed after_settle hold_time", 1);
    push(b, "measure");
    if (m) {
        bnum(b, m, "settle_time", R_NONNEG, &p->settle_time, 0);
        bnum(b, m, "debounce", R_NONNEG, &p->debounce, 0);
        p->last_cycles = bint(b, m, "last_cycles", 1, 1000);
        bnum(b, m, "min_speed", R_NONNEG, &p->min_speed, 0);
        bnum(b, m, "after_settle", R_NONNEG, &p->after_settle, 0);
        bnum(b, m, "hold_time", R_POS, &p->hold_time, 0);
    }
    pop(b);
    pop(b);
}

/* Named groups of the robustness experiments (thesis 4.7). */
static const struct { const char *name; unsigned bit; } GROUPS[] = {
    { "weights", TG_GROUP_WEIGHTS },     { "feedback", TG_GROUP_FEEDBACK },
    { "impedance", TG_GROUP_IMPEDANCE }, { "rhythmic", TG_GROUP_RHYTHMIC },
    { "time_constants", TG_GROUP_TIME },
};

/* "weights, feedback, ...": the group names, for messages, into out. */
static const char *group_names(char *out, size_t size)
{
    out[0] = 0;
    for (size_t g = 0; g < sizeof GROUPS / sizeof GROUPS[0]; g++)
        snprintf(out + strlen(out), size - strlen(out), "%s%s", g ? ", " : "", GROUPS[g].name);
    return out;
}

static void bind_schedule(B *b, const ynode *root, tg_params *p)
{
    const ynode *s = yt_get(root, "schedule");
    if (!s || yt_is_null(s)) return;
    if (s->kind != YT_SEQ) { bfail(b, s, "schedule", "expected a list of changes"); return; }
    push(b, "schedule");
    char idx[24], names[128];
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%zu", i);
        if (p->nsched >= TG_MAX_SCHED) { bfail(b, s, idx, "at most %d scheduled changes", TG_MAX_SCHED); break; }
        const ynode *m = s->items[i];
        if (m->kind != YT_MAP) { bfail(b, m, idx, "a scheduled change is a mapping"); break; }
        push(b, idx);
        tg_sched *c = &p->sched[p->nsched];
        int act = benum(b, m, "action", "set|scale|force|add_mass|slope|gravity");
        static const char *allowed[] = {
            "name at action path group value ramp", "name at action path group factor ramp",
            "name at action segment at_point force duration", "name at action segment mass ramp",
            "name at action value ramp", "name at action value ramp" };
        allow(b, m, allowed[act]);
        c->action = act == 0 || act >= 4 ? SCH_SET : act == 1 ? SCH_SCALE : act == 2 ? SCH_FORCE : SCH_ADD_MASS;
        if (yt_get(m, "name")) bname(b, m, "name", c->name);
        else snprintf(c->name, TG_NAME, "change%zu", i);
        const ynode *at = bmap(b, m, "at", "time x", 1);
        push(b, "at");
        if (at && yt_get(at, "time") && yt_get(at, "x")) bfail(b, at, "time", "give a time or an x, not both");
        else if (at && yt_get(at, "x")) { c->at_x = 1; bnum(b, at, "x", R_ANY, &c->at, 0); }
        else if (at) bnum(b, at, "time", R_NONNEG, &c->at, 0);
        pop(b);
        c->ramp = 0;
        if (yt_get(m, "ramp")) bnum(b, m, "ramp", R_NONNEG, &c->ramp, 0);
        if (act == 4) snprintf(c->path, sizeof c->path, "world.slope");
        if (act == 5) snprintf(c->path, sizeof c->path, "world.g");
        if (act <= 1) {
            const ynode *gp = yt_get(m, "group"), *pp = yt_get(m, "path");
            if (!!gp == !!pp) bfail(b, m, "path", "give a path or a group (one of: %s)", group_names(names, sizeof names));
            else if (pp) {
                if (pp->kind != YT_SCALAR || strlen(pp->text) >= sizeof c->path) bfail(b, pp, "path", "a dotted parameter path");
                else snprintf(c->path, sizeof c->path, "%s", pp->text);
            } else {
                int found = 0;
                for (size_t g = 0; g < sizeof GROUPS / sizeof GROUPS[0]; g++)
                    if (gp->kind == YT_SCALAR && !strcmp(gp->text, GROUPS[g].name)) { c->group = GROUPS[g].bit; found = 1; }
                if (!found) bfail(b, gp, "group", "'%s' is not a group (allowed: %s)", gp->text, group_names(names, sizeof names));
            }
        }
        if (c->action == SCH_SET) bnum(b, m, "value", act == 5 ? R_NONNEG : R_ANY, &c->value, 0);
        if (act == 5) bound(b, m, "value", c->value, 0, TG_MAX_G, "m/s^2");
        if (c->action == SCH_SCALE) bnum(b, m, "factor", R_NONNEG, &c->value, 0);
        if (c->action == SCH_FORCE || c->action == SCH_ADD_MASS) {
            c->point.seg = bref(b, m, "segment", REF_SEG);
            c->point.frac = c->point.seg >= 0 ? p->seg[c->point.seg].com : 0.5;
        }
        if (c->action == SCH_FORCE) {
            if (yt_get(m, "at_point")) c->point.frac = point_frac(b, m, "at_point", c->point.seg);
            bvec2(b, m, "force", c->force);
            bnum(b, m, "duration", R_POS, &c->duration, 0);
        }
        if (c->action == SCH_ADD_MASS) bnum(b, m, "mass", R_ANY, &c->value, 0);
        pop(b);
        p->nsched++;
    }
    /* A body's mass must stay positive (ODE aborts otherwise) through every ramp of every
     * change, in whatever order they fire: its mass plus all removals on it, plus all additions. */
    for (int i = 0; i < p->nsched && !b->failed; i++) {
        const tg_sched *c = &p->sched[i];
        if (c->action != SCH_ADD_MASS || c->point.seg < 0) continue;
        const tg_segment *sg = &p->seg[c->point.seg];
        double lo = sg->mass, hi = sg->mass;
        for (int k = 0; k < p->nsched; k++)
            if (p->sched[k].action == SCH_ADD_MASS && p->sched[k].point.seg == c->point.seg) {
                if (p->sched[k].value < 0) lo += p->sched[k].value;
                else hi += p->sched[k].value;
            }
        if (lo < TG_MIN_MASS || hi > TG_MAX_MASS) {
            snprintf(idx, sizeof idx, "%d", i);
            push(b, idx);
            bfail(b, yt_get(s->items[i], "mass"), "mass", "%s on %s (%g kg) would make its mass %g kg in the course of "
                  "the schedule (allowed: a mass stays within %g to %g kg at every scheduled change)",
                  yt_get(s->items[i], "mass")->text, sg->name, sg->mass, lo < TG_MIN_MASS ? lo : hi, TG_MIN_MASS,
                  TG_MAX_MASS);
            pop(b);
        }
    }
    pop(b);
}

static void bind_run(B *b, const ynode *root, tg_params *p)
{
    const ynode *r = bmap(b, root, "run", "duration trace_every", 1);
    if (!r) return;
    push(b, "run");
    bnum(b, r, "duration", R_POS, &p->duration, 0);
    bnum(b, r, "trace_every", R_POS, &p->trace_every, 0);
    /* the step loop counts whole steps: at least one, at most TG_MAX_STEPS; a trace row at most
     * every step and at least once in the run */
    if (!b->failed && p->dt > 0) {
        double steps = p->duration / p->dt;
        if (!(steps >= 1 - 1e-9 && steps <= TG_MAX_STEPS))
            bfail(b, yt_get(r, "duration"), "duration", "%g s at numerics.dt = %g s is %.3g steps (allowed: from one step "
                  "to %g steps; run.duration / numerics.dt)", p->duration, p->dt, steps, TG_MAX_STEPS);
        else if (!(p->trace_every >= p->dt * (1 - 1e-9) && p->trace_every <= p->duration * (1 + 1e-9)))
            bfail(b, yt_get(r, "trace_every"), "trace_every", "%g s is out of range (allowed: from numerics.dt = %g s to "
                  "run.duration = %g s)", p->trace_every, p->dt, p->duration);
    }
    pop(b);
}

int params_bind(const ynode *root, tg_params *p, tg_registry *reg, yt_error *err)
{
    memset(p, 0, sizeof *p);
    if (reg) reg->n = 0;
    B b = { .err = err, .reg = reg, .p = p };
    if (root->kind != YT_MAP) {
        bfail(&b, root, NULL, "a parameter file is a mapping of blocks");
        return -1;
    }
    allow(&b, root, "model world numerics segments joints contacts feet neurons feedback muscles "
                    "impedance global_angle global_states corrections initial outcome run schedule");
    const ynode *m = bmap(&b, root, "model", "name description", 1);
    push(&b, "model");
    if (m) bname(&b, m, "name", p->model_name);
    pop(&b);
    bind_world(&b, root, p);
    bind_numerics(&b, root, p);
    bind_segments(&b, root, p);
    bind_joints(&b, root, p);
    bind_contacts(&b, root, p);
    bind_neurons(&b, root, p);
    bind_feedback(&b, root, p);
    bind_muscles(&b, root, p);
    bind_impedance(&b, root, p);
    bind_global(&b, root, p);
    bind_corrections(&b, root, p);
    bind_initial(&b, root, p);
    bind_outcome(&b, root, p);
    bind_schedule(&b, root, p);
    bind_run(&b, root, p);
    return b.failed ? -1 : 0;
}
