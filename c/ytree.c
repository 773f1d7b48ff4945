/* ytree.c: YAML document tree over libyaml (see include/ytree.h). */
#include "ytree.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml.h>

#include "grow.h"
#include "ynum.h"

void yt_fail(yt_error *err, const char *fmt, ...)
{
    if (!err) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
}

/* Every allocation of the tree is a realloc (NULL for a new block), and every one may fail:
 * the failure goes back to the caller as NULL or -1, and from the parser as "out of memory". */
static char *dup_text(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = realloc(NULL, n);
    if (d) memcpy(d, s, n);
    return d;
}

static ynode *new_node(yt_kind kind, const char *file, int line)
{
    ynode *n = realloc(NULL, sizeof *n);
    if (!n) return NULL;
    memset(n, 0, sizeof *n);
    n->kind = kind;
    n->line = line;
    n->file = dup_text(file ? file : "?");
    if (!n->file) { free(n); return NULL; }
    return n;
}

ynode *yt_new_scalar(const char *text, const char *file, int line)
{
    ynode *n = new_node(YT_SCALAR, file, line);
    if (n && !(n->text = dup_text(text))) { yt_free(n); return NULL; }
    return n;
}
ynode *yt_new_map(const char *file, int line) { return new_node(YT_MAP, file, line); }
ynode *yt_new_seq(const char *file, int line) { return new_node(YT_SEQ, file, line); }

/* Room for one more child: 0, or -1 with n as it was (its arrays hold n->cap or more). */
static int grow(ynode *n)
{
    if (n->n < n->cap) return 0;
    size_t cap = n->cap;
    struct ynode **items = grow_to(n->items, &cap, n->n + 1, sizeof *n->items, 8);
    if (!items) return -1;
    n->items = items;
    if (n->kind == YT_MAP) {
        size_t ck = n->cap, cl = n->cap;
        char **keys = grow_to(n->keys, &ck, n->n + 1, sizeof *n->keys, 8);
        if (!keys) return -1;
        n->keys = keys;
        int *lines = grow_to(n->key_lines, &cl, n->n + 1, sizeof *n->key_lines, 8);
        if (!lines) return -1;
        n->key_lines = lines;
    }
    n->cap = cap;
    return 0;
}

int yt_seq_push(ynode *seq, ynode *value)
{
    if (!value || grow(seq)) { yt_free(value); return -1; }
    seq->items[seq->n++] = value;
    return 0;
}

/* A mapping's keys in a hash table (open addressing), so that building a mapping of n keys,
 * refusing a key that appears twice, setting a path in it and merging one mapping into another
 * take time linear in their keys instead of quadratic (118,614 keys in a 1 MiB file
 * took 444 s; a `set:` block of 88k new keys took 27 s in yt_set_path). Every mapping
 * of YT_INDEX_MIN keys or more keeps one (ynode.index); it holds pointers to the keys' texts,
 * which the mapping owns, and their indices. When memory for it runs out the mapping goes
 * without (index NULL: searched key by key, the same answers, slower). */
typedef struct {
    const char *key;
    size_t idx;
} key_slot;

struct yt_keyindex {
    key_slot *slot; /* cap slots (a power of 2); a NULL key is empty */
    size_t cap, n;
};

static size_t key_hash(const char *k)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a */
    for (; *k; k++) h = (h ^ (unsigned char)*k) * 1099511628211ull;
    return (size_t)(h ^ (h >> 32));
}

static void index_drop(ynode *map)
{
    if (!map->index) return;
    free(map->index->slot);
    free(map->index);
    map->index = NULL;
}

/* Add key (with its index in the mapping) to t, growing it to twice its keys: 0, or -1 when
 * memory runs out. The key must not be in t. */
