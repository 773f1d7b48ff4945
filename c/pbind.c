/* pbind.c: the table-driven binder (include/pbind.h): one reader for each kind of value, with its
 * checks and messages, and pb_walk(), which reads a mapping by its table. */
#include "pbind.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "groups.h"
#include "ynum.h"

static void path_of(const pb_ctx *b, const char *key, char *out, size_t n)
{
    out[0] = 0;
    size_t len = 0;
    for (int i = 0; i < b->depth; i++)
        len += (size_t)snprintf(out + len, len < n ? n - len : 0, "%s%s", i ? "." : "", b->stack[i]);
    if (key) snprintf(out + (len < n ? len : n), len < n ? n - len : 0, "%s%s", b->depth ? "." : "", key);
}

void pb_fail(pb_ctx *b, const ynode *at, const char *key, const char *fmt, ...)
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

void pb_push(pb_ctx *b, const char *k) { if (b->depth < 16) b->stack[b->depth++] = k; }
void pb_pop(pb_ctx *b) { if (b->depth > 0) b->depth--; }

static const char *kind_name(const ynode *n)
{
    return n->kind == YT_MAP ? "a mapping" : n->kind == YT_SEQ ? "a list" : "a single value";
}

/* The index of w among the words of list (separated by spaces, commas or bars), or -1. */
int pb_word_index(const char *list, const char *w)
{
    size_t wl = strlen(w);
    for (int i = 0; *list; i++) {
        size_t l = strcspn(list, " ,|");
        if (l == wl && !strncmp(list, w, wl)) return i;
        list += l;
        list += strspn(list, " ,|");
    }
    return -1;
}

/* Every key of map must be in the space-separated list `allowed` (or be `source`). */
void pb_allow(pb_ctx *b, const ynode *map, const char *allowed)
{
    for (size_t i = 0; i < map->n && !b->failed; i++) {
        const char *k = map->keys[i];
        const ynode *s = map->items[i];
        if (!strcmp(k, "source")) {
            int ok = s->kind == YT_SCALAR || s->kind == YT_MAP;
            for (size_t j = 0; s->kind == YT_MAP && j < s->n; j++)
                if (s->items[j]->kind != YT_SCALAR || yt_index(map, s->keys[j]) < 0) ok = 0;
            if (!ok) pb_fail(b, s, k, "a source is text, or a mapping from this block's keys to text");
        } else if (pb_word_index(allowed, k) < 0) {
            ynode at = *s;
            at.line = map->key_lines[i];
            pb_fail(b, &at, k, "unknown key (allowed here: %s)", allowed);
        }
    }
}

const ynode *pb_child(pb_ctx *b, const ynode *map, const char *key, yt_kind kind, int required)
{
    if (b->failed) return NULL;
    const ynode *n = yt_get(map, key);
    if (!n || (yt_is_null(n) && kind != YT_SCALAR)) {
        if (required) pb_fail(b, map, key, "missing (required)");
        return NULL;
    }
    if (n->kind != kind) {
        pb_fail(b, n, key, "expected %s, found %s",
                kind == YT_MAP ? "a mapping" : kind == YT_SEQ ? "a list" : "a single value", kind_name(n));
        return NULL;
    }
    return n;
}

