/* test_parser.c: parameter files: layering, --set, and the errors for bad input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "groups.h"
#include "helpers.h"
#include "load.h"

#define MODEL "params/models/taga1991.yaml"

/* Layer `text` (as a file) over the 1991 model; expect failure with every needle in err. */
static void expect_error(const char *name, const char *text, const char *n1, const char *n2, const char *n3)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err = { { 0 } };
    const char *path = temp_yaml(name, text);
    const char *files[] = { MODEL, path, NULL };
    int rc = load_params(files, NULL, p, reg, &err);
    CHECK(rc != 0);
    if (n1) CHECK_CONTAINS(err.msg, n1);
    if (n2) CHECK_CONTAINS(err.msg, n2);
    if (n3) CHECK_CONTAINS(err.msg, n3);
    free(p);
    free(reg);
}

static void bad_inputs(void)
{
    expect_error("unknown", "segments:\n  hat:\n    masss: 3\n", "taga-test-unknown.yaml:3", "segments.hat.masss",
                 "unknown key (allowed here: mass length radius com inertia fall_contact)");
    expect_error("type", "neurons:\n  u0: fast\n", "taga-test-type.yaml:2", "neurons.u0", "expected a number, found 'fast'");
    expect_error("mass", "segments: {r_thigh: {mass: -7.0}}\n", "segments.r_thigh.mass", "-7.0 is out of range", "allowed: > 0");
    expect_error("dt", "numerics: {dt: 0}\n", "numerics.dt", "out of range", "> 0");
    expect_error("matrix", "neurons:\n  w0: [[0, 1], [1, 0]]\n", "taga-test-matrix.yaml:2", "neurons.w0",
                 "wrong size: 2 rows, expected 12");
    expect_error("yaml", "neurons: [1, 2\n", "taga-test-yaml.yaml", "malformed YAML", NULL);
    expect_error("body", "corrections:\n  forces:\n    - {segment: foot, at: com, force: [1118, 0], start: 0, duration: 0.065}\n",
                 "taga-test-body.yaml:3", "corrections.forces.0.segment", "unknown segment 'foot' (known: hat, r_thigh");
    expect_error("dup", "run:\n  duration: 1\n  duration: 2\n", "taga-test-dup.yaml:3", "appears twice", NULL);
    expect_error("enum", "world: {gravity: sideways}\n", "world.gravity", "'sideways' is not one of: world|per_body", NULL);
    expect_error("gate", "feedback:\n  - {neuron: rhip_f, gain: 1, feature: const, gate: {contact: middle}}\n",
                 "feedback.0.gate.contact", "'middle' is not one of: right|left", NULL);
}

static void missing_file(void)
{
    yt_error err = { { 0 } };
    char *files[] = { "params/models/no-such-model.yaml" };
    ynode *t = load_layers(1, files, 0, NULL, &err);
    CHECK(t == NULL);
    CHECK_CONTAINS(err.msg, "params/models/no-such-model.yaml: cannot read");
}

static void set_overrides(void)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err = { { 0 } };
    const char *files[] = { MODEL, NULL };
    const char *sets[] = { "neurons.u0=6.25", "muscles.r_ankle_extensor.terms.0.gain=100",
                           "initial.root.position=[0.5, 1.2]", NULL };
    CHECK(load_params(files, sets, p, reg, &err) == 0);
    CHECK_NEAR(p->u0, 6.25, 0);
    CHECK_NEAR(p->root_pos[0], 0.5, 0);
    CHECK_NEAR(p->root_pos[1], 1.2, 0);
    int m = -1;
    for (int i = 0; i < p->nmuscle; i++) if (!strcmp(p->muscle[i].name, "r_ankle_extensor")) m = i;
    CHECK(m >= 0 && p->muscle[m].term[0].gain[0] == 100);
    /* the registry knows every numeric value by its path */
    int found = 0;
    for (size_t i = 0; i < reg->n; i++)
        if (!strcmp(reg->e[i].path, "neurons.u0")) found = reg->e[i].off == offsetof(tg_params, u0);
    CHECK(found);
    const char *bad[] = { "neurons.tau.40=1", NULL };
    CHECK(load_params(files, bad, p, reg, &err) != 0);
    CHECK_CONTAINS(err.msg, "index 40 is past the end of a list of 12");
    const char *bad2[] = { "neurons.u0", NULL };
    CHECK(load_params(files, bad2, p, reg, &err) != 0);
    CHECK_CONTAINS(err.msg, "expected path=value");
    free(p);
    free(reg);
}

