/* load.h: the parameter layers of one run: model file, scenario files, --set (load.c). */
#ifndef TAGA_LOAD_H
#define TAGA_LOAD_H

#include "ytree.h"

/* The file naming the default walker, the model a scenario alone runs on. */
#define LOAD_WALKER_FILE "walker.yaml"

/* Files are merged in order. A first file with `extends: PATH` is layered on the file it
 * names (relative to its own folder), recursively; in later files `extends` is ignored, so
 * a scenario can be run on another model by naming that model first. A first file that is no
 * model (no `model:` block) and extends none is a scenario alone: it is layered on the default
 * walker, the model that LOAD_WALKER_FILE in the folder above its own names with its only key,
 * `extends:` (params/walker.yaml for params/scenarios/X.yaml). A file may hold a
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
} load_files;
/* load_layers, also adding to *read (caller frees with load_files_free, also after a failure)
 * every file it read. */
ynode *load_layers_read(int nfiles, char *const *files, int nsets, char *const *sets, load_files *read,
                        yt_error *err);
void load_files_free(load_files *r);

/* One "path=value" of --set applied to root (the value is YAML). 0 or -1 with err. */
int load_apply_set(ynode *root, const char *set, yt_error *err);
/* A later layer (consumed: its extends ignored, its set block applied) merged into root. */
int load_merge_layer(ynode *root, ynode *layer, yt_error *err);

/* SHA-256 of the tree without its `source` keys, as 64 hex digits. */
int tree_hash(const ynode *root, char out[65]);

#endif
