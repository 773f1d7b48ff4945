/* paramsdoc.c: `taga params-reference`, the parameter-file reference from the reader's tables.
 *
 * It walks the tables of c/params.c (params_table()) as pb_walk() reads a file: a block's keys
 * are the allowed keys of its mapping (a field's opts), each described by the field of that key
 * (its kind, allowed values, range and unit). A key the mapping allows that no table
 * field reads is read by a hook, code that the tables do not describe: it is listed as such.
 * Nothing here is typed by hand but the words for the kinds and ranges, so the reference
 * follows the reader when a table changes.
 */
#include "paramsdoc.h"

#include <stdio.h>
#include <string.h>

#include "groups.h"
#include "params.h"


static const char *range_text(int range)
{
    switch (range) {
    case R_POS: return "> 0";
    case R_NONNEG: return ">= 0";
    case R_UNIT: return "0 to 1";
    case R_OPEN_UNIT: return ">= 0 and < 1";
    default: return "";
    }
}

static const char *ref_text(int ref)
{
    switch (ref) {
    case REF_SEG: return "the name of a segment";
    case REF_SEG_OR_GROUND: return "the name of a segment, or ground";
    case REF_JOINT: return "the name of a joint";
    case REF_NEURON: return "the name of a neuron";
    case REF_CONTACT: return "the name of a contact point";
    default: return "a name";
    }
}

/* The field of table t that reads key (not a hook), or NULL; *hook: a hook at that key, or NULL. */
static const pb_field *field_of(const pb_field *t, const char *key, const pb_field **hook)
{
    const pb_field *found = NULL;
    *hook = NULL;
    for (; t && t->key; t++) {
        if (strcmp(t->key, key)) continue;
        if (t->kind == K_HOOK) { if (!*hook) *hook = t; }
        else if (!found) found = t;
    }
    return found;
}

/* "a|b|c" as `a`, `b`, `c` */
static void choices(FILE *out, const char *opts)
{
    const char *s = opts;
    while (*s) {
        size_t l = strcspn(s, "|");
        fprintf(out, "%s`%.*s`", s == opts ? "" : ", ", (int)l, s);
        s += l;
        if (*s == '|') s++;
    }
}

/* A number's bounds: the range of its kind, and lo..hi where the table gives a unit. */
static void bounds(FILE *out, const pb_field *f)
{
    const char *r = range_text(f->range);
    int shown = 0;
    if (f->unit) {
        fprintf(out, "%g to %g", f->lo, f->hi);
        shown = 1;
    } else if (r[0]) {
        fprintf(out, "%s", r);
        shown = 1;
    }
    if (!shown) fprintf(out, "any");
}

/* One table row: | path | kind | allowed | unit |; f NULL: a key only code reads (hook, if
 * any, the hook at its key, whose table entry may still give a count or bounds). */
static void row(FILE *out, const char *path, const pb_field *f, const pb_field *hook, int table_hooks)
{
    int hooked = hook != NULL;
    fprintf(out, "| `%s` | ", path);
    if (!f) {
        fprintf(out, "%s | ", hook || table_hooks ? "read by code (c/params.c)" : "allowed; no table reads it");
        if (hook && hook->cap) fprintf(out, "a list of at most %d %s", hook->cap, hook->noun);
        else if (hook && hook->unit) fprintf(out, "%g to %g", hook->lo, hook->hi);
        fprintf(out, " | %s |\n", hook && hook->unit ? hook->unit : "");
        return;
    }
    switch (f->kind) {
    case K_NUM:
        fprintf(out, "number | ");
        bounds(out, f);
        break;
    case K_INT: fprintf(out, "whole number | %g to %g", f->lo, f->hi); break;
    case K_BOOL: fprintf(out, "boolean | `true`, `false`"); break;
    case K_ENUM:
        fprintf(out, "choice | ");
        choices(out, f->opts);
        break;
    case K_NAME: fprintf(out, "name | fewer than %d characters", TG_NAME); break;
    case K_REF: fprintf(out, "name | %s", ref_text(f->range)); break;
    case K_VEC2:
        fprintf(out, "[x, y] | ");
        if (f->hi > 0) fprintf(out, "each -%g to %g", f->hi, f->hi);
        else fprintf(out, "any");
        break;
    case K_LIST:
        fprintf(out, "one number per neuron, or one for all | ");
        bounds(out, f);
        break;
    case K_MATRIX:
        fprintf(out, "neurons x neurons matrix%s | dense rows, or `{entries: [[to, from, weight], ...]}`",
                f->flags & F_OPT ? " (optional: zero)" : "");
        break;
    case K_GATE:
        fprintf(out, "gate (absent: always) | `always`, `{contact: right\\|left}`, `{no_contact: right\\|left}`, "
                "`{states: [...]}`");
        break;
    default: fprintf(out, "? | "); break;
    }
    fprintf(out, "%s | %s |\n", hooked ? "; further checks in code" : "", f->unit && f->unit[0] ? f->unit : "");
}

static void block(FILE *out, const char *path, const char *opts, const pb_field *t);

