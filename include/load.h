/* load.h: the parameter layers of one run: model file, scenario files, --set (load.c). */
#ifndef TAGA_LOAD_H
#define TAGA_LOAD_H

#include "params.h"
#include "ytree.h"

/* The file naming the default walker, the model a scenario alone runs on. */
#define LOAD_WALKER_FILE "walker.yaml"
/* The robustness groups (groups.h) of a model: this file in the folder above the model file's
 * own (params/groups.yaml for params/models/X.yaml). */
#define LOAD_GROUPS_FILE "groups.yaml"

/* Files are merged in order. A first file with `extends: PATH` is layered on the file it
 * names (relative to its own folder), recursively; in later files `extends` is ignored, so
 * a scenario can be run on another model by naming that model first. A first file that is no
 * model (no `model:` block) and extends none is a scenario alone: it is layered on the default
 * walker, the model that LOAD_WALKER_FILE in the folder above its own names with its only key,
 * `extends:` (params/walker.yaml for params/thesis/X.yaml and params/scenarios/X.yaml). A file may hold a
 * `set:` block of dotted paths and values, applied once that file is merged (this is how one
 * entry of a list is changed). Then each of sets ("path=value", a YAML value) is applied.
 * Returns the merged tree or NULL with err. */
ynode *load_layers(int nfiles, char *const *files, int nsets, char *const *sets, yt_error *err);

/* The files a load read: every file named and every file of the first one's extends chain,
 * each path as it was opened (an extends path joined to its file's folder). */
typedef struct {
    char *text;      /* the n paths, each ending in its NUL, one after the other */
    size_t len, cap; /* bytes of text used and allocated */
    int n;
    char model[4096]; /* the model file: the one the first file's extends chain ends at (for a
                       * scenario alone, the default walker's); "" before a load */
} load_files;
/* load_layers, also adding to *read (caller frees with load_files_free, also after a failure)
 * every file it read. */
ynode *load_layers_read(int nfiles, char *const *files, int nsets, char *const *sets, load_files *read,
                        yt_error *err);
void load_files_free(load_files *r);

/* LOAD_GROUPS_FILE of the model file at model, into out. */
void load_groups_path(char *out, size_t n, const char *model);
/* The groups of a load: the tree's own top-level `groups:` block when it has one (a resolved
 * file's, load_groups_block: read as a groups file's `groups:`, then removed from root), else the
 * LOAD_GROUPS_FILE of the model file the load read (read->model), read, checked and added to
 * read. No block, no model file, no such file: no groups (g->file names the path looked for),
 * and a change that names a group is refused. 0, or -1 with err. */
int load_groups(load_files *read, ynode *root, tg_groups *g, yt_error *err);

/* One "path=value" of --set applied to root (the value is YAML). 0 or -1 with err. */
int load_apply_set(ynode *root, const char *set, yt_error *err);
/* A later layer (consumed: its extends ignored, its set block applied) merged into root. */
int load_merge_layer(ynode *root, ynode *layer, yt_error *err);

/* SHA-256 of the tree without its `source` keys, and of the paths of each group of g (may be
 * NULL) that a change of the tree names, as 64 hex digits: an edit of a group's paths in the
 * groups file changes the hash of every run that scales it, and of no other run. */
int tree_hash(const ynode *root, const tg_groups *g, char out[65]);
/* The groups of g that a change of root names, as a `groups:` block (paths, meaning, a source
 * naming g's file) into *out, NULL when none is named: what params.resolved.yaml carries so that
 * it reproduces its run alone. 0, or -1 when out of memory. */
int load_groups_block(const ynode *root, const tg_groups *g, ynode **out);

#endif