static int index_put(struct yt_keyindex *t, const char *key, size_t idx)
{
    if ((t->n + 1) * 2 > t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 16;
        if (cap > SIZE_MAX / sizeof *t->slot / 2) return -1;
        key_slot *ns = calloc(cap, sizeof *ns);
        if (!ns) return -1;
        for (size_t i = 0; i < t->cap; i++) {
            if (!t->slot[i].key) continue;
            size_t h = key_hash(t->slot[i].key) & (cap - 1);
            while (ns[h].key) h = (h + 1) & (cap - 1);
            ns[h] = t->slot[i];
        }
        free(t->slot);
        t->slot = ns;
        t->cap = cap;
    }
    size_t h = key_hash(key) & (t->cap - 1);
    while (t->slot[h].key) h = (h + 1) & (t->cap - 1);
    t->slot[h].key = key;
    t->slot[h].idx = idx;
    t->n++;
    return 0;
}

/* The mapping's index made anew from its keys (none below YT_INDEX_MIN, or without memory). */
static void index_rebuild(ynode *map)
{
    index_drop(map);
    if (map->kind != YT_MAP || map->n < YT_INDEX_MIN) return;
    struct yt_keyindex *t = calloc(1, sizeof *t);
    if (!t) return;
    map->index = t;
    for (size_t i = 0; i < map->n; i++)
        if (index_put(t, map->keys[i], i)) { index_drop(map); return; }
}

/* keys[n - 1] was just added to the mapping: into its index. */
static void index_added(ynode *map)
{
    if (!map->index) {
        if (map->n >= YT_INDEX_MIN) index_rebuild(map); /* also after a failure to build it */
        return;
    }
    if (index_put(map->index, map->keys[map->n - 1], map->n - 1)) index_drop(map);
}

/* Append key (owned by the mapping from now on), its line and its value to a mapping with room
 * for them (grow). */
static void map_append(ynode *map, char *key, int line, ynode *item)
{
    map->keys[map->n] = key;
    map->key_lines[map->n] = line;
    map->items[map->n++] = item;
    index_added(map);
}

int yt_index(const ynode *map, const char *key)
{
    if (!map || map->kind != YT_MAP) return -1;
    const struct yt_keyindex *t = map->index;
    if (t) {
        for (size_t h = key_hash(key) & (t->cap - 1); t->slot[h].key; h = (h + 1) & (t->cap - 1))
            if (!strcmp(t->slot[h].key, key)) return (int)t->slot[h].idx;
        return -1;
    }
    for (size_t i = 0; i < map->n; i++)
        if (strcmp(map->keys[i], key) == 0) return (int)i;
    return -1;
}

ynode *yt_get(const ynode *map, const char *key)
{
    int i = yt_index(map, key);
    return i < 0 ? NULL : map->items[i];
}

int yt_map_put(ynode *map, const char *key, ynode *value)
{
    if (!value) return -1;
    int i = yt_index(map, key);
    if (i >= 0) {
        yt_free(map->items[i]);
        map->items[i] = value;
        return 0;
    }
    char *k = grow(map) ? NULL : dup_text(key);
    if (!k) { yt_free(value); return -1; }
    map_append(map, k, value->line, value);
    return 0;
}

int yt_remove(ynode *map, const char *key)
{
    int i = yt_index(map, key);
    if (i < 0) return 0;
    yt_free(map->items[i]);
    free(map->keys[i]);
    for (size_t j = (size_t)i + 1; j < map->n; j++) {
        map->items[j - 1] = map->items[j];
        map->keys[j - 1] = map->keys[j];
        map->key_lines[j - 1] = map->key_lines[j];
    }
    map->n--;
    index_rebuild(map); /* the keys after it moved: a handful of removals per run */
    return 1;
}

int yt_is_null(const ynode *n)
{
    if (!n) return 1;
    if (n->kind != YT_SCALAR || n->quoted) return 0;
    const char *t = n->text;
    return !*t || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") || !strcmp(t, "NULL");
}