/* The key of a mapping whose field is f (or none), at path. */
static void key(FILE *out, const char *path, const pb_field *f, const pb_field *hook, int table_hooks)
{
    char sub[256];
    if (!f) { row(out, path, NULL, hook, table_hooks); return; }
    switch (f->kind) {
    case K_MAP:
        fprintf(out, "| `%s` | mapping%s | | |\n", path, f->flags & F_OPT ? " (optional)" : "");
        block(out, path, f->opts, f->sub);
        break;
    case K_NAMED:
    case K_ROWS:
        if (f->kind == K_NAMED) {
            fprintf(out, "| `%s` | mapping of named entries | at most %d %s | |\n", path, f->cap, f->noun);
            snprintf(sub, sizeof sub, "%s.NAME", path);
        } else {
            fprintf(out, "| `%s` | list of entries | at most %d %s | |\n", path, f->cap, f->noun);
            snprintf(sub, sizeof sub, "%s.N", path);
        }
        if (f->opts) block(out, sub, f->opts, f->sub);
        else fprintf(out, "| `%s` | read by code (c/params.c), not by a table | | |\n", sub);
        break;
    case K_POINT:
        fprintf(out, "| `%s` | name | %s | |\n", path, ref_text(REF_SEG));
        break;
    default: row(out, path, f, hook, table_hooks); break;
    }
}

/* Every key of a mapping: its allowed keys (opts, space-separated), each by its field of t. */
static void block(FILE *out, const char *path, const char *opts, const pb_field *t)
{
    char word[64], sub[256];
    int table_hooks = 0;
    for (const pb_field *h = t; h && h->key; h++) table_hooks |= h->kind == K_HOOK;
    const char *s = opts;
    while (s && *s) {
        size_t l = strcspn(s, " ");
        if (l > 0 && l < sizeof word) {
            snprintf(word, sizeof word, "%.*s", (int)l, s);
            snprintf(sub, sizeof sub, "%s%s%s", path, path[0] ? "." : "", word);
            const pb_field *hook = NULL, *ph = NULL;
            const pb_field *f = field_of(t, word, &hook);
            /* K_POINT reads `segment` and `at`: `at` has no field of its own */
            if (!f && !strcmp(word, "at")) {
                const pb_field *p = field_of(t, "segment", &ph);
                if (p && p->kind == K_POINT) {
                    fprintf(out, "| `%s` | point | `top`, `bottom`, `com`, or a fraction 0 to 1 from the top | |\n", sub);
                    s += l;
                    s += strspn(s, " ");
                    continue;
                }
            }
            key(out, sub, f, hook, table_hooks);
        }
        s += l;
        s += strspn(s, " ");
    }
}

int paramsdoc_write(FILE *out)
{
    fprintf(out,
            "# Parameter files: every key\n"
            "\n"
            "Generated by `build/taga params-reference` from the tables the reader binds a file with\n"
            "(`c/params.c`); do not edit: `make params-doc` writes this file and `make lint` checks that it\n"
            "is the binary's output. `c/README.md`, \"Parameter files\", says how files are layered and\n"
            "what a number may be written as; the models in `params/models/` show every block in use.\n"
            "\n"
            "A path's `NAME` is an entry's name (a segment, a joint, ...), `N` a row's index from 0. Every\n"
            "mapping may also hold `source` (text, or a mapping from its keys to text). Every number is at\n"
            "most %g in magnitude. The unit is given where the table holds one (the keys with a bound);\n"
            "the tables hold no unit for the others. A key \"read by code\" is checked by a hook of\n"
            "`c/params.c` that the tables do not describe; a key \"no table reads\" is allowed text. The\n"
            "robustness groups a scheduled `scale` or `set` with `group:` changes are not the tables':\n"
            "`params/groups.yaml` says which paths each one covers.\n"
            "\n"
            "| path | kind | allowed | unit |\n"
            "|---|---|---|---|\n",
            TG_MAX_MAGNITUDE);
    for (const pb_field *f = params_table(); f->key; f++) {
        const pb_field *hook = NULL;
        const pb_field *g = field_of(params_table(), f->key, &hook);
        if (g ? g != f : hook != f) continue; /* a key read twice is listed once */
        key(out, f->key, g, hook, 1);
    }
    /* not the tables': what load_groups reads from a file's own `groups:` block (groups.c) */
    fprintf(out,
            "| `groups` | mapping of named entries | a resolved file's copy of the groups its changes name, read in "
            "place of `params/groups.yaml` (`c/README.md`, \"Schedule\") | |\n"
            "| `groups.NAME.paths` | list | 1 to %d parameter paths, `*` for any one name or index, each fewer than "
            "%d characters | |\n"
            "| `groups.NAME.meaning` | text | one line, fewer than %d characters | |\n"
            "| `groups.NAME.section` | text | optional | |\n"
            "| `groups.NAME.reference` | mapping | optional: `thesis`, `taga`, `taga1`, each [low, high] | |\n",
            TG_MAX_GROUP_PATHS, TG_GROUP_PATH, TG_GROUP_MEANING);
    return ferror(out) || fflush(out) ? -1 : 0;
}