const ynode *pb_map(pb_ctx *b, const ynode *map, const char *key, const char *allowed, int required)
{
    const ynode *n = pb_child(b, map, key, YT_MAP, required);
    if (n) {
        pb_push(b, key);
        pb_allow(b, n, allowed);
        pb_pop(b);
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

int pb_parse_double(const ynode *n, double *out) { return parse_double_why(n, out, NULL, 0); }

double pb_num_node(pb_ctx *b, const ynode *n, const char *key, int range)
{
    double v = 0;
    char why[300];
    if (b->failed) return 0;
    if (parse_double_why(n, &v, why, sizeof why)) {
        int s = n->kind == YT_SCALAR;
        pb_fail(b, n, key, "expected a number, found %s%s%s%s%s%s", s ? "'" : "", s ? n->text : kind_name(n),
                s ? "'" : "", why[0] ? " (" : "", why, why[0] ? ")" : "");
        return 0;
    }
    static const char *need[] = { NULL, "> 0", ">= 0", "between 0 and 1", ">= 0 and < 1" };
    int ok = range == R_POS ? v > 0 : range == R_NONNEG ? v >= 0 : range == R_UNIT ? v >= 0 && v <= 1
           : range == R_OPEN_UNIT ? v >= 0 && v < 1 : 1;
    if (!ok) pb_fail(b, n, key, "%s is out of range (allowed: %s)", n->text, need[range]);
    return v;
}

/* v must lie in [lo, hi] (unit for the message); the node at map[key] is blamed. */
void pb_bound(pb_ctx *b, const ynode *map, const char *key, double v, double lo, double hi, const char *unit)
{
    if (b->failed || (v >= lo && v <= hi)) return;
    const ynode *n = yt_get(map, key);
    pb_fail(b, n ? n : map, key, "%s is out of range (allowed: %g to %g%s%s)",
            n && n->kind == YT_SCALAR ? n->text : "the value", lo, hi, unit[0] ? " " : "", unit);
}

void pb_reg(pb_ctx *b, const char *key, double *ptr, int rows, int cols, int stride)
{
    if (!b->reg || b->failed) return;
    if (b->reg->n >= TG_MAX_REG) {
        pb_fail(b, NULL, key, "more than %d numbers in the parameters (TG_MAX_REG)", TG_MAX_REG);
        return;
    }
    tg_reg_entry *e = &b->reg->e[b->reg->n++];
    path_of(b, key, e->path, sizeof e->path);
    e->off = (size_t)((char *)ptr - (char *)b->p);
    e->rows = rows;
    e->cols = cols;
    e->stride = stride;
    e->group = groups_mask(b->groups, e->path);
}

double pb_num(pb_ctx *b, const ynode *map, const char *key, int range, double *dst)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    if (yt_is_null(n)) { pb_fail(b, n, key, "expected a number, found null"); return 0; }
    *dst = pb_num_node(b, n, key, range);
    pb_reg(b, key, dst, 1, 1, 1);
    return *dst;
}

int pb_int(pb_ctx *b, const ynode *map, const char *key, int lo, int hi)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    if (!n) return lo;
    double v = 0;
    char why[300];
    if (parse_double_why(n, &v, why, sizeof why) || v != floor(v))
        pb_fail(b, n, key, "expected a whole number, found '%s'%s%s%s", n->text, why[0] ? " (" : "", why, why[0] ? ")" : "");
    else if (v < lo || v > hi) pb_fail(b, n, key, "%s is out of range (allowed: %d to %d)", n->text, lo, hi);
    return b->failed ? lo : (int)v;
}

int pb_bool(pb_ctx *b, const ynode *map, const char *key)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    int v = 0;
    if (n && (n->quoted || yn_bool(n->text, &v))) pb_fail(b, n, key, "expected true or false, found '%s'", n->text);
    return v;
}

/* choices: "a|b|c"; returns the index */
int pb_enum(pb_ctx *b, const ynode *map, const char *key, const char *choices)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    int i = n ? pb_word_index(choices, n->text) : 0;
    if (i < 0) pb_fail(b, n, key, "'%s' is not one of: %s", n->text, choices);
    return i < 0 ? 0 : i;
}

void pb_name(pb_ctx *b, const ynode *map, const char *key, char *dst)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    if (n && strlen(n->text) >= TG_NAME) pb_fail(b, n, key, "name longer than %d characters", TG_NAME - 1);
    else if (n) snprintf(dst, TG_NAME, "%s", n->text);
}

/* ---- names: where each kind of name is kept in tg_params -------------------------------- */