ynode *yt_clone(const ynode *n)
{
    if (!n) return NULL;
    ynode *c = new_node(n->kind, n->file, n->line);
    if (!c) return NULL;
    c->quoted = n->quoted;
    if (n->text && !(c->text = dup_text(n->text))) { yt_free(c); return NULL; }
    for (size_t i = 0; i < n->n; i++) {
        char *key = NULL;
        ynode *item = NULL;
        if (grow(c) || (n->kind == YT_MAP && !(key = dup_text(n->keys[i]))) || !(item = yt_clone(n->items[i]))) {
            free(key);
            yt_free(c);
            return NULL;
        }
        if (n->kind == YT_MAP) map_append(c, key, n->key_lines[i], item);
        else c->items[c->n++] = item;
    }
    return c;
}

void yt_free(ynode *n)
{
    if (!n) return;
    for (size_t i = 0; i < n->n; i++) {
        yt_free(n->items[i]);
        if (n->kind == YT_MAP) free(n->keys[i]);
    }
    index_drop(n);
    free(n->items);
    free(n->keys);
    free(n->key_lines);
    free(n->text);
    free(n->file);
    free(n);
}

/* ---- parsing ---------------------------------------------------------------------------- */

typedef struct {
    yaml_parser_t parser;
    const char *origin;
    int line_offset;
    yt_error *err;
    FILE *in;       /* a file read through read_limited */
    size_t nread;   /* bytes read from it so far */
    int too_large;
} pstate;

/* libyaml's input from a file, refusing more than YT_MAX_BYTES (a pipe or a growing file). */
static int read_limited(void *data, unsigned char *buffer, size_t size, size_t *size_read)
{
    pstate *ps = data;
    *size_read = 0;
    if (ps->nread >= YT_MAX_BYTES) {
        if (fgetc(ps->in) == EOF) return !ferror(ps->in);
        ps->too_large = 1;
        return 0;
    }
    if (size > YT_MAX_BYTES - ps->nread) size = YT_MAX_BYTES - ps->nread;
    *size_read = fread(buffer, 1, size, ps->in);
    ps->nread += *size_read;
    return !ferror(ps->in);
}

static void too_large(pstate *ps)
{
    yt_fail(ps->err, "%s: larger than a parameter file may be (at most %d bytes)", ps->origin, YT_MAX_BYTES);
}

/* An allocation failed (the tree's or libyaml's): NULL, for the caller to return. */
static ynode *out_of_memory(yt_error *err)
{
    yt_fail(err, "out of memory");
    return NULL;
}

static int next_event(pstate *ps, yaml_event_t *ev)
{
    if (!yaml_parser_parse(&ps->parser, ev)) {
        if (ps->too_large) { too_large(ps); return -1; }
        if (ps->parser.error == YAML_MEMORY_ERROR) { out_of_memory(ps->err); return -1; }
        yt_fail(ps->err, "%s:%d: malformed YAML: %s", ps->origin,
                (int)ps->parser.problem_mark.line + 1 + ps->line_offset,
                ps->parser.problem ? ps->parser.problem : "parse error");
        return -1;
    }
    return 0;
}

static ynode *parse_node(pstate *ps, yaml_event_t *ev, int depth);

/* A mapping key must be text for both readers: PyYAML resolves plain keys as it does values
 * (`on:` is the boolean true, `017:` the number 15), and `<<` is its merge key. */
static int check_key(pstate *ps, const yaml_event_t *ev, int line)
{
    const char *key = (const char *)ev->data.scalar.value;
    yn_kind k = yn_pyyaml_kind(key);
    if (k == YN_STR) return 0;
    yt_fail(ps->err, "%s:%d: key '%s': PyYAML (YAML 1.1) reads it as %s, not as a name (a key is a word "
            "such as mass or r_thigh)", ps->origin, line, key, yn_kind_name(k));
    return -1;
}

/* Anchors are refused like aliases (c/README.md, "Parameter files"), even without an alias: a
 * file that names a node for reuse says it relies on a feature the files do not have. */
