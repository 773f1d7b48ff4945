/* pbind.h: the table-driven binder behind params.c (pbind.c).
 *
 * A block of the parameter files is a table of fields (pb_field), in the order they are read.
 * pb_walk() reads a mapping by its table: for each field the value at its key, checked (type,
 * range, allowed values) and stored at base + off, base being the struct the table describes
 * (tg_params for a block, one tg_segment for a segment's mapping, ...). Every number read goes
 * into the registry (path -> address) with the robustness groups whose paths cover it (groups.h).
 *
 * The first error stops the binding. It names the file and line, the parameter path (the keys
 * pushed so far, then the field's key), what was found and what is allowed.
 */
#ifndef TAGA_PBIND_H
#define TAGA_PBIND_H

#include <stddef.h>

#include "params.h"
#include "ytree.h"

typedef struct {
    yt_error *err;
    int failed;
    const char *stack[16]; /* the path to the mapping being read */
    int depth;
    tg_registry *reg;      /* may be NULL */
    const tg_groups *groups; /* the robustness groups (may be NULL: none) */
    tg_params *p;          /* the names read so far (segments, joints, neurons, contact points) */
} pb_ctx;

/* Ranges of a number. */
enum { R_ANY, R_POS, R_NONNEG, R_UNIT /* 0..1 */, R_OPEN_UNIT /* >= 0 and < 1 */ };
/* Kinds of names a value may be: the index of the entry of that name. */
typedef enum { REF_SEG, REF_SEG_OR_GROUND, REF_JOINT, REF_NEURON, REF_CONTACT } ref_kind;

typedef enum {
    K_NUM,    /* double: range; with unit also lo..hi (unit for the message) */
    K_INT,    /* int: a whole number lo..hi */
    K_BOOL,   /* int */
    K_ENUM,   /* int: the index of the value among opts, "a|b|c" */
    K_NAME,   /* char[TG_NAME] */
    K_REF,    /* int: the index of the name, of the ref_kind in range */
    K_POINT,  /* keys segment and at: the segment's index (int) at off, the fraction (double) at off2 */
    K_VEC2,   /* double[2], [x, y]: with hi > 0 each within -hi..hi; F_REG: registered */
    K_LIST,   /* double[nneuron]: one number per neuron, or one for all: range */
    K_MATRIX, /* double[TG_MAX_NEURON][TG_MAX_NEURON], dense or {entries}; F_OPT: may be absent (zero) */
    K_GATE,   /* tg_gate: always, {contact|no_contact: right|left} or {states: [...]}; absent: always */
    K_MAP,    /* the mapping at key by the table sub (same base), its keys opts; F_OPT: may be absent,
               * then off gets whether it is there (int) */
    K_NAMED,  /* a mapping of named entries, each read by sub: entry i at off + i * size (its name
               * first), the count (int) at off2; at most cap "<noun>"; msg: refused names (at least
               * TG_NAME long; F_NOGROUND: also "ground"), without msg long names are cut;
               * F_COUNT: between 1 and cap entries */
    K_ROWS,   /* a list of mappings, each read by sub, stored as K_NAMED; msg: an entry that is no
               * mapping; opts: the keys of an entry (NULL: the table checks them) */
    K_HOOK,   /* hook(ctx, mapping, field, base): what no table says */
} pb_kind;
enum { F_OPT = 1, F_REG = 2, F_COUNT = 4, F_NOGROUND = 8 };

typedef struct pb_field pb_field;
typedef void pb_hook(pb_ctx *b, const ynode *m, const pb_field *f, char *base);
struct pb_field {
    const char *key;
    pb_kind kind;
    size_t off, off2;
    int range, flags;
    double lo, hi;
    const char *unit, *opts;
    const pb_field *sub;
    size_t size;
    int cap;
    const char *noun, *msg;
    pb_hook *hook;
};
/* A table ends with { 0 }. */

/* Read the mapping m by table f into base. */
void pb_walk(pb_ctx *b, const ynode *m, const pb_field *f, char *base);
/* The entries of the list s by the K_ROWS (or K_HOOK) field f (after its own checks). */
void pb_rows(pb_ctx *b, const ynode *s, const pb_field *f, char *base);

/* The pieces, for the hooks. A missing required key, a wrong type or a bad value is an error;
 * after an error every call does nothing and returns 0 (a name: -1). */
void pb_fail(pb_ctx *b, const ynode *at, const char *key, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
void pb_push(pb_ctx *b, const char *key);
void pb_pop(pb_ctx *b);
int pb_word_index(const char *list, const char *w); /* words split by spaces, commas or bars; -1 */
void pb_allow(pb_ctx *b, const ynode *map, const char *allowed);
const ynode *pb_child(pb_ctx *b, const ynode *map, const char *key, yt_kind kind, int required);
const ynode *pb_map(pb_ctx *b, const ynode *map, const char *key, const char *allowed, int required);
int pb_parse_double(const ynode *n, double *out);
double pb_num_node(pb_ctx *b, const ynode *n, const char *key, int range);
void pb_bound(pb_ctx *b, const ynode *map, const char *key, double v, double lo, double hi, const char *unit);
void pb_reg(pb_ctx *b, const char *key, double *ptr, int rows, int cols, int stride);
double pb_num(pb_ctx *b, const ynode *map, const char *key, int range, double *dst);
int pb_int(pb_ctx *b, const ynode *map, const char *key, int lo, int hi);
int pb_bool(pb_ctx *b, const ynode *map, const char *key);
int pb_enum(pb_ctx *b, const ynode *map, const char *key, const char *choices);
void pb_name(pb_ctx *b, const ynode *map, const char *key, char *dst);
int pb_lookup(const tg_params *p, ref_kind k, const char *name);
int pb_resolve_ref(pb_ctx *b, const ynode *n, const char *key, ref_kind kind);
int pb_ref(pb_ctx *b, const ynode *map, const char *key, ref_kind kind);
int pb_key_ref(pb_ctx *b, const ynode *map, size_t k, ref_kind kind); /* the name is map's k-th key */
double pb_point_frac(pb_ctx *b, const ynode *map, const char *key, int seg);
void pb_vec2(pb_ctx *b, const ynode *map, const char *key, double out[2], double hi, const char *unit);

#endif
