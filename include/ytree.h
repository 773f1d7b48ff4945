/* ytree: a small document tree over libyaml, with file and line for every node.
 *
 * Parameter files are read into this tree, layered (model, scenarios, --set), then bound to
 * the typed parameters in params.c. The tree keeps every scalar as the text it was written
 * with, so that the resolved file written after a run reproduces the run bit for bit.
 */
#ifndef TAGA_YTREE_H
#define TAGA_YTREE_H

#include <stddef.h>
#include <stdio.h>

typedef enum { YT_SCALAR, YT_SEQ, YT_MAP } yt_kind;

typedef struct ynode {
    yt_kind kind;
    char *text;         /* scalar text (YT_SCALAR) */
    int quoted;         /* scalar was written quoted: always a string */
    char *file;         /* where the node was written */
    int line;           /* 1-based */
    size_t n, cap;      /* children */
    char **keys;        /* YT_MAP: key of each child */
    int *key_lines;     /* YT_MAP: line of each key */
    struct ynode **items;
    struct yt_keyindex *index; /* YT_MAP of YT_INDEX_MIN keys or more: its keys hashed, so that
                                * yt_index takes constant time (ytree.c keeps it) */
} ynode;

#define YT_INDEX_MIN 8 /* a mapping with fewer keys is searched key by key */

#define YT_ERR_LEN 1024
/* Limits of a parameter file (or a --set value): its size in bytes and how deep lists and
 * mappings may nest (the tree is built recursively). */
#define YT_MAX_BYTES (1 << 20)
#define YT_MAX_DEPTH 64
typedef struct {
    char msg[YT_ERR_LEN];
} yt_error;

/* path opened to read if it is a regular file; a folder, a FIFO, a device or a socket is
 * refused without reading it (a FIFO without even opening it). NULL with err otherwise. */
FILE *yt_open_regular(const char *path, yt_error *err);

void yt_fail(yt_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Running out of memory is an error like any other: no function here exits or aborts. What
 * returns a node returns NULL, what returns an int returns -1, and what fills err says
 * "out of memory"; the tree handed in stays whole and is still the caller's to free. */

/* Parse one YAML document. Returns NULL and fills err on failure: malformed YAML, more than
 * YT_MAX_BYTES, nesting deeper than YT_MAX_DEPTH, anchors, a tag other than !!str on a value, a mapping
 * key PyYAML would not read as text, or out of memory. A scalar written quoted or tagged !!str
 * is `quoted`. */
ynode *yt_parse_file(const char *path, yt_error *err);
ynode *yt_parse_string(const char *text, const char *origin, int line, yt_error *err);

/* New nodes (NULL when out of memory). */
ynode *yt_new_scalar(const char *text, const char *file, int line);
ynode *yt_new_map(const char *file, int line);
ynode *yt_new_seq(const char *file, int line);
/* Add value (consumed, also on failure; NULL is a failure) under key, replacing an existing
 * key, or at the end of seq: 0, or -1 when out of memory (map or seq unchanged). */
int yt_map_put(ynode *map, const char *key, ynode *value);
int yt_seq_push(ynode *seq, ynode *value);
ynode *yt_clone(const ynode *n); /* NULL when out of memory */
void yt_free(ynode *n);

ynode *yt_get(const ynode *map, const char *key);
int yt_index(const ynode *map, const char *key); /* -1 if absent */
int yt_remove(ynode *map, const char *key);     /* 1 if removed */
int yt_is_null(const ynode *n);

/* Deep merge: mappings merge key by key, anything else replaces. src is consumed. 0, or -1
 * when out of memory: dst then holds what was merged before the failure. */
int yt_merge(ynode *dst, ynode *src);

/* Set a dotted path (a.b.3.c) to value (consumed; NULL, a value that could not be made, is
 * "out of memory"). Missing mapping keys are created; sequence indices must exist. 0, or -1
 * with err. */
int yt_set_path(ynode *root, const char *path, ynode *value, yt_error *err);
/* Find a dotted path; NULL if absent. */
ynode *yt_find_path(ynode *root, const char *path);

/* Emit as YAML. With sources == 0, every `source` key is left out (used for the hash). -1 or
 * NULL when libyaml refuses a text or memory runs out. */
int yt_emit_file(FILE *f, const ynode *root, int sources);
char *yt_emit_string(const ynode *root, int sources, size_t *len);

#endif