static int anchor_ok(pstate *ps, const yaml_char_t *anchor, int line)
{
    if (!anchor) return 0;
    yt_fail(ps->err, "%s:%d: YAML anchors and aliases are not supported in parameter files (found the anchor &%.64s)",
            ps->origin, line, (const char *)anchor);
    return -1;
}

static ynode *parse_children(pstate *ps, ynode *n, yaml_event_type_t end, int depth)
{
    for (;;) {
        yaml_event_t ev;
        if (next_event(ps, &ev)) { yt_free(n); return NULL; }
        if (ev.type == end) { yaml_event_delete(&ev); return n; }
        if (n->kind == YT_MAP) {
            if (ev.type != YAML_SCALAR_EVENT) {
                yt_fail(ps->err, "%s:%d: a mapping key must be a plain word", ps->origin,
                        (int)ev.start_mark.line + 1 + ps->line_offset);
                yaml_event_delete(&ev);
                yt_free(n);
                return NULL;
            }
            int kline = (int)ev.start_mark.line + 1 + ps->line_offset;
            if (ev.data.scalar.tag || anchor_ok(ps, ev.data.scalar.anchor, kline) || check_key(ps, &ev, kline)) {
                if (ev.data.scalar.tag)
                    yt_fail(ps->err, "%s:%d: a mapping key must be a plain word (no YAML tag)", ps->origin, kline);
                yaml_event_delete(&ev);
                yt_free(n);
                return NULL;
            }
            char *key = dup_text((const char *)ev.data.scalar.value);
            yaml_event_delete(&ev);
            if (!key) { yt_free(n); return out_of_memory(ps->err); }
            if (yt_index(n, key) >= 0) { /* the mapping's index: constant time per key */
                yt_fail(ps->err, "%s:%d: key '%s' appears twice in the same mapping", ps->origin, kline, key);
                free(key);
                yt_free(n);
                return NULL;
            }
            yaml_event_t vev;
            ynode *v = next_event(ps, &vev) ? NULL : parse_node(ps, &vev, depth + 1);
            if (!v || grow(n)) {
                if (v) out_of_memory(ps->err);
                free(key);
                yt_free(v);
                yt_free(n);
                return NULL;
            }
            map_append(n, key, kline, v);
        } else {
            ynode *v = parse_node(ps, &ev, depth + 1);
            if (!v) { yt_free(n); return NULL; }
            if (yt_seq_push(n, v)) { yt_free(n); return out_of_memory(ps->err); }
        }
    }
}

/* The one YAML tag a parameter file may carry: !!str on a single value makes it text, as quotes
 * do (c/README.md, "Parameter files"); so does the non-specific ! on a single value, which libyaml's
 * emitter writes before a quoted scalar that was plain (yt_emit_string: the resolved files must
 * read back). Every other tag is refused, on a value, a list or a mapping (!!map, !!seq, !!float,
 * !!binary, !!set, local tags): a tag says the file relies on typing the two readers do not share. */
static int tag_ok(pstate *ps, const yaml_char_t *tag, int scalar, int line)
{
    if (!tag || (scalar && (!strcmp((const char *)tag, "tag:yaml.org,2002:str") || !strcmp((const char *)tag, "!"))))
        return 0;
    yt_fail(ps->err, "%s:%d: YAML tag '%s' is not supported in parameter files (allowed: only !!str, on a single "
            "value, to make it text)", ps->origin, line, (const char *)tag);
    return -1;
}

