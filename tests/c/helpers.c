/* helpers.c: loading parameters in the C unit tests. */
#include "helpers.h"

#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "groups.h"
#include "load.h"

int load_params(const char *const *files, const char *const *sets, tg_params *p, tg_registry *reg,
                yt_error *err)
{
    int nf = 0, ns = 0;
    while (files[nf]) nf++;
    while (sets && sets[ns]) ns++;
    load_files read = { 0 };
    tg_groups *groups = calloc(1, sizeof *groups);
    ynode *root = groups ? load_layers_read(nf, (char *const *)files, ns, (char *const *)sets, &read, err) : NULL;
    /* the model's groups file, as taga reads it (load.h) */
    int rc = root && !load_groups(&read, root, groups, err) ? params_bind(root, groups, p, reg, err) : -1;
    load_files_free(&read);
    yt_free(root);
    free(groups);
    return rc;
}

tg_params *load_model(const char *file, const char *const *sets)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err;
    const char *files[] = { file, NULL };
    int rc = p && reg ? load_params(files, sets, p, reg, &err) : -1;
    if (rc && p && reg) fprintf(stderr, "%s\n", err.msg);
    CHECK(rc == 0);
    free(reg);
    return p;
}

const char *temp_yaml(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s/taga-test-%s.yaml", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}