static void layering_and_hash(void)
{
    yt_error err = { { 0 } };
    const char *over = temp_yaml("over", "neurons: {u0: 7.0}\nrun: {duration: 3.0}\n");
    char *files[] = { MODEL, (char *)over };
    ynode *a = load_layers(2, files, 0, NULL, &err);
    char *sets[] = { "neurons.u0=7.0", "run.duration=3.0" };
    ynode *b = load_layers(1, files, 2, sets, &err);
    CHECK(a && b);
    char ha[65], hb[65], hc[65];
    tree_hash(a, NULL, ha);
    tree_hash(b, NULL, hb);
    CHECK(strcmp(ha, hb) == 0); /* the same values give the same hash, however layered */
    ynode *c = load_layers(1, files, 0, NULL, &err);
    tree_hash(c, NULL, hc);
    CHECK(strcmp(ha, hc) != 0);
    /* a source changes nothing that runs, so it does not change the hash */
    char *sets2[] = { "neurons.u0=7.0", "run.duration=3.0", "world.source=choice: changed" };
    ynode *d = load_layers(1, files, 3, sets2, &err);
    char hd[65];
    tree_hash(d, NULL, hd);
    CHECK(strcmp(ha, hd) == 0);
    yt_free(a);
    yt_free(b);
    yt_free(c);
    yt_free(d);
}

static void set_blocks(void)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err = { { 0 } };
    /* a later layer's set block acts on the merged tree */
    const char *layer = temp_yaml("setblock", "set:\n  source: \"choice: test\"\n  feedback.2.gain: 9.5\n  neurons.u0: 6.0\n");
    const char *files[] = { MODEL, layer, NULL };
    CHECK(load_params(files, NULL, p, reg, &err) == 0);
    CHECK_NEAR(p->feed[2].gain, 9.5, 0);
    CHECK_NEAR(p->u0, 6.0, 0);
    /* a first file that extends the model: its own values, then its set block */
    char text[512];
    char cwd[256];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(text, sizeof text, "extends: %s/%s\nneurons: {u0: 4.0}\nset: {neurons.tau.0: 0.07}\n", cwd, MODEL);
    const char *ext = temp_yaml("extends", text);
    const char *files2[] = { ext, NULL };
    CHECK(load_params(files2, NULL, p, reg, &err) == 0);
    CHECK_NEAR(p->u0, 4.0, 0);
    CHECK_NEAR(p->tau[0], 0.07, 0);
    CHECK_NEAR(p->tau[1], 0.05, 0);
    const char *bad = temp_yaml("badset", "set:\n  feedback.999.gain: 1\n");
    const char *files3[] = { MODEL, bad, NULL };
    CHECK(load_params(files3, NULL, p, reg, &err) != 0);
    CHECK_CONTAINS(err.msg, "taga-test-badset.yaml:2: set:");
    CHECK_CONTAINS(err.msg, "index 999 is past the end");
    free(p);
    free(reg);
}

/* A mapping's key index (ytree.c) answers as a search key by key would, through every change. */
static int index_agrees(const ynode *m)
{
    for (size_t i = 0; i < m->n; i++)
        if (yt_index(m, m->keys[i]) != (int)i) return 0;
    return yt_index(m, "absent") == -1;
}