/* Consumes ev. depth is the number of collections around it. */
static ynode *parse_node(pstate *ps, yaml_event_t *ev, int depth)
{
    int line = (int)ev->start_mark.line + 1 + ps->line_offset;
    ynode *n = NULL;
    if ((ev->type == YAML_SEQUENCE_START_EVENT || ev->type == YAML_MAPPING_START_EVENT) && depth >= YT_MAX_DEPTH) {
        yt_fail(ps->err, "%s:%d: lists and mappings nest more than %d levels deep (at most %d are allowed)",
                ps->origin, line, YT_MAX_DEPTH, YT_MAX_DEPTH);
        yaml_event_delete(ev);
        return NULL;
    }
    switch (ev->type) {
    case YAML_SCALAR_EVENT:
        if (tag_ok(ps, ev->data.scalar.tag, 1, line) ||
            anchor_ok(ps, ev->data.scalar.anchor, line)) {
            yaml_event_delete(ev);
            return NULL;
        }
        n = yt_new_scalar((const char *)ev->data.scalar.value, ps->origin, line);
        if (n) n->quoted = ev->data.scalar.style != YAML_PLAIN_SCALAR_STYLE || ev->data.scalar.tag != NULL;
        yaml_event_delete(ev);
        return n ? n : out_of_memory(ps->err);
    case YAML_SEQUENCE_START_EVENT:
        if (tag_ok(ps, ev->data.sequence_start.tag, 0, line) ||
            anchor_ok(ps, ev->data.sequence_start.anchor, line)) {
            yaml_event_delete(ev);
            return NULL;
        }
        yaml_event_delete(ev);
        if (!(n = yt_new_seq(ps->origin, line))) return out_of_memory(ps->err);
        return parse_children(ps, n, YAML_SEQUENCE_END_EVENT, depth);
    case YAML_MAPPING_START_EVENT:
        if (tag_ok(ps, ev->data.mapping_start.tag, 0, line) ||
            anchor_ok(ps, ev->data.mapping_start.anchor, line)) {
            yaml_event_delete(ev);
            return NULL;
        }
        yaml_event_delete(ev);
        if (!(n = yt_new_map(ps->origin, line))) return out_of_memory(ps->err);
        return parse_children(ps, n, YAML_MAPPING_END_EVENT, depth);
    case YAML_ALIAS_EVENT:
        yt_fail(ps->err, "%s:%d: YAML anchors and aliases are not supported in parameter files",
                ps->origin, line);
        yaml_event_delete(ev);
        return NULL;
    default:
        yt_fail(ps->err, "%s:%d: unexpected YAML structure", ps->origin, line);
        yaml_event_delete(ev);
        return NULL;
    }
}

static ynode *parse_stream(pstate *ps)
{
    yaml_event_t ev;
    ynode *root = NULL;
    if (next_event(ps, &ev)) return NULL; /* stream start */
    yaml_event_delete(&ev);
    if (next_event(ps, &ev)) return NULL;
    if (ev.type == YAML_STREAM_END_EVENT) {
        yaml_event_delete(&ev);
        root = yt_new_map(ps->origin, 1); /* an empty file is an empty mapping */
        return root ? root : out_of_memory(ps->err);
    }
    yaml_event_delete(&ev); /* document start */
    if (next_event(ps, &ev)) return NULL;
    root = parse_node(ps, &ev, 0);
    if (!root) return NULL;
    if (next_event(ps, &ev)) { yt_free(root); return NULL; } /* document end */
    yaml_event_delete(&ev);
    if (next_event(ps, &ev)) { yt_free(root); return NULL; }
    if (ev.type != YAML_STREAM_END_EVENT) {
        yt_fail(ps->err, "%s:%d: only one YAML document per file is allowed", ps->origin,
                (int)ev.start_mark.line + 1 + ps->line_offset);
        yaml_event_delete(&ev);
        yt_free(root);
        return NULL;
    }
    yaml_event_delete(&ev);
    return root;
}

