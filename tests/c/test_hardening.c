/* test_hardening.c: the ODE guard, the tree builder's limits and the one number syntax. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "check.h"
#include "helpers.h"
#include "odeguard.h"
#include "outcome.h"
#include "summary.h"
#include "ynum.h"
#include "ytree.h"

#define MODEL "params/models/taga1991.yaml"

static void bad_mass(void *arg)
{
    dBodyID b = arg;
    dMass m;
    dMassSetZero(&m); /* mass 0: ODE's debug handler, then abort() without the guard */
    dBodySetMass(b, &m);
}

static void guard_call(void)
{
    dInitODE2(0);
    dWorldID w = dWorldCreate();
    dBodyID b = dBodyCreate(w);
    char msg[160] = "";
    CHECK(odeguard_call(bad_mass, b, msg, sizeof msg) == -1);
    CHECK(msg[0] != 0);
    /* ODE is still usable after leaving it through the guard */
    dMass m;
    dMassSetSphereTotal(&m, 1.0, 0.1);
    dBodySetMass(b, &m);
    dBodyGetMass(b, &m);
    CHECK_NEAR(m.mass, 1.0, 0);
    dWorldDestroy(w);
    dCloseODE();
}

/* A change that empties a body of its mass mid-run, past the check at load (as a bug would):
 * ODE fails inside the step and the run ends as exploded with ODE's message. */
static void guard_step(void)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err = { { 0 } };
    const char *files[] = { MODEL, "params/thesis/added-weight.yaml", NULL };
    const char *sets[] = { "schedule.0.segment=hat", "schedule.0.at.time=0.001", NULL };
    CHECK(load_params(files, sets, p, reg, &err) == 0);
    p->sched[0].value = -2 * p->seg[0].mass;
    tg_sim *s = odeguard_create(p, reg, &err);
    CHECK(s != NULL);
    int done = 0;
    for (int i = 0; s && i < 100 && !done; i++) done = odeguard_step(s);
    CHECK(done == 1);
    if (s) {
        CHECK(s->exploded);
        CHECK(s->nev > 0 && !strcmp(s->ev[s->nev - 1].kind, "exploded"));
        if (s->nev > 0) CHECK_CONTAINS(s->ev[s->nev - 1].detail, "ODE: ");
        if (s->nev > 0) CHECK_CONTAINS(s->ev[s->nev - 1].detail, "failed in dBodySetMass()"); /* ODE's message, whole */
        outcome_finish(s);
        json_t *sum = summary_json(s);
        CHECK(!strcmp(json_string_value(json_object_get(sum, "outcome")), "exploded"));
        const char *why = json_string_value(json_object_get(json_object_get(sum, "explosion"), "reason"));
        CHECK(why && strstr(why, "ODE: "));
        json_decref(sum);
        sim_destroy(s);
    }
    free(p);
    free(reg);
}

static char *nested(int depth, const char *open, const char *close)
{
    size_t lo = strlen(open), lc = strlen(close);
    char *t = malloc(depth * (lo + lc) + 8);
    char *q = t;
    for (int i = 0; i < depth; i++) { memcpy(q, open, lo); q += lo; }
    *q++ = '1';
    for (int i = 0; i < depth; i++) { memcpy(q, close, lc); q += lc; }
    *q = 0;
    return t;
}