static const struct { const char *what; size_t first, stride, count; } REFS[] = {
    [REF_SEG] = { "segment", offsetof(tg_params, seg[0].name), sizeof(tg_segment), offsetof(tg_params, nseg) },
    [REF_SEG_OR_GROUND] = { "segment", offsetof(tg_params, seg[0].name), sizeof(tg_segment), offsetof(tg_params, nseg) },
    [REF_JOINT] = { "joint", offsetof(tg_params, joint[0].name), sizeof(tg_joint), offsetof(tg_params, njoint) },
    [REF_NEURON] = { "neuron", offsetof(tg_params, neuron[0]), TG_NAME, offsetof(tg_params, nneuron) },
    [REF_CONTACT] = { "contact point", offsetof(tg_params, contact[0].name), sizeof(tg_contact),
                      offsetof(tg_params, ncontact) },
};
#define REF_NAME(p, k, i) ((const char *)(p) + REFS[k].first + (size_t)(i) * REFS[k].stride)
#define REF_COUNT(p, k) (*(const int *)((const char *)(p) + REFS[k].count))

int pb_lookup(const tg_params *p, ref_kind k, const char *name)
{
    for (int i = 0; i < REF_COUNT(p, k); i++) if (!strcmp(REF_NAME(p, k, i), name)) return i;
    return -1;
}

int pb_resolve_ref(pb_ctx *b, const ynode *n, const char *key, ref_kind kind)
{
    if (b->failed || !n) return -1;
    if (n->kind != YT_SCALAR) { pb_fail(b, n, key, "expected a name, found %s", kind_name(n)); return -1; }
    if (kind == REF_SEG_OR_GROUND && !strcmp(n->text, "ground")) return TG_GROUND;
    int i = pb_lookup(b->p, kind, n->text);
    char names[1024] = "";
    for (int j = 0, len = 0; i < 0 && j < REF_COUNT(b->p, kind) && len < (int)sizeof names; j++)
        len += snprintf(names + len, sizeof names - (size_t)len, "%s%s", j ? ", " : "", REF_NAME(b->p, kind, j));
    if (i < 0)
        pb_fail(b, n, key, "unknown %s '%s' (known: %s%s)", REFS[kind].what, n->text,
                kind == REF_SEG_OR_GROUND ? "ground, " : "", names);
    return i;
}

int pb_ref(pb_ctx *b, const ynode *map, const char *key, ref_kind kind)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    return n ? pb_resolve_ref(b, n, key, kind) : -1;
}

/* The value at map[key] as a name, read from its key (named entries: `trunk: 1.57`). */
int pb_key_ref(pb_ctx *b, const ynode *map, size_t k, ref_kind kind)
{
    ynode key = *map->items[k];
    key.text = map->keys[k];
    key.kind = YT_SCALAR;
    return pb_resolve_ref(b, &key, map->keys[k], kind);
}

/* ---- typed values ----------------------------------------------------------------------- */

/* A point on a segment: top | bottom | com | fraction from the top. */
double pb_point_frac(pb_ctx *b, const ynode *map, const char *key, int seg)
{
    const ynode *n = pb_child(b, map, key, YT_SCALAR, 1);
    if (!n) return 0;
    if (!strcmp(n->text, "top")) return 0;
    if (!strcmp(n->text, "bottom")) return 1;
    if (!strcmp(n->text, "com")) return seg >= 0 ? b->p->seg[seg].com : 0.5;
    double v = 0;
    if (pb_parse_double(n, &v) || v < 0 || v > 1)
        pb_fail(b, n, key, "'%s' is not a point (allowed: top, bottom, com, or a fraction 0..1 from the top)", n->text);
    return b->failed ? 0 : v;
}