FILE *yt_open_regular(const char *path, yt_error *err)
{
    struct stat st;
    /* stat first, so that a FIFO or a device is not even opened (opening a FIFO to read waits
     * for a writer); then open without waiting and look again at what was opened (the path
     * may have changed in between) */
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) goto not_regular;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        yt_fail(err, "%s: cannot read: %s", path, strerror(errno));
        return NULL;
    }
    if (fstat(fd, &st) || !S_ISREG(st.st_mode)) {
        close(fd);
        goto not_regular;
    }
    int fl = fcntl(fd, F_GETFL);
    FILE *f = fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) < 0 ? NULL : fdopen(fd, "rb");
    if (!f) {
        yt_fail(err, "%s: cannot read: %s", path, strerror(errno));
        close(fd);
    }
    return f;
not_regular:
    yt_fail(err, "%s: cannot read: %s", path,
            S_ISDIR(st.st_mode) ? "it is a folder"
                                : "not a regular file (a FIFO, a device or a socket: refused before it is read)");
    return NULL;
}

ynode *yt_parse_file(const char *path, yt_error *err)
{
    FILE *f = yt_open_regular(path, err);
    if (!f) return NULL;
    pstate ps = { .origin = path, .line_offset = 0, .err = err, .in = f };
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && st.st_size > YT_MAX_BYTES) {
        yt_fail(err, "%s: %lld bytes, larger than a parameter file may be (at most %d bytes)", path,
                (long long)st.st_size, YT_MAX_BYTES);
        fclose(f);
        return NULL;
    }
    if (!yaml_parser_initialize(&ps.parser)) {
        fclose(f);
        return out_of_memory(err);
    }
    yaml_parser_set_input(&ps.parser, read_limited, &ps);
    ynode *root = parse_stream(&ps);
    yaml_parser_delete(&ps.parser);
    fclose(f);
    return root;
}

ynode *yt_parse_string(const char *text, const char *origin, int line, yt_error *err)
{
    pstate ps = { .origin = origin, .line_offset = line > 0 ? line - 1 : 0, .err = err };
    if (strlen(text) > YT_MAX_BYTES) {
        too_large(&ps);
        return NULL;
    }
    if (!yaml_parser_initialize(&ps.parser)) return out_of_memory(err);
    yaml_parser_set_input_string(&ps.parser, (const unsigned char *)text, strlen(text));
    ynode *root = parse_stream(&ps);
    yaml_parser_delete(&ps.parser);
    return root;
}

/* ---- merging and paths ------------------------------------------------------------------ */

int yt_merge(ynode *dst, ynode *src)
{
    if (dst->kind != YT_MAP || src->kind != YT_MAP) return 0;
    int rc = 0;
    for (size_t i = 0; i < src->n && !rc; i++) {
        ynode *sv = src->items[i];
        src->items[i] = NULL;
        int at = yt_index(dst, src->keys[i]); /* dst's index: constant time per key */
        if (at >= 0) {
            ynode *dv = dst->items[at];
            if (dv->kind == YT_MAP && sv->kind == YT_MAP) rc = yt_merge(dv, sv); /* consumes sv */
            else {
                yt_free(dv);
                dst->items[at] = sv;
            }
        } else if (grow(dst)) { /* a new key, at the end, as yt_map_put adds it */
            yt_free(sv);
            rc = -1;
        } else {
            map_append(dst, src->keys[i], sv->line, sv); /* dst takes src's text of the key over */
            src->keys[i] = NULL;
        }
    }
    yt_free(src); /* with what a failure left unmerged */
    return rc;
}

/* A list index in a path: decimal digits only, as written (no sign, space or leading zero,
 * which strtol would let through: "neurons.tau. 1" is not neurons.tau.1). */
static int is_index(const char *s, long *out)
{
    size_t n = strspn(s, "0123456789");
    if (n == 0 || s[n] || n > 9 || (s[0] == '0' && n > 1)) return 0;
    *out = strtol(s, NULL, 10);
    return 1;
}

