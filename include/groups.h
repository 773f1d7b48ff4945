/* groups.h: the robustness groups, read from a groups file (params/groups.yaml, groups.c).
 *
 * A group names the numbers a scheduled `set` or `scale` with `group:` changes (thesis 4.7's
 * five, and any other). Each is a list of parameter paths, the same dotted paths a change's
 * `path:` takes (a path names its number or every number under it), where `*` stands for any
 * one name or index (impedance.*.k: every impedance row's k). The reader gives every registry
 * entry the bit set of the groups whose paths cover it (group k is bit 1 << k, in the file's
 * order); a change's group name is checked against the file.
 *
 * The file a run reads is LOAD_GROUPS_FILE in the folder above its model file's own
 * (load_groups_path, load.h): params/groups.yaml for every model of params/models/.
 */
#ifndef TAGA_GROUPS_H
#define TAGA_GROUPS_H

#include <stddef.h>

#include "params.h"
#include "ytree.h"

#define TG_MAX_GROUPS 32      /* the bits of a change's group and of a registry entry's */
#define TG_MAX_GROUP_PATHS 16 /* paths of one group */
#define TG_GROUP_PATH 96      /* a path's length, as a registry entry's (tg_reg_entry.path) */
#define TG_GROUP_MEANING 200  /* a meaning's length */

typedef struct {
    char name[TG_NAME];
    int npath;
    char path[TG_MAX_GROUP_PATHS][TG_GROUP_PATH];
    char meaning[TG_GROUP_MEANING];
} tg_group;

struct tg_groups { /* tg_groups (params.h) */
    int n;
    tg_group g[TG_MAX_GROUPS];
    char file[512]; /* the file read, or looked for when there is none; "" when not known */
    char origin[640]; /* the source a resolved file's groups block gives them (load_groups_block) */
};

/* Read and check the groups file at path into g. 0, or -1 with err (file:line: key: problem,
 * allowed). */
int groups_read(const char *path, tg_groups *g, yt_error *err);
/* The same from a parsed tree (its nodes name the file and lines). */
int groups_from_tree(const ynode *root, tg_groups *g, yt_error *err);
/* No groups, the file looked for (for the message of a change that names one). */
void groups_none(tg_groups *g, const char *looked_for);

/* The index of the group called name, or -1. */
int groups_find(const tg_groups *g, const char *name);
/* The bit set of the groups whose paths cover the registry path (0 when g is NULL). */
unsigned groups_mask(const tg_groups *g, const char *path);
/* The names of the groups, "a, b, c" (or "none: ..." when there are none), into out. */
void groups_names(const tg_groups *g, char *out, size_t n);

#endif