/* [x, y]; with hi > 0, each within [-hi, hi] */
void pb_vec2(pb_ctx *b, const ynode *map, const char *key, double out[2], double hi, const char *unit)
{
    const ynode *n = pb_child(b, map, key, YT_SEQ, 1);
    if (!n) return;
    if (n->n != 2) { pb_fail(b, n, key, "expected a list of 2 numbers [x, y], found %zu", n->n); return; }
    pb_push(b, key);
    for (int i = 0; i < 2; i++) out[i] = pb_num_node(b, n->items[i], i ? "1" : "0", R_ANY);
    pb_pop(b);
    for (int i = 0; hi > 0 && i < 2 && !b->failed; i++)
        if (!(fabs(out[i]) <= hi))
            pb_fail(b, n, key, "%g is out of range (allowed: each of the two within -%g to %g %s)", out[i], hi, hi, unit);
}

/* A list of exactly count numbers, or one number for all. */
static void blist(pb_ctx *b, const ynode *map, const char *key, int count, double *dst, int range)
{
    const ynode *n = yt_get(map, key);
    char idx[24];
    if (!n) pb_fail(b, map, key, "missing (required)");
    else if (n->kind == YT_MAP) pb_fail(b, n, key, "expected a number or a list of numbers, found a mapping");
    else if (n->kind == YT_SEQ && (int)n->n != count)
        pb_fail(b, n, key, "expected a list of %d numbers (one per neuron), found %zu", count, n->n);
    else if (n->kind == YT_SCALAR) {
        double v = pb_num_node(b, n, key, range);
        for (int i = 0; i < count; i++) dst[i] = v;
    }
    pb_push(b, key);
    for (int i = 0; n && n->kind == YT_SEQ && i < count && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%d", i);
        dst[i] = pb_num_node(b, n->items[i], idx, range);
    }
    pb_pop(b);
    pb_reg(b, key, dst, 1, count, count);
}

/* A matrix of the neurons: a dense list of N rows of N numbers, or {entries: [[to, from, w]]}
 * with neuron names or 1-based indices. Entry (i, j) is the weight from neuron j to neuron i. */
static void bmatrix(pb_ctx *b, const ynode *n, const char *key, double m[TG_MAX_NEURON][TG_MAX_NEURON])
{
    int N = b->p->nneuron;
    char idx[24], jdx[24];
    memset(m, 0, sizeof(double[TG_MAX_NEURON][TG_MAX_NEURON]));
    if (n->kind == YT_SEQ && (int)n->n != N)
        pb_fail(b, n, key, "a matrix of the wrong size: %zu rows, expected %d (one per neuron)", n->n, N);
    pb_push(b, key);
    for (int i = 0; n->kind == YT_SEQ && i < N && !b->failed; i++) {
        const ynode *row = n->items[i];
        snprintf(idx, sizeof idx, "%d", i);
        if (row->kind != YT_SEQ || (int)row->n != N)
            pb_fail(b, row, idx, "a matrix of the wrong size: row %d has %zu entries, expected %d", i,
                    row->kind == YT_SEQ ? row->n : 1, N);
        pb_push(b, idx);
        for (int j = 0; j < N && !b->failed; j++) {
            snprintf(jdx, sizeof jdx, "%d", j);
            m[i][j] = pb_num_node(b, row->items[j], jdx, R_ANY);
        }
        pb_pop(b);
    }
    if (n->kind == YT_MAP) {
        pb_allow(b, n, "entries");
        const ynode *e = pb_child(b, n, "entries", YT_SEQ, 1);
        pb_push(b, "entries");
        for (size_t k = 0; e && k < e->n && !b->failed; k++) {
            const ynode *t = e->items[k];
            snprintf(idx, sizeof idx, "%zu", k);
            if (t->kind != YT_SEQ || t->n != 3) { pb_fail(b, t, idx, "an entry is [to, from, weight]"); break; }
            int ij[2] = { 0, 0 };
            for (int q = 0; q < 2 && !b->failed; q++) {
                const ynode *x = t->items[q];
                double v = 0;
                if (x->kind != YT_SCALAR || pb_parse_double(x, &v)) ij[q] = pb_resolve_ref(b, x, idx, REF_NEURON);
                else if (v != floor(v)) pb_fail(b, x, idx, "a neuron index is a whole number");
                else if (v < 1 || v > N) pb_fail(b, x, idx, "neuron index %s out of range 1..%d", x->text, N);
                else ij[q] = (int)v - 1;
            }
            if (!b->failed && m[ij[0]][ij[1]] != 0)
                pb_fail(b, t, idx, "entry [%s, %s] is given twice", b->p->neuron[ij[0]], b->p->neuron[ij[1]]);
            if (!b->failed) m[ij[0]][ij[1]] = pb_num_node(b, t->items[2], idx, R_ANY);
        }
        pb_pop(b);
    } else if (n->kind != YT_SEQ) {
        pb_fail(b, n, NULL, "expected a matrix: a list of rows or {entries: [[to, from, weight], ...]}");
    }
    pb_pop(b);
    pb_reg(b, key, &m[0][0], N, N, TG_MAX_NEURON);
}