static void key_index(void)
{
    ynode *m = yt_new_map("t", 1), *o = yt_new_map("u", 1);
    char k[32];
    for (int i = 0; i < 100; i++) {
        snprintf(k, sizeof k, "k%d", i);
        CHECK(yt_map_put(m, k, yt_new_scalar("1", "t", i)) == 0);
        if (i < 50) { snprintf(k, sizeof k, "k%d", 2 * i); CHECK(yt_map_put(o, k, yt_new_scalar("2", "u", i)) == 0); }
        else { snprintf(k, sizeof k, "n%d", i); CHECK(yt_map_put(o, k, yt_new_scalar("3", "u", i)) == 0); }
    }
    CHECK(m->n == 100 && m->index != NULL && index_agrees(m));
    CHECK(yt_map_put(m, "k7", yt_new_scalar("x", "t", 1)) == 0 && m->n == 100); /* replaced, not added */
    CHECK(yt_remove(m, "k3") == 1 && m->n == 99 && yt_index(m, "k3") == -1 && index_agrees(m));
    for (int i = 0; i < 95; i++) { snprintf(k, sizeof k, "k%d", i); yt_remove(m, k); }
    CHECK(m->n == 5 && m->index == NULL && index_agrees(m)); /* below YT_INDEX_MIN: searched */
    ynode *c = yt_clone(o);
    CHECK(c && c->n == 100 && c->index != NULL && index_agrees(c));
    CHECK(yt_merge(m, c) == 0); /* k95..k99 and 100 keys, k96 and k98 among them */
    CHECK(m->n == 103 && index_agrees(m) && yt_index(m, "n77") >= 0 && yt_index(m, "k98") >= 0);
    yt_free(m);
    yt_free(o);
}

/* The hash of files[0..n) as loaded, or "" with err (the caller's buffer out). */
static void hash_of(int n, char **files, char out[65], yt_error *err)
{
    out[0] = 0;
    ynode *t = load_layers(n, files, 0, NULL, err);
    if (t) tree_hash(t, NULL, out);
    yt_free(t);
}

/* path's text written as a file (0) or -1. */
static int write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fputs(text, f);
    return fclose(f);
}

/* A scenario alone (no model: block, no extends:) runs on the default walker, the model
 * params/walker.yaml extends: the same parameters as that model named first; a model named first
 * is the one run; a missing or wrong walker file is refused, saying what happened. */
