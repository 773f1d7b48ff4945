/* groups.c: the robustness groups of a groups file (include/groups.h).
 *
 * The file is a mapping with `groups:`, a mapping from each group's name to
 *   paths:     the parameter paths it scales (a list; `*` is any one name or index)
 *   meaning:   one line: what the group is (the report's words for it)
 *   section:   where it is defined (the thesis's section), optional
 *   reference: the published stable ranges the report compares with, optional: thesis, taga,
 *              taga1, each [low, high] as factors
 * and `source` (text) allowed at every level. Every error names the file and line, the key,
 * what was found and what is allowed; the first one stops the reading.
 */
#include "groups.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ynum.h"

#define GROUP_KEYS "paths, meaning, section, reference, source"
#define REFERENCE_KEYS "thesis, taga, taga1, source"

/* err: "file:line: groups.NAME.key: problem" (at may be NULL: the file alone). */
static int fail(yt_error *err, const ynode *at, const char *where, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail(yt_error *err, const ynode *at, const char *where, const char *fmt, ...)
{
    char msg[YT_ERR_LEN / 2];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (at && at->line > 0) yt_fail(err, "%s:%d: %s: %s", at->file, at->line, where, msg);
    else yt_fail(err, "%s: %s: %s", at ? at->file : "groups", where, msg);
    return -1;
}

static int name_ok(const char *s)
{
    if (!*s) return 0;
    for (const char *c = s; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_')) return 0;
    return 1;
}

/* A dotted path of names or indices ([A-Za-z0-9_]), each of which may be `*`. */
static int path_ok(const char *s)
{
    const char *c = s;
    while (*c) {
        size_t len = strcspn(c, ".");
        if (len == 0) return 0;
        if (!(len == 1 && *c == '*'))
            for (size_t i = 0; i < len; i++)
                if (!((c[i] >= 'a' && c[i] <= 'z') || (c[i] >= 'A' && c[i] <= 'Z') || (c[i] >= '0' && c[i] <= '9') ||
                      c[i] == '_'))
                    return 0;
        c += len;
        if (*c == '.' && !*++c) return 0; /* a trailing dot */
    }
    return c != s;
}

static int text_ok(const ynode *n) { return n && n->kind == YT_SCALAR && !yt_is_null(n) && n->text[0]; }

/* The keys of map, each one of allowed (", "-separated). */
static int allow(yt_error *err, const ynode *map, const char *where, const char *allowed)
{
    for (size_t i = 0; i < map->n; i++) {
        const char *k = map->keys[i];
        size_t len = strlen(k);
        int ok = 0;
        for (const char *a = allowed; *a && !ok; a += strspn(a, ", ")) {
            size_t l = strcspn(a, ", ");
            ok = l == len && !strncmp(a, k, l);
            a += l;
        }
        if (!ok) {
            ynode at = *map;
            at.line = map->key_lines[i];
            return fail(err, &at, where, "unknown key '%s' (allowed: %s)", k, allowed);
        }
    }
    return 0;
}

/* [low, high]: two numbers, 0 <= low <= high. */
static int range_ok(yt_error *err, const ynode *r, const char *where)
{
    double v[2] = { 0, 0 };
    if (r->kind != YT_SEQ || r->n != 2) return fail(err, r, where, "expected [low, high], two factors");
    for (int i = 0; i < 2; i++) {
        const ynode *x = r->items[i];
        char why[200] = "";
        if (x->kind != YT_SCALAR || x->quoted || yn_number(x->text, &v[i], why, sizeof why))
            return fail(err, x, where, "'%s' is not a number%s%s%s", x->kind == YT_SCALAR ? x->text : "(a collection)",
                        why[0] ? " (" : "", why, why[0] ? ")" : "");
    }
    if (!(v[0] >= 0 && v[0] <= v[1] && v[1] <= 1e6))
        return fail(err, r, where, "[%g, %g] is not a range of factors (allowed: 0 <= low <= high)", v[0], v[1]);
    return 0;
}

static int reference(yt_error *err, const ynode *ref, const char *name)
{
    char where[160];
    snprintf(where, sizeof where, "groups.%s.reference", name);
    if (ref->kind != YT_MAP) return fail(err, ref, where, "expected a mapping of ranges (allowed keys: %s)", REFERENCE_KEYS);
    if (allow(err, ref, where, REFERENCE_KEYS)) return -1;
    for (size_t i = 0; i < ref->n; i++) {
        if (!strcmp(ref->keys[i], "source")) continue;
        snprintf(where, sizeof where, "groups.%s.reference.%s", name, ref->keys[i]);
        if (range_ok(err, ref->items[i], where)) return -1;
    }
    return 0;
}

/* The group name at line key_line, its mapping m. */
static int one_group(yt_error *err, const ynode *m, const char *name, int key_line, tg_group *g)
{
    char where[160];
    ynode named = *m; /* what a missing key blames: the group's name */
    named.line = key_line;
    snprintf(where, sizeof where, "groups.%s", name);
    if (m->kind != YT_MAP) return fail(err, m, where, "expected a mapping (keys: %s)", GROUP_KEYS);
    if (allow(err, m, where, GROUP_KEYS)) return -1;
    const ynode *paths = yt_get(m, "paths"), *meaning = yt_get(m, "meaning");
    const ynode *section = yt_get(m, "section"), *ref = yt_get(m, "reference"), *src = yt_get(m, "source");
    snprintf(where, sizeof where, "groups.%s.paths", name);
    if (!paths) return fail(err, &named, where, "missing (required): the parameter paths the group scales");
    if (paths->kind != YT_SEQ || paths->n == 0 || paths->n > TG_MAX_GROUP_PATHS)
        return fail(err, paths, where, "expected a list of 1 to %d parameter paths", TG_MAX_GROUP_PATHS);
    snprintf(g->name, sizeof g->name, "%s", name);
    g->npath = 0;
    for (size_t i = 0; i < paths->n; i++) {
        const ynode *p = paths->items[i];
        if (p->kind != YT_SCALAR || !path_ok(p->text) || strlen(p->text) >= TG_GROUP_PATH)
            return fail(err, p, where, "'%s' is not a parameter path (allowed: names or indices joined by dots, "
                        "`*` for any one of them, fewer than %d characters: neurons.tau, impedance.*.k)",
                        p->kind == YT_SCALAR ? p->text : "(a collection)", TG_GROUP_PATH);
        for (int k = 0; k < g->npath; k++)
            if (!strcmp(g->path[k], p->text)) return fail(err, p, where, "'%s' is given twice", p->text);
        snprintf(g->path[g->npath++], TG_GROUP_PATH, "%s", p->text);
    }
    snprintf(where, sizeof where, "groups.%s.meaning", name);
    if (!meaning) return fail(err, &named, where, "missing (required): one line saying what the group is");
    if (!text_ok(meaning) || strchr(meaning->text, '\n') || strlen(meaning->text) >= TG_GROUP_MEANING)
        return fail(err, meaning, where, "expected one line of text (fewer than %d characters)", TG_GROUP_MEANING);
    snprintf(g->meaning, sizeof g->meaning, "%s", meaning->text);
    snprintf(where, sizeof where, "groups.%s.section", name);
    if (section && !text_ok(section)) return fail(err, section, where, "expected text (e.g. \"4.7.1\")");
    snprintf(where, sizeof where, "groups.%s.source", name);
    if (src && src->kind != YT_SCALAR) return fail(err, src, where, "expected text");
    return ref ? reference(err, ref, name) : 0;
}

int groups_from_tree(const ynode *root, tg_groups *g, yt_error *err)
{
    g->n = 0;
    snprintf(g->file, sizeof g->file, "%s", root->file ? root->file : "");
    snprintf(g->origin, sizeof g->origin, "the groups of %s", root->file ? root->file : "a file");
    if (root->kind != YT_MAP) return fail(err, root, "groups", "a groups file is a mapping with `groups:`");
    if (allow(err, root, "(top level)", "groups, source")) return -1;
    const ynode *s = yt_get(root, "source");
    if (s && s->kind != YT_SCALAR) return fail(err, s, "source", "expected text");
    const ynode *gs = yt_get(root, "groups");
    if (!gs) return fail(err, root, "groups", "missing (required): a mapping from each group's name to its paths");
    if (gs->kind != YT_MAP || gs->n == 0 || gs->n > TG_MAX_GROUPS)
        return fail(err, gs, "groups", "expected a mapping of 1 to %d groups (name: {paths, meaning, ...})", TG_MAX_GROUPS);
    for (size_t i = 0; i < gs->n; i++) {
        const char *name = gs->keys[i];
        if (!name_ok(name) || strlen(name) >= TG_NAME) {
            ynode at = *gs;
            at.line = gs->key_lines[i];
            return fail(err, &at, "groups", "'%s' is not a group name (allowed: a-z, 0-9 and _, fewer than %d "
                        "characters)", name, TG_NAME);
        }
        if (one_group(err, gs->items[i], name, gs->key_lines[i], &g->g[g->n])) {
            g->n = 0;
            return -1;
        }
        g->n++;
    }
    return 0;
}

int groups_read(const char *path, tg_groups *g, yt_error *err)
{
    g->n = 0;
    snprintf(g->file, sizeof g->file, "%s", path);
    ynode *t = yt_parse_file(path, err);
    if (!t) return -1;
    int rc = groups_from_tree(t, g, err);
    yt_free(t);
    snprintf(g->file, sizeof g->file, "%s", path);
    snprintf(g->origin, sizeof g->origin, "copied from %s: the groups this run's changes name", path);
    return rc;
}

void groups_none(tg_groups *g, const char *looked_for)
{
    g->n = 0;
    snprintf(g->file, sizeof g->file, "%s", looked_for ? looked_for : "");
    g->origin[0] = 0;
}

int groups_find(const tg_groups *g, const char *name)
{
    for (int k = 0; g && name && k < g->n; k++)
        if (!strcmp(g->g[k].name, name)) return k;
    return -1;
}

/* The pattern covers path: its names match path's first ones (`*` any one), and path ends there
 * or goes on under it. */
static int covers(const char *pat, const char *path)
{
    while (*pat) {
        size_t lp = strcspn(pat, "."), lq = strcspn(path, ".");
        if (lq == 0) return 0;
        if (!(lp == 1 && *pat == '*') && (lp != lq || strncmp(pat, path, lp))) return 0;
        pat += lp;
        path += lq;
        if (*pat == '.') pat++;
        if (*pat && *path != '.') return 0;
        if (*path == '.' && *pat) path++;
    }
    return *path == 0 || *path == '.';
}

unsigned groups_mask(const tg_groups *g, const char *path)
{
    unsigned m = 0;
    for (int k = 0; g && k < g->n && k < TG_MAX_GROUPS; k++)
        for (int i = 0; i < g->g[k].npath; i++)
            if (covers(g->g[k].path[i], path)) {
                m |= 1u << k;
                break;
            }
    return m;
}

void groups_names(const tg_groups *g, char *out, size_t n)
{
    size_t used = 0;
    out[0] = 0;
    if (!g || g->n == 0) {
        snprintf(out, n, "none: no groups file%s%s", g && g->file[0] ? " at " : "", g ? g->file : "");
        return;
    }
    for (int k = 0; k < g->n && used < n; k++) {
        int w = snprintf(out + used, n - used, "%s%s", k ? ", " : "", g->g[k].name);
        if (w < 0) break;
        used += (size_t)w;
    }
}