/* always (or absent) | {contact: right|left} | {no_contact: right|left} | {states: [1..6]} */
static void bgate(pb_ctx *b, const ynode *map, const char *key, tg_gate *g)
{
    g->kind = GATE_ALWAYS;
    const ynode *n = yt_get(map, key);
    if (!n) return;
    if (n->kind == YT_SCALAR) {
        if (strcmp(n->text, "always"))
            pb_fail(b, n, key, "'%s' is not a gate (allowed: always, {contact: right|left}, "
                    "{no_contact: right|left}, {states: [1..6]})", n->text);
        return;
    }
    if (n->kind != YT_MAP) { pb_fail(b, n, key, "a gate is always or a mapping"); return; }
    pb_push(b, key);
    pb_allow(b, n, "contact no_contact states");
    const ynode *s = NULL;
    int c = yt_get(n, "contact") ? 0 : yt_get(n, "no_contact") ? 1 : yt_get(n, "states") ? 2 : -1;
    if (c == 0 || c == 1) {
        g->kind = c ? GATE_NO_CONTACT : GATE_CONTACT;
        g->foot = pb_enum(b, n, c ? "no_contact" : "contact", "right|left");
    } else if (c == 2) {
        g->kind = GATE_STATE;
        g->states = 0;
        s = pb_child(b, n, "states", YT_SEQ, 1);
    } else pb_fail(b, n, NULL, "a gate mapping needs contact, no_contact or states");
    for (size_t i = 0; s && i < s->n && !b->failed; i++) {
        double v = pb_num_node(b, s->items[i], "states", R_ANY);
        if (!b->failed && (v != floor(v) || v < 1 || v > TG_NSTATE))
            pb_fail(b, s->items[i], "states", "global states are numbered 1 to 6");
        else if (!b->failed) g->states |= 1u << ((int)v - 1);
    }
    pb_pop(b);
}

_Static_assert(sizeof(tg_jtype) == sizeof(int) && sizeof(tg_stepper) == sizeof(int), "enums are bound as int");
_Static_assert(offsetof(tg_segment, name) == 0 && offsetof(tg_joint, name) == 0 && offsetof(tg_contact, name) == 0
               && offsetof(tg_muscle, name) == 0, "a named entry starts with its name");

void pb_rows(pb_ctx *b, const ynode *s, const pb_field *f, char *base)
{
    int *count = (int *)(base + f->off2);
    char idx[24];
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        snprintf(idx, sizeof idx, "%zu", i);
        const ynode *m = s->items[i];
        if (*count >= f->cap) { pb_fail(b, s, idx, "at most %d %s", f->cap, f->noun); break; }
        if (m->kind != YT_MAP) { pb_fail(b, m, idx, "%s", f->msg); break; }
        pb_push(b, idx);
        if (f->opts) pb_allow(b, m, f->opts);
        pb_walk(b, m, f->sub, base + f->off + (size_t)*count * f->size);
        pb_pop(b);
        (*count)++;
    }
}