static void default_walker(void)
{
    yt_error err = { { 0 } };
    ynode *w = yt_parse_file("params/" LOAD_WALKER_FILE, &err);
    CHECK(w != NULL);
    ynode *ext = w ? yt_get(w, "extends") : NULL;
    CHECK(ext != NULL && ext->kind == YT_SCALAR);
    if (!ext) { yt_free(w); return; }
    char walker[512];
    snprintf(walker, sizeof walker, "params/%s", ext->text);
    yt_free(w);
    char *scen = "params/thesis/steady.yaml";
    char alone[65], named[65], other[65];
    char *f1[] = { scen };
    char *f2[] = { walker, scen };
    char *f3[] = { MODEL, scen };
    hash_of(1, f1, alone, &err);
    CHECK(alone[0]);
    hash_of(2, f2, named, &err);
    CHECK(named[0] && !strcmp(alone, named));
    hash_of(2, f3, other, &err);
    CHECK(other[0] && strcmp(alone, other));
    ynode *t = load_layers(2, f3, 0, NULL, &err);
    ynode *m = t ? yt_get(t, "model") : NULL;
    ynode *name = m ? yt_get(m, "name") : NULL;
    CHECK(name && !strcmp(name->text, "taga1991"));
    yt_free(t);

    /* a scenario in a folder with no walker.yaml above it */
    char dir[256], sub[300], sfile[350], wfile[350], mfile[350], text[4300], cwd[4096];
    snprintf(dir, sizeof dir, "%s/taga-test-walkerXXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    CHECK(mkdtemp(dir) != NULL);
    snprintf(sub, sizeof sub, "%s/scenarios", dir);
    snprintf(sfile, sizeof sfile, "%s/x.yaml", sub);
    snprintf(wfile, sizeof wfile, "%s/" LOAD_WALKER_FILE, dir);
    snprintf(mfile, sizeof mfile, "%s/m.yaml", sub);
    CHECK(mkdir(sub, 0700) == 0);
    CHECK(write_file(sfile, "run: {duration: 1.0}\n") == 0);
    char *fs[] = { sfile };
    CHECK(load_layers(1, fs, 0, NULL, &err) == NULL);
    CHECK_CONTAINS(err.msg, "x.yaml: names no model (no `model:` block, no `extends:`), so it runs on the default walker");
    CHECK_CONTAINS(err.msg, "/" LOAD_WALKER_FILE ": cannot read");
    CHECK_CONTAINS(err.msg, "or name a model first: taga run MODEL");
    /* a first file with a model: block is a model: no walker is looked for */
    CHECK(write_file(mfile, "model: {name: m}\n") == 0);
    char *fm[] = { mfile };
    ynode *mt = load_layers(1, fm, 0, NULL, &err);
    CHECK(mt != NULL);
    yt_free(mt);
    /* the walker file holds only extends: */
    CHECK(write_file(wfile, "extends: x.yaml\nworld: {g: 1.0}\n") == 0);
    CHECK(load_layers(1, fs, 0, NULL, &err) == NULL);
    CHECK_CONTAINS(err.msg, LOAD_WALKER_FILE ":2: world: the default walker file holds only `extends: MODEL`");
    CHECK(write_file(wfile, "# nothing\n") == 0);
    CHECK(load_layers(1, fs, 0, NULL, &err) == NULL);
    CHECK_CONTAINS(err.msg, ": extends: missing (required) (the default walker file names the model");
    CHECK(write_file(wfile, "extends: no-such-model.yaml\n") == 0);
    CHECK(load_layers(1, fs, 0, NULL, &err) == NULL);
    CHECK_CONTAINS(err.msg, "no-such-model.yaml: cannot read");
    CHECK_CONTAINS(err.msg, LOAD_WALKER_FILE ":1, the default walker of");
    /* and with a walker there, the scenario runs on it, its set block applied after */
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(text, sizeof text, "extends: %s/%s\n", cwd, MODEL);
    CHECK(write_file(wfile, text) == 0);
    CHECK(write_file(sfile, "run: {duration: 1.0}\nset: {neurons.u0: 6.5}\n") == 0);
    t = load_layers(1, fs, 0, NULL, &err);
    CHECK(t != NULL);
    m = t ? yt_get(t, "model") : NULL;
    name = m ? yt_get(m, "name") : NULL;
    CHECK(name && !strcmp(name->text, "taga1991"));
    ynode *nu = t ? yt_get(t, "neurons") : NULL;
    ynode *u0 = nu ? yt_get(nu, "u0") : NULL;
    CHECK(u0 && !strcmp(u0->text, "6.5"));
    yt_free(t);
    unlink(sfile);
    unlink(mfile);
    unlink(wfile);
    rmdir(sub);
    rmdir(dir);
}

/* The groups text parsed into g (0) or -1. */
static int groups_of(const char *text, tg_groups *g)
{
    yt_error err = { { 0 } };
    ynode *t = yt_parse_string(text, "groups.yaml", 1, &err);
    int rc = t ? groups_from_tree(t, g, &err) : -1;
    yt_free(t);
    return rc;
}

/* A run's hash holds the paths of the groups its changes name, and only theirs; the resolved
 * file carries them as its own `groups:` block, which a load reads in place of a groups file. */
static void groups_in_hash_and_resolved_block(void)
{
    tg_groups *a = calloc(4, sizeof *a), *b = a + 1, *c = a + 2, *back = a + 3;
    CHECK(a != NULL);
    if (!a) return;
    CHECK(!groups_of("groups:\n  g1: {paths: [neurons.u0], meaning: one}\n  g2: {paths: [neurons.tau], meaning: two}\n", a));
    CHECK(!groups_of("groups:\n  g1: {paths: [neurons.u0, neurons.tau], meaning: one}\n"
                     "  g2: {paths: [neurons.tau], meaning: two}\n", b)); /* g1 edited */
    CHECK(!groups_of("groups:\n  g1: {paths: [neurons.u0], meaning: one}\n  g2: {paths: [neurons.b], meaning: two}\n", c));
    yt_error err = { { 0 } };
    ynode *t = yt_parse_string("schedule:\n  - {action: scale, group: g1, factor: 1.1}\n", "s.yaml", 1, &err);
    ynode *u = yt_parse_string("schedule:\n  - {action: scale, path: neurons.u0, factor: 1.1}\n", "s.yaml", 1, &err);
    CHECK(t && u);
    if (!t || !u) { yt_free(t); yt_free(u); free(a); return; }
    char ha[65], hb[65], hc[65], hn[65], ua[65], un[65];
    CHECK(!tree_hash(t, a, ha) && !tree_hash(t, b, hb) && !tree_hash(t, c, hc) && !tree_hash(t, NULL, hn));
    CHECK(strcmp(ha, hb) != 0); /* the named group's paths edited: another run */
    CHECK(strcmp(ha, hc) == 0); /* another group's: the same run */
    CHECK(strcmp(ha, hn) != 0);
    CHECK(!tree_hash(u, a, ua) && !tree_hash(u, NULL, un) && strcmp(ua, un) == 0); /* names none: its text alone */
    ynode *blk = (ynode *)1;
    CHECK(load_groups_block(u, a, &blk) == 0 && blk == NULL);
    CHECK(load_groups_block(t, a, &blk) == 0 && blk && blk->n == 1 && !strcmp(blk->keys[0], "g1"));
    ynode *r = yt_clone(t);
    CHECK(r && blk && !yt_map_put(r, "groups", blk));
    load_files read = { 0 };
    CHECK(r && !load_groups(&read, r, back, &err));
    CHECK(back->n == 1 && !strcmp(back->g[0].name, "g1") && back->g[0].npath == 1 &&
          !strcmp(back->g[0].path[0], "neurons.u0") && !strcmp(back->g[0].meaning, "one"));
    CHECK(r && !yt_get(r, "groups")); /* read, then taken out of the tree it binds */
    char hr[65];
    CHECK(r && !tree_hash(r, back, hr) && strcmp(hr, ha) == 0); /* the resolved file: the run's own hash */
    yt_free(r);
    /* a damaged block is refused as a groups file's would be, naming its key */
    ynode *bad = yt_parse_string("groups:\n  g1: {paths: [], meaning: one}\n", "resolved.yaml", 1, &err);
    CHECK(bad && load_groups(&read, bad, back, &err) == -1 && strstr(err.msg, "groups.g1.paths") &&
          strstr(err.msg, "resolved.yaml:2"));
    yt_free(bad);
    load_files_free(&read);
    yt_free(t);
    yt_free(u);
    free(a);
}

void tests_parser(void)
{
    run_test("parser: key index of a mapping", key_index);
    run_test("parser: set blocks and extends", set_blocks);
    run_test("parser: bad input messages", bad_inputs);
    run_test("parser: missing file", missing_file);
    run_test("parser: a scenario alone runs on the default walker", default_walker);
    run_test("parser: --set overrides", set_overrides);
    run_test("parser: layering and hash", layering_and_hash);
    run_test("parser: a change's groups in the hash and the resolved file", groups_in_hash_and_resolved_block);
}
