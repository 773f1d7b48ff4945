/* load.c: layering of parameter files and --set overrides. */
#include "load.h"

#include <openssl/evp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "groups.h"
#include "grow.h"

static void zero_lines(ynode *n);

/* A file's `set:` block: dotted paths and their values, applied after the file is merged
 * (so that a file can change one entry of a list, e.g. feedback.17.gain). */
static int apply_set_block(ynode *root, ynode *set, yt_error *err)
{
    if (set->kind != YT_MAP) {
        yt_fail(err, "%s:%d: set: expected a mapping of dotted paths to values", set->file, set->line);
        return -1;
    }
    for (size_t i = 0; i < set->n; i++) {
        if (!strcmp(set->keys[i], "source")) continue;
        ynode *v = set->items[i];
        set->items[i] = yt_new_scalar("", set->file, set->line); /* keep set valid until freed */
        if (yt_set_path(root, set->keys[i], v, err)) {
            char inner[YT_ERR_LEN];
            snprintf(inner, sizeof inner, "%s", err->msg);
            yt_fail(err, "%s:%d: set: %s", set->file, set->key_lines[i], inner);
            return -1;
        }
    }
    return 0;
}

/* Merge file t (consumed) into root, applying its set block afterwards. */
static int merge_layer(ynode *root, ynode *t, yt_error *err)
{
    int i = yt_index(t, "set");
    ynode *set = NULL;
    if (i >= 0) {
        set = t->items[i];
        t->items[i] = yt_new_map(t->file, t->line);
        yt_remove(t, "set");
    }
    if (root != t) yt_merge(root, t);
    int rc = set ? apply_set_block(root, set, err) : 0;
    yt_free(set);
    return rc;
}

void load_files_free(load_files *r)
{
    if (!r) return;
    free(r->text);
    r->text = NULL;
    r->len = r->cap = 0;
    r->n = 0;
    r->model[0] = 0;
}

/* path, read, into r (when r is not NULL): 0, or -1 when out of memory. */
static int note_file(load_files *r, const char *path, yt_error *err)
{
    if (!r) return 0;
    size_t len = strlen(path) + 1;
    char *b = len > SIZE_MAX - r->len ? NULL : grow_to(r->text, &r->cap, r->len + len, 1, 256);
    if (!b) {
        yt_fail(err, "out of memory");
        return -1;
    }
    r->text = b;
    memcpy(r->text + r->len, path, len);
    r->len += len;
    r->n++;
    return 0;
}

/* The file rel names, relative to the folder of the file at path (rel itself when absolute or
 * when path has no folder), into out. */
static void join_rel(char *out, size_t n, const char *path, const char *rel)
{
    const char *slash = strrchr(path, '/');
    if (rel[0] == '/' || !slash) snprintf(out, n, "%s", rel);
    else snprintf(out, n, "%.*s/%s", (int)(slash - path), path, rel);
}

/* The file called name in the folder above the folder of the file at path, written as plainly
 * as the path allows ("../walker.yaml" for X.yaml, "walker.yaml" for scenarios/X.yaml). */
static void above_path(char *out, size_t n, const char *path, const char *name)
{
    const char *slash = strrchr(path, '/');
    if (!slash) {
        snprintf(out, n, "../%s", name);
        return;
    }
    size_t dlen = (size_t)(slash - path); /* the file's folder: path[0, dlen) */
    while (dlen > 0 && path[dlen - 1] == '/') dlen--;
    if (dlen == 0) { /* a file in / : its folder has no folder above */
        snprintf(out, n, "/%s", name);
        return;
    }
    size_t up = dlen; /* the start of the folder's last name */
    while (up > 0 && path[up - 1] != '/') up--;
    size_t last = dlen - up;
    if ((last == 1 && path[up] == '.') || (last == 2 && path[up] == '.' && path[up + 1] == '.'))
        snprintf(out, n, "%.*s/../%s", (int)dlen, path, name);
    else if (up == 0) snprintf(out, n, "%s", name);
    else snprintf(out, n, "%.*s%s", (int)up, path, name);
}

/* The default walker of a scenario at path: LOAD_WALKER_FILE in the folder above the
 * scenario's own (params/walker.yaml for params/thesis/X.yaml or params/scenarios/X.yaml). */
