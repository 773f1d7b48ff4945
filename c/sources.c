/* sources.c: check that every value in a parameter file carries its source.
 *
 * A mapping may hold `source: TEXT` (for every value inside it, unless a deeper source says
 * otherwise) or `source: {key: TEXT, ...}` (for the named keys). A value is a scalar or a
 * list of numbers; a list of mappings (rows) is entered row by row. Sources start with one
 * of TG_SOURCE_KINDS, e.g. "thesis 3.7.1", "Taga 1991", "anthropometric: Winter (2009)
 * Table 4.1", "choice: ...", "calibrated: params/calibration/... seed 1 generation 40".
 */
#include "sources.h"

#include <string.h>

#include "ytree.h"

const char *const TG_SOURCE_KINDS[] = { "thesis", "Taga 1995", "Taga 1991", "anthropometric", "choice", "calibrated", NULL };

static int known_kind(const char *s)
{
    for (int i = 0; TG_SOURCE_KINDS[i]; i++)
        if (!strncmp(s, TG_SOURCE_KINDS[i], strlen(TG_SOURCE_KINDS[i]))) return 1;
    return 0;
}

static int has_maps(const ynode *n)
{
    for (size_t i = 0; i < n->n; i++)
        if (n->items[i]->kind == YT_MAP) return 1;
    return 0;
}

/* A `source` node itself, used or not: a text of a known kind, or a mapping of keys to such
 * texts (a number, a list or a nested mapping is no source). The count of problems reported. */
static void at(FILE *rep, const char *file, int line)
{
    if (line > 0) fprintf(rep, "%s:%d: ", file, line);
    else fprintf(rep, "%s: ", file);
}

static int check_source(const ynode *src, const char *path, FILE *rep)
{
    int bad = 0;
    const char *where = *path ? "." : "";
    if (src->kind == YT_SCALAR) {
        if (!known_kind(src->text)) {
            at(rep, src->file, src->line);
            fprintf(rep, "%s%ssource: '%s' is not a source of a known kind (a text: thesis, Taga 1995, "
                    "Taga 1991, anthropometric, choice, calibrated)\n", path, where, src->text);
            bad++;
        }
    } else if (src->kind == YT_MAP) {
        for (size_t i = 0; i < src->n; i++) {
            const ynode *c = src->items[i];
            if (c->kind == YT_SCALAR && known_kind(c->text)) continue;
            at(rep, c->file, src->key_lines[i]);
            fprintf(rep, "%s%ssource.%s: %s%s%s is not a source of a known kind (a text: thesis, Taga 1995, "
                    "Taga 1991, anthropometric, choice, calibrated)\n", path, where,
                    src->keys[i], c->kind == YT_SCALAR ? "'" : "", c->kind == YT_SCALAR ? c->text
                    : c->kind == YT_MAP ? "a mapping" : "a list", c->kind == YT_SCALAR ? "'" : "");
            bad++;
        }
    } else {
        at(rep, src->file, src->line);
        fprintf(rep, "%s%ssource: a list is not a source (a text, or a mapping of keys to texts)\n", path, where);
        bad++;
    }
    return bad;
}

static int walk(const ynode *n, const char *path, const char *inherited, FILE *rep)
{
    int bad = 0;
    if (n->kind != YT_MAP) return 0;
    const ynode *src = yt_get(n, "source");
    const char *here = inherited;
    if (src && src->kind == YT_SCALAR) here = src->text;
    /* a source that is wrong is reported once, where it is written, not at each value under it */
    if (src && check_source(src, path, rep)) return bad + 1;
    for (size_t i = 0; i < n->n; i++) {
        const char *k = n->keys[i];
        if (!strcmp(k, "source") || !strcmp(k, "extends")) continue;
        if (!*path && !strcmp(k, "model")) continue;
        const char *s = here;
        if (src && src->kind == YT_MAP && yt_get(src, k)) s = yt_get(src, k)->text;
        char sub[512];
        snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", k);
        const ynode *c = n->items[i];
        if (c->kind == YT_MAP) {
            bad += walk(c, sub, s, rep);
        } else if (c->kind == YT_SEQ && has_maps(c)) {
            for (size_t j = 0; j < c->n; j++) {
                char row[600];
                snprintf(row, sizeof row, "%s.%zu", sub, j);
                if (c->items[j]->kind == YT_MAP) bad += walk(c->items[j], row, s, rep);
            }
        } else if (!s) {
            fprintf(rep, "%s:%d: %s: no source (tag it thesis <section>, Taga 1995 App. J|K <symbol>, Taga 1991, anthropometric <table>, "
                    "choice or calibrated <file, seed, generation>)\n", c->file, n->key_lines[i], sub);
            bad++;
        } else if (!known_kind(s)) {
            fprintf(rep, "%s:%d: %s: source '%s' is not of a known kind (thesis, Taga 1995, Taga 1991, "
                    "anthropometric, choice, calibrated)\n", c->file, n->key_lines[i], sub, s);
            bad++;
        }
    }
    return bad;
}

int sources_check_file(const char *path, FILE *report)
{
    yt_error err;
    ynode *t = yt_parse_file(path, &err);
    if (!t) {
        fprintf(report, "%s\n", err.msg);
        return -1;
    }
    int bad = walk(t, "", NULL, report);
    yt_free(t);
    return bad;
}

/* The `source` nodes that --set values wrote into the resolved tree (their file is "--set ..."):
 * each checked as in a file. */
static int walk_sets(const ynode *n, const char *path, FILE *rep)
{
    int bad = 0;
    for (size_t i = 0; i < n->n; i++) {
        char sub[512];
        const ynode *c = n->items[i];
        if (n->kind == YT_MAP) {
            if (!strcmp(n->keys[i], "source") && c->file && !strncmp(c->file, "--set ", 6)) {
                bad += check_source(c, path, rep);
                continue;
            }
            snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", n->keys[i]);
        } else snprintf(sub, sizeof sub, "%s.%zu", path, i);
        if (c->kind != YT_SCALAR) bad += walk_sets(c, sub, rep);
    }
    return bad;
}

int sources_check_sets(const ynode *root, FILE *report)
{
    return root ? walk_sets(root, "", report) : 0;
}