static void tree_limits(void)
{
    yt_error err = { { 0 } };
    char *ok = nested(YT_MAX_DEPTH, "[", "]");
    ynode *n = yt_parse_string(ok, "ok", 1, &err);
    CHECK(n != NULL);
    yt_free(n);
    free(ok);
    static const char *const kinds[][2] = { { "[", "]" }, { "{a: ", "}" } };
    for (int k = 0; k < 2; k++) {
        char *deep = nested(30000, kinds[k][0], kinds[k][1]);
        n = yt_parse_string(deep, "deep", 1, &err);
        CHECK(n == NULL);
        CHECK_CONTAINS(err.msg, "nest more than 64 levels");
        free(deep);
    }
    /* the size limit: a file larger than YT_MAX_BYTES is refused before it is read */
    const char *path = temp_yaml("big", "a: 1\n");
    FILE *f = fopen(path, "a");
    for (int i = 0; f && i < (YT_MAX_BYTES / 16) + 10; i++) fputs("# padding......\n", f);
    if (f) fclose(f);
    n = yt_parse_file(path, &err);
    CHECK(n == NULL);
    CHECK_CONTAINS(err.msg, "larger than a parameter file may be (at most 1048576 bytes)");
    unlink(path);
    /* tags: !!str makes text, others are refused; keys PyYAML would not read as text */
    n = yt_parse_string("a: !!str 2\n", "t", 1, &err);
    CHECK(n && yt_get(n, "a")->quoted);
    yt_free(n);
    CHECK(yt_parse_string("a: !!float 2\n", "t", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "YAML tag 'tag:yaml.org,2002:float' is not supported");
    /* !!map and !!seq were once let through; !!str (and the emitter's !) only on a single value */
    CHECK(yt_parse_string("a: 1\nb: !!map {c: 1}\n", "t.yaml", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "t.yaml:2: YAML tag 'tag:yaml.org,2002:map' is not supported");
    CHECK(yt_parse_string("b: !!seq [1]\n", "t.yaml", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "t.yaml:1: YAML tag 'tag:yaml.org,2002:seq' is not supported");
    CHECK(yt_parse_string("!!map\nb: 1\n", "t.yaml", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "t.yaml:1: YAML tag 'tag:yaml.org,2002:map'");
    CHECK(yt_parse_string("b: !!str [1]\n", "t.yaml", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "YAML tag 'tag:yaml.org,2002:str' is not supported");
    n = yt_parse_string("b: ! 2\n", "t.yaml", 1, &err);
    CHECK(n && yt_get(n, "b")->quoted);
    yt_free(n);
    CHECK(yt_parse_string("b: ! {c: 1}\n", "t.yaml", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "t.yaml:1: YAML tag '!' is not supported");
    CHECK(yt_parse_string("on: 2\n", "t", 1, &err) == NULL);
    CHECK_CONTAINS(err.msg, "key 'on': PyYAML (YAML 1.1) reads it as a boolean");
    CHECK(yt_parse_string("<<: {a: 1}\n", "t", 1, &err) == NULL);
}

static void numbers(void)
{
    static const struct { const char *text; int ok; double v; } T[] = {
        { "5", 1, 5 }, { "-0", 1, 0 }, { "+5", 1, 5 }, { "0x11", 1, 17 }, { "1.0e+5", 1, 1e5 }, { "1.", 1, 1 },
        { ".5", 1, .5 }, { "1.5e-3", 1, 1.5e-3 }, { "017", 0, 0 }, { "0o17", 0, 0 }, { "1e5", 0, 0 },
        { "1.0e5", 0, 0 }, { "1.e5", 0, 0 }, { "0x1p3", 0, 0 }, { "inf", 0, 0 }, { ".inf", 0, 0 }, { "nan", 0, 0 },
        { ".nan", 0, 0 }, { "1_000", 0, 0 }, { "1:30", 0, 0 }, { "-.5", 0, 0 }, { "0b11", 0, 0 }, { "true", 0, 0 },
        { "~", 0, 0 }, { "", 0, 0 }, { "1.0e+400", 0, 0 }, { "08", 0, 0 },
    };
    for (size_t i = 0; i < sizeof T / sizeof T[0]; i++) {
        double v = -99;
        char why[300];
        int rc = yn_number(T[i].text, &v, why, sizeof why);
        CHECK((rc == 0) == T[i].ok);
        if (T[i].ok) CHECK_NEAR(v, T[i].v, 0);
        if ((rc == 0) != T[i].ok) fprintf(stderr, "  number '%s'\n", T[i].text);
    }
    char why[300];
    double v;
    yn_number("017", &v, why, sizeof why);
    CHECK_CONTAINS(why, "octal (15)");
    yn_number("1e5", &v, why, sizeof why);
    CHECK_CONTAINS(why, "write 1.0e+05");
    CHECK(yn_pyyaml_kind("yes") == YN_BOOL && yn_pyyaml_kind("0x11") == YN_INT && yn_pyyaml_kind("1e5") == YN_STR);
    CHECK(yn_pyyaml_kind("1.0e+5") == YN_FLOAT && yn_pyyaml_kind("Null") == YN_NULL && yn_pyyaml_kind("2001-01-01") == YN_OTHER);
    int b = -1;
    CHECK(yn_bool("On", &b) == 0 && b == 1);
    CHECK(yn_bool("NO", &b) == 0 && b == 0);
    CHECK(yn_bool("1", &b) == -1);
}

void tests_hardening(void)
{
    run_test("odeguard: ODE's failure is caught", guard_call);
    run_test("odeguard: ODE failing mid-run explodes", guard_step);
    run_test("ytree: nesting, size, tags and keys", tree_limits);
    run_test("ynum: one number syntax with PyYAML", numbers);
}