static void default_walker_path(char *out, size_t n, const char *path) { above_path(out, n, path, LOAD_WALKER_FILE); }

void load_groups_path(char *out, size_t n, const char *model) { above_path(out, n, model, LOAD_GROUPS_FILE); }

int load_groups(load_files *read, ynode *root, tg_groups *g, yt_error *err)
{
    char path[4096];
    groups_none(g, "");
    const ynode *own = root && root->kind == YT_MAP ? yt_get(root, "groups") : NULL;
    if (own) { /* a resolved file's own groups (load_groups_block): they stand for a groups file */
        ynode *wrap = yt_new_map(own->file, own->line), *copy = yt_clone(own);
        if (!wrap || !copy || yt_map_put(wrap, "groups", copy)) {
            if (!wrap) yt_free(copy);
            yt_free(wrap);
            yt_fail(err, "out of memory reading the groups of %s", own->file ? own->file : "the file");
            return -1;
        }
        int rc = groups_from_tree(wrap, g, err);
        yt_free(wrap);
        if (rc) return -1;
        const ynode *src = own->n ? yt_get(own->items[0], "source") : NULL; /* where the file's came from */
        if (src && src->kind == YT_SCALAR) snprintf(g->origin, sizeof g->origin, "%s", src->text);
        yt_remove(root, "groups");
        return 0;
    }
    if (!read->model[0]) return 0;
    load_groups_path(path, sizeof path, read->model);
    if (access(path, F_OK)) { /* none: a change that names a group is refused, naming this path */
        groups_none(g, path);
        return 0;
    }
    if (groups_read(path, g, err)) {
        char inner[YT_ERR_LEN];
        snprintf(inner, sizeof inner, "%s", err->msg);
        yt_fail(err, "%s (the groups file of %s: %s in the folder above its own)", inner, read->model, LOAD_GROUPS_FILE);
        return -1;
    }
    return note_file(read, path, err);
}

static ynode *load_file(const char *path, int follow, int depth, load_files *read, yt_error *err);

/* A first file that is no model (no `model:` block) and extends none, t (consumed), layered on
 * the default walker: the model its walker file's `extends:` names, then t merged as a later
 * layer (its set block applied), as `taga run MODEL path` would. The merged tree, or NULL. */