static void named(pb_ctx *b, const ynode *s, const pb_field *f, char *base)
{
    int *count = (int *)(base + f->off2);
    if ((f->flags & F_COUNT) && (s->n == 0 || s->n > (size_t)f->cap))
        pb_fail(b, s, NULL, "between 1 and %d %s are allowed, found %zu", f->cap, f->noun, s->n);
    for (size_t i = 0; i < s->n && !b->failed; i++) {
        const char *name = s->keys[i];
        if (!strcmp(name, "source")) continue;
        if (*count >= f->cap) { pb_fail(b, s, name, "at most %d %s", f->cap, f->noun); break; }
        const ynode *m = pb_map(b, s, name, f->opts, 1);
        if (m && f->msg && (strlen(name) >= TG_NAME || ((f->flags & F_NOGROUND) && !strcmp(name, "ground"))))
            pb_fail(b, m, name, "%s", f->msg);
        if (b->failed) break;
        char *e = base + f->off + (size_t)*count * f->size;
        snprintf(e, TG_NAME, "%.*s", TG_NAME - 1, name);
        pb_push(b, name);
        pb_walk(b, m, f->sub, e);
        pb_pop(b);
        (*count)++;
    }
}

static void field(pb_ctx *b, const ynode *map, const pb_field *f, char *base)
{
    void *dst = base + f->off;
    const ynode *n;
    switch (f->kind) {
    case K_NUM:
        pb_num(b, map, f->key, f->range, dst);
        if (f->unit) pb_bound(b, map, f->key, *(double *)dst, f->lo, f->hi, f->unit);
        break;
    case K_INT: *(int *)dst = pb_int(b, map, f->key, (int)f->lo, (int)f->hi); break;
    case K_BOOL: *(int *)dst = pb_bool(b, map, f->key); break;
    case K_ENUM: *(int *)dst = pb_enum(b, map, f->key, f->opts); break;
    case K_NAME: pb_name(b, map, f->key, dst); break;
    case K_REF: *(int *)dst = pb_ref(b, map, f->key, (ref_kind)f->range); break;
    case K_POINT:
        *(int *)dst = pb_ref(b, map, "segment", REF_SEG);
        *(double *)(base + f->off2) = pb_point_frac(b, map, "at", *(int *)dst);
        break;
    case K_VEC2:
        pb_vec2(b, map, f->key, dst, f->hi, f->unit);
        if (f->flags & F_REG) pb_reg(b, f->key, dst, 1, 2, 2);
        break;
    case K_LIST: blist(b, map, f->key, b->p->nneuron, dst, f->range); break;
    case K_MATRIX:
        if ((n = yt_get(map, f->key))) bmatrix(b, n, f->key, dst);
        else if (!(f->flags & F_OPT)) pb_fail(b, map, f->key, "missing (required)");
        break;
    case K_GATE: bgate(b, map, f->key, dst); break;
    case K_MAP:
        n = pb_map(b, map, f->key, f->opts, !(f->flags & F_OPT));
        if (f->flags & F_OPT) *(int *)dst = n != NULL;
        pb_push(b, f->key);
        if (n) pb_walk(b, n, f->sub, base);
        pb_pop(b);
        break;
    case K_NAMED:
    case K_ROWS:
        if (!(n = pb_child(b, map, f->key, f->kind == K_ROWS ? YT_SEQ : YT_MAP, 1))) break;
        pb_push(b, f->key);
        (f->kind == K_ROWS ? pb_rows : named)(b, n, f, base);
        pb_pop(b);
        break;
    case K_HOOK: f->hook(b, map, f, base); break;
    }
}

void pb_walk(pb_ctx *b, const ynode *map, const pb_field *f, char *base)
{
    for (; f->key && !b->failed; f++) field(b, map, f, base);
}