ynode *yt_find_path(ynode *root, const char *path)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", path);
    ynode *cur = root;
    char *save = NULL;
    for (char *part = strtok_r(buf, ".", &save); part && cur; part = strtok_r(NULL, ".", &save)) {
        long idx;
        if (cur->kind == YT_MAP) cur = yt_get(cur, part);
        else if (cur->kind == YT_SEQ && is_index(part, &idx))
            cur = (size_t)idx < cur->n ? cur->items[idx] : NULL;
        else cur = NULL;
    }
    return cur;
}

int yt_set_path(ynode *root, const char *path, ynode *value, yt_error *err)
{
    char buf[512];
    if (!value) { /* a value that could not be made */
        out_of_memory(err);
        return -1;
    }
    if (strlen(path) >= sizeof buf || !*path || path[0] == '.' || strstr(path, "..") ||
        path[strlen(path) - 1] == '.') {
        yt_fail(err, "--set %s: not a valid parameter path (write it as a.b.c)", path);
        yt_free(value);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", path);
    ynode *cur = root;
    char *save = NULL;
    char *part = strtok_r(buf, ".", &save);
    for (;;) {
        char *next = strtok_r(NULL, ".", &save);
        long idx;
        if (cur->kind == YT_MAP) {
            yn_kind k = yt_index(cur, part) < 0 ? yn_pyyaml_kind(part) : YN_STR;
            if (k != YN_STR) { /* a key both readers read as text, as in a file */
                yt_fail(err, "--set %s: '%s' is not a key of %s:%d (PyYAML reads it as %s, not as a name)", path, part,
                        cur->file, cur->line, yn_kind_name(k));
                yt_free(value);
                return -1;
            }
            if (!next) {
                if (yt_map_put(cur, part, value)) { out_of_memory(err); return -1; }
                return 0;
            }
            ynode *child = yt_get(cur, part);
            if (!child) {
                child = yt_new_map(value->file, value->line);
                if (yt_map_put(cur, part, child)) {
                    out_of_memory(err);
                    yt_free(value);
                    return -1;
                }
            }
            cur = child;
        } else if (cur->kind == YT_SEQ && is_index(part, &idx)) {
            if ((size_t)idx >= cur->n) {
                yt_fail(err, "--set %s: index %ld is past the end of a list of %zu (%s:%d)", path,
                        idx, cur->n, cur->file, cur->line);
                yt_free(value);
                return -1;
            }
            if (!next) {
                yt_free(cur->items[idx]);
                cur->items[idx] = value;
                return 0;
            }
            cur = cur->items[idx];
        } else if (cur->kind == YT_SEQ) {
            yt_fail(err, "--set %s: '%s' is not an index of the list at %s:%d (an index is written 0, 1, 2, ...)",
                    path, part, cur->file, cur->line);
            yt_free(value);
            return -1;
        } else {
            yt_fail(err, "--set %s: '%s' cannot be entered: %s:%d holds %s there", path, part,
                    cur->file, cur->line, "a single value");
            yt_free(value);
            return -1;
        }
        part = next;
    }
}

/* ---- emitting --------------------------------------------------------------------------- */

static int all_scalars(const ynode *n)
{
    for (size_t i = 0; i < n->n; i++)
        if (n->items[i]->kind != YT_SCALAR) return 0;
    return 1;
}

static int flowable(const ynode *n)
{
    if (n->kind == YT_SCALAR) return 1;
    for (size_t i = 0; i < n->n; i++) {
        const ynode *c = n->items[i];
        if (c->kind == YT_MAP) return 0;
        if (c->kind == YT_SEQ && !all_scalars(c)) return 0;
    }
    return 1;
}

/* key: a mapping key, always text (the parser made sure), so it may be quoted without a tag
 * when it cannot be written plain. */
static int emit_scalar(yaml_emitter_t *em, const char *text, int quoted, int flow, int key)
{
    yaml_event_t ev;
    if (!quoted && !*text && flow) text = "~"; /* flow style has no empty plain scalar: null stays null */
    /* libyaml refuses text that is not UTF-8 (a --set path may be) and then leaves ev as it
     * was: emitting it anyway would hand libyaml a stale event */
    if (!yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)text, (int)strlen(text), !quoted,
                                      quoted || key, quoted ? YAML_DOUBLE_QUOTED_SCALAR_STYLE
                                                            : YAML_PLAIN_SCALAR_STYLE))
        return -1;
    return yaml_emitter_emit(em, &ev) ? 0 : -1;
}