static ynode *on_default_walker(ynode *t, const char *path, load_files *read, yt_error *err)
{
    char wpath[4096], model[4096];
    default_walker_path(wpath, sizeof wpath, path);
    yt_error inner = { { 0 } };
    ynode *w = yt_parse_file(wpath, &inner);
    if (!w) {
        yt_fail(err, "%s: names no model (no `model:` block, no `extends:`), so it runs on the default "
                "walker, but %s (a scenario alone runs on %s of the folder above its own; or name a "
                "model first: taga run MODEL %s)", path, inner.msg, LOAD_WALKER_FILE, path);
        yt_free(t);
        return NULL;
    }
    ynode *ext = NULL;
    if (note_file(read, wpath, err)) goto fail;
    if (w->kind != YT_MAP) {
        yt_fail(err, "%s:%d: the default walker file holds `extends: MODEL`, found a %s (the walker "
                "%s runs on)", wpath, w->line, w->kind == YT_SEQ ? "list" : "single value", path);
        goto fail;
    }
    for (size_t i = 0; i < w->n; i++)
        if (strcmp(w->keys[i], "extends")) {
            yt_fail(err, "%s:%d: %s: the default walker file holds only `extends: MODEL` (the walker %s "
                    "runs on; change the model itself, or the scenario)", wpath, w->key_lines[i], w->keys[i],
                    path);
            goto fail;
        }
    ext = yt_get(w, "extends");
    if (!ext || ext->kind != YT_SCALAR || yt_is_null(ext)) {
        yt_fail(err, "%s:%d: extends: %s (the default walker file names the model %s runs on)", wpath,
                ext ? ext->line : w->line, ext ? "expected the path of a model file" : "missing (required)", path);
        goto fail;
    }
    join_rel(model, sizeof model, wpath, ext->text);
    ynode *under = load_file(model, 1, 1, read, err);
    if (!under) {
        char msg[YT_ERR_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        yt_fail(err, "%s (extended by %s:%d, the default walker of %s)", msg, wpath, ext->line, path);
        goto fail;
    }
    yt_free(w);
    if (merge_layer(under, t, err)) { yt_free(under); return NULL; }
    return under;
fail:
    yt_free(w);
    yt_free(t);
    return NULL;
}

static ynode *load_file(const char *path, int follow, int depth, load_files *read, yt_error *err)
{
    if (depth > 8) {
        yt_fail(err, "%s: extends nests more than 8 files deep (a loop?)", path);
        return NULL;
    }
    ynode *t = yt_parse_file(path, err);
    if (!t) return NULL;
    if (note_file(read, path, err)) { yt_free(t); return NULL; }
    if (t->kind != YT_MAP) {
        yt_fail(err, "%s:%d: a parameter file is a mapping of blocks, found a %s", path, t->line,
                t->kind == YT_SEQ ? "list" : "single value");
        yt_free(t);
        return NULL;
    }
    ynode *ext = yt_get(t, "extends");
    if (ext && (ext->kind != YT_SCALAR || yt_is_null(ext))) {
        yt_fail(err, "%s:%d: extends: expected the path of the file this one builds on", path, ext->line);
        yt_free(t);
        return NULL;
    }
    if (follow && depth == 0 && !ext && !yt_get(t, "model")) return on_default_walker(t, path, read, err);
    if (follow && !ext && read && !read->model[0]) snprintf(read->model, sizeof read->model, "%s", path);
    if (!follow || !ext) {
        /* a later layer keeps its set block for load_layers to apply on the merged tree */
        if (ext) yt_remove(t, "extends");
        if (follow && merge_layer(t, t, err)) { yt_free(t); return NULL; }
        return t;
    }
    char base[4096];
    join_rel(base, sizeof base, path, ext->text);
    ynode *under = load_file(base, 1, depth + 1, read, err);
    if (!under) {
        char inner[YT_ERR_LEN];
        snprintf(inner, sizeof inner, "%s", err->msg);
        yt_fail(err, "%s (extended by %s:%d)", inner, path, ext->line);
        yt_free(t);
        return NULL;
    }
    yt_remove(t, "extends");
    if (merge_layer(under, t, err)) { yt_free(under); return NULL; }
    return under;
}

static void zero_lines(ynode *n)
{
    n->line = 0;
    for (size_t i = 0; i < n->n; i++) {
        if (n->kind == YT_MAP) n->key_lines[i] = 0;
        zero_lines(n->items[i]);
    }
}

int load_apply_set(ynode *root, const char *set, yt_error *err)
{
    const char *eq = strchr(set, '=');
    if (!eq || eq == set) {
        yt_fail(err, "--set %s: expected path=value, e.g. --set neurons.u0=5.5", set);
        return -1;
    }
    char path[512];
    snprintf(path, sizeof path, "%.*s", (int)(eq - set), set);
    char origin[600];
    snprintf(origin, sizeof origin, "--set %.100s%s", set, strlen(set) > 100 ? "..." : "");
    ynode *v = yt_parse_string(eq + 1, origin, 1, err);
    if (!v) return -1;
    if (v->kind == YT_MAP && v->n == 0 && !*(eq + 1)) {
        yt_free(v);
        v = yt_new_scalar("", origin, 1);
    }
    zero_lines(v); /* a command-line value has no line */
    return yt_set_path(root, path, v, err);
}

int load_merge_layer(ynode *root, ynode *layer, yt_error *err)
{
    if (layer->kind != YT_MAP) {
        yt_fail(err, "%s:%d: a parameter file is a mapping of blocks, found a %s", layer->file, layer->line,
                layer->kind == YT_SEQ ? "list" : "single value");
        yt_free(layer);
        return -1;
    }
    yt_remove(layer, "extends");
    return merge_layer(root, layer, err);
}

ynode *load_layers(int nfiles, char *const *files, int nsets, char *const *sets, yt_error *err)
{
    return load_layers_read(nfiles, files, nsets, sets, NULL, err);
}

ynode *load_layers_read(int nfiles, char *const *files, int nsets, char *const *sets, load_files *read,
                        yt_error *err)
{
    if (nfiles < 1) {
        yt_fail(err, "no parameter file given (try: taga run params/models/taga1991.yaml)");
        return NULL;
    }
    ynode *root = NULL;
    for (int i = 0; i < nfiles; i++) {
        ynode *t = load_file(files[i], i == 0, 0, read, err);
        if (!t) { yt_free(root); return NULL; }
        if (!root) root = t;
        else if (merge_layer(root, t, err)) { yt_free(root); return NULL; }
    }
    for (int i = 0; i < nsets; i++)
        if (load_apply_set(root, sets[i], err)) { yt_free(root); return NULL; }
    return root;
}

/* The bit set of the groups a change of the tree names (a `group:` key with a group's name). */
static unsigned groups_named(const ynode *n, const tg_groups *g, int depth)
{
    unsigned bits = 0;
    if (!n || depth > YT_MAX_DEPTH) return 0;
    for (size_t i = 0; i < n->n; i++) {
        const ynode *c = n->items[i];
        if (n->kind == YT_MAP && !strcmp(n->keys[i], "group") && c->kind == YT_SCALAR) {
            int k = groups_find(g, c->text);
            if (k >= 0) bits |= 1u << k;
        }
        bits |= groups_named(c, g, depth + 1);
    }
    return bits;
}

int tree_hash(const ynode *root, const tg_groups *g, char out[65])
{
    size_t len;
    char *text = yt_emit_string(root, 0, &len);
    if (!text) return -1;
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int mdlen = 0;
    EVP_MD_CTX *ctx = EVP_MD_CTX_new();
    int ok = ctx && EVP_DigestInit_ex(ctx, EVP_sha256(), NULL) && EVP_DigestUpdate(ctx, text, len);
    free(text);
    /* the paths of each group a change names, as the groups file gives them: an edited group
     * is another run (a tree that names none hashes as its text alone) */
    unsigned bits = g ? groups_named(root, g, 0) : 0;
    for (int k = 0; ok && bits && k < g->n; k++) {
        if (!(bits & (1u << k))) continue;
        char line[TG_NAME + 32];
        int m = snprintf(line, sizeof line, "\n# group %s:", g->g[k].name);
        ok = EVP_DigestUpdate(ctx, line, (size_t)m);
        for (int j = 0; ok && j < g->g[k].npath; j++)
            ok = EVP_DigestUpdate(ctx, " ", 1) && EVP_DigestUpdate(ctx, g->g[k].path[j], strlen(g->g[k].path[j]));
    }
    ok = ok && EVP_DigestFinal_ex(ctx, md, &mdlen);
    EVP_MD_CTX_free(ctx);
    if (!ok) return -1;
    for (unsigned int i = 0; i < mdlen && i < 32; i++) snprintf(out + 2 * i, 3, "%02x", md[i]);
    return 0;
}

static ynode *quoted(const char *text)
{
    ynode *n = yt_new_scalar(text, NULL, 0);
    if (n) n->quoted = 1;
    return n;
}

int load_groups_block(const ynode *root, const tg_groups *g, ynode **out)
{
    *out = NULL;
    unsigned bits = g ? groups_named(root, g, 0) : 0;
    if (!bits) return 0;
    ynode *block = yt_new_map(NULL, 0);
    for (int k = 0; block && k < g->n; k++) {
        if (!(bits & (1u << k))) continue;
        ynode *one = yt_new_map(NULL, 0), *paths = yt_new_seq(NULL, 0);
        int bad = !one || !paths;
        for (int j = 0; !bad && j < g->g[k].npath; j++) bad = yt_seq_push(paths, quoted(g->g[k].path[j])) != 0;
        if (bad) yt_free(paths);
        /* yt_map_put frees a value it could not put: one's children are one's, one is block's */
        bad = bad || yt_map_put(one, "paths", paths) || yt_map_put(one, "meaning", quoted(g->g[k].meaning)) ||
              yt_map_put(one, "source", quoted(g->origin));
        if (bad) yt_free(one);
        if (bad || yt_map_put(block, g->g[k].name, one)) {
            yt_free(block);
            return -1;
        }
    }
    if (!block) return -1;
    *out = block;
    return 0;
}
