/* fuzz_params.c: libFuzzer target for the YAML tree builder, --set parsing and the parameter
 * binding, then the model built in ODE and a few steps (make fuzz FUZZ_S=N, README).
 *
 * An input is zero or more lines `--set PATH=VALUE` followed by a YAML parameter layer. The
 * layer is merged over the 1991 model (TAGA_FUZZ_BASE overrides), the sets are applied, the tree
 * is emitted and read back (the resolved file must reproduce the same tree), bound, and when it
 * binds, built and stepped under the ODE guard. Anything that passes the checks and still makes
 * ODE fail at set-up is a finding: the checks before ODE should have refused it. The binding
 * gives the registry the groups of the model's groups file (params/groups.yaml, as taga reads
 * it); the layer is also read as a groups file itself (groups.c), the seeds holding the real one.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "groups.h"
#include "load.h"
#include "odeguard.h"
#include "params.h"
#include "schedule.h"
#include "sim.h"
#include "ynum.h"
#include "ytree.h"

#include <ode/ode.h>

#define FUZZ_STEPS 20
#define FUZZ_MAX_SETS 8

static ynode *base;
static tg_groups groups;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    dInitODE2(0); /* once for the process, as taga's main does */
    const char *path = getenv("TAGA_FUZZ_BASE") ? getenv("TAGA_FUZZ_BASE") : "params/models/taga1991.yaml";
    yt_error err = { { 0 } };
    char *files[] = { (char *)path };
    load_files read = { 0 };
    base = load_layers_read(1, files, 0, NULL, &read, &err);
    if (base && load_groups(&read, base, &groups, &err)) {
        yt_free(base);
        base = NULL;
    }
    load_files_free(&read);
    if (!base) {
        fprintf(stderr, "fuzz_params: %s\n", err.msg);
        exit(1);
    }
    return 0;
}

/* The same parameters: a plain scalar may come back quoted when both readers read it as text
 * (the emitter quotes plain text that flow style cannot hold, e.g. "a, b"). */
static int differ(const ynode *a, const ynode *b)
{
    fprintf(stderr, "fuzz_params: %s:%d '%s'%s reads back as %s:%d '%s'%s\n", a->file, a->line, a->text ? a->text : "",
            a->quoted ? " (quoted)" : "", b->file, b->line, b->text ? b->text : "", b->quoted ? " (quoted)" : "");
    return 0;
}

static int same_tree(const ynode *a, const ynode *b)
{
    if (a->kind != b->kind || a->n != b->n) return differ(a, b);
    if (a->kind == YT_SCALAR) {
        if (yt_is_null(a) && yt_is_null(b)) return 1; /* an empty value is written ~ in flow style */
        if (strcmp(a->text, b->text)) return differ(a, b);
        double v;
        if (a->quoted == b->quoted || (yn_pyyaml_kind(a->text) == YN_STR && yn_number(a->text, &v, NULL, 0))) return 1;
        return differ(a, b);
    }
    for (size_t i = 0; i < a->n; i++) {
        if (a->kind == YT_MAP && strcmp(a->keys[i], b->keys[i])) return differ(a, b);
        if (!same_tree(a->items[i], b->items[i])) return 0;
    }
    return 1;
}

static void roundtrip(const ynode *root)
{
    size_t la;
    char *a = yt_emit_string(root, 1, &la);
    if (!a) return;
    yt_error err = { { 0 } };
    ynode *back = yt_parse_string(a, "emitted", 1, &err);
    if (!back) {
        fprintf(stderr, "fuzz_params: the emitted tree does not read back: %s\n", err.msg);
        abort();
    }
    if (!same_tree(root, back)) {
        fprintf(stderr, "fuzz_params: the emitted tree reads back differently\n");
        abort();
    }
    free(a);
    yt_free(back);
}

/* The groups block a run writes into its resolved file (load_groups_block), read back as taga
 * reads that file: the same groups, and the same hash, or the resolved file is another run. */
static void resolved_groups(const ynode *root, const tg_groups *g, const char hash[65])
{
    static tg_groups back;
    ynode *block = NULL, *copy = yt_clone(root);
    if (!copy || load_groups_block(root, g, &block) || !block) {
        yt_free(block);
        yt_free(copy);
        return; /* out of memory, or no group named */
    }
    yt_error err = { { 0 } };
    load_files none = { 0 };
    char again[65];
    size_t len;
    char *text = yt_map_put(copy, "groups", block) ? NULL : yt_emit_string(copy, 1, &len); /* as written */
    ynode *file = text ? yt_parse_string(text, "params.resolved.yaml", 1, &err) : NULL;
    if (text && (!file || load_groups(&none, file, &back, &err) || tree_hash(file, &back, again) || strcmp(again, hash))) {
        fprintf(stderr, "fuzz_params: the resolved file's groups give another run: %s\n", err.msg);
        abort();
    }
    load_files_free(&none);
    yt_free(file);
    free(text);
    yt_free(copy);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    char *sets[FUZZ_MAX_SETS];
    int nsets = 0;
    char *rest = text;
    while (nsets < FUZZ_MAX_SETS && !strncmp(rest, "--set ", 6)) {
        char *nl = strchr(rest, '\n');
        sets[nsets++] = rest + 6;
        if (!nl) { rest += strlen(rest); break; }
        *nl = 0;
        rest = nl + 1;
    }
    yt_error err = { { 0 } };
    ynode *as_groups = yt_parse_string(rest, "groups.yaml", 1, &err);
    if (as_groups) {
        static tg_groups g;
        if (groups_from_tree(as_groups, &g, &err) == 0) {
            char names[600];
            groups_names(&g, names, sizeof names);
            for (int k = 0; k < g.n; k++) /* every path of a group is covered by the group */
                for (int i = 0; i < g.g[k].npath; i++)
                    if (!(groups_mask(&g, g.g[k].path[i]) & (1u << k))) {
                        fprintf(stderr, "fuzz_params: groups.%s: its path '%s' is not in the group\n", g.g[k].name,
                                g.g[k].path[i]);
                        abort();
                    }
        }
        yt_free(as_groups);
    }
    ynode *root = yt_clone(base);
    ynode *layer = yt_parse_string(rest, "fuzz.yaml", 1, &err);
    int ok = layer && load_merge_layer(root, layer, &err) == 0;
    for (int i = 0; ok && i < nsets; i++) ok = load_apply_set(root, sets[i], &err) == 0;
    /* a layer's own `groups:` block stands for the groups file, as in taga (load_groups) */
    static tg_groups own;
    const tg_groups *gs = &groups;
    if (ok && yt_get(root, "groups")) {
        load_files none = { 0 };
        ok = load_groups(&none, root, &own, &err) == 0;
        load_files_free(&none);
        gs = &own;
    }
    if (ok) {
        roundtrip(root);
        char hash[65];
        tree_hash(root, gs, hash);
        resolved_groups(root, gs, hash);
        tg_params *p = calloc(1, sizeof *p);
        tg_registry *reg = calloc(1, sizeof *reg);
        if (p && reg && params_bind(root, gs, p, reg, &err) == 0 && schedule_check_values(root, p, reg, &err) == 0) {
            tg_sim *s = odeguard_create(p, reg, &err);
            if (!s && strstr(err.msg, "ODE refused")) {
                fprintf(stderr, "fuzz_params: passed the checks, then %s\n", err.msg);
                abort();
            }
            for (int i = 0; s && i < FUZZ_STEPS; i++)
                if (odeguard_step(s)) break;
            sim_destroy(s);
        }
        free(p);
        free(reg);
    }
    yt_free(root);
    free(text);
    return 0;
}