static int emit_node(yaml_emitter_t *em, const ynode *n, int sources, int flow, int in_seq)
{
    yaml_event_t ev;
    if (n->kind == YT_SCALAR) return emit_scalar(em, n->text, n->quoted, flow, 0);
    if (n->kind == YT_SEQ) {
        int f = flow || all_scalars(n);
        if (!yaml_sequence_start_event_initialize(&ev, NULL, NULL, 1,
                                                  f ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE) ||
            !yaml_emitter_emit(em, &ev))
            return -1;
        for (size_t i = 0; i < n->n; i++)
            if (emit_node(em, n->items[i], sources, f, 1)) return -1;
        return yaml_sequence_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev) ? 0 : -1;
    }
    int f = flow || (in_seq && flowable(n));
    if (!yaml_mapping_start_event_initialize(&ev, NULL, NULL, 1,
                                             f ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE) ||
        !yaml_emitter_emit(em, &ev))
        return -1;
    for (size_t i = 0; i < n->n; i++) {
        if (!sources && strcmp(n->keys[i], "source") == 0) continue;
        if (emit_scalar(em, n->keys[i], 0, f, 1)) return -1;
        if (emit_node(em, n->items[i], sources, f, 0)) return -1;
    }
    return yaml_mapping_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev) ? 0 : -1;
}

typedef struct {
    char *buf;
    size_t len, cap;
} sbuf;

static int sbuf_write(void *data, unsigned char *buffer, size_t size)
{
    sbuf *s = data;
    char *b = size > SIZE_MAX - 1 - s->len ? NULL : grow_to(s->buf, &s->cap, s->len + size + 1, 1, 4096);
    if (!b) return 0; /* libyaml's emitter then fails, and yt_emit_string returns NULL */
    s->buf = b;
    memcpy(s->buf + s->len, buffer, size);
    s->len += size;
    s->buf[s->len] = 0;
    return 1;
}

static int emit_doc(yaml_emitter_t *em, const ynode *root, int sources)
{
    yaml_event_t ev;
    yaml_emitter_set_width(em, 100);
    yaml_emitter_set_unicode(em, 1);
    if (!yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING) || !yaml_emitter_emit(em, &ev)) return -1;
    if (!yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1) || !yaml_emitter_emit(em, &ev)) return -1;
    if (emit_node(em, root, sources, 0, 0)) return -1;
    if (!yaml_document_end_event_initialize(&ev, 1) || !yaml_emitter_emit(em, &ev)) return -1;
    if (!yaml_stream_end_event_initialize(&ev) || !yaml_emitter_emit(em, &ev)) return -1;
    return yaml_emitter_flush(em) ? 0 : -1;
}

char *yt_emit_string(const ynode *root, int sources, size_t *len)
{
    yaml_emitter_t em;
    sbuf s = { 0 };
    if (!yaml_emitter_initialize(&em)) return NULL;
    yaml_emitter_set_output(&em, sbuf_write, &s);
    int rc = emit_doc(&em, root, sources);
    yaml_emitter_delete(&em);
    if (rc) { free(s.buf); return NULL; }
    if (!s.buf && !sbuf_write(&s, (unsigned char *)"", 0)) return NULL;
    if (len) *len = s.len;
    return s.buf;
}

int yt_emit_file(FILE *f, const ynode *root, int sources)
{
    size_t len;
    char *s = yt_emit_string(root, sources, &len);
    if (!s) return -1;
    int rc = fwrite(s, 1, len, f) == len ? 0 : -1;
    free(s);
    return rc;
}
