/* test_grow.c: the growth helper (grow.h), running out of memory in the parameter tree
 * (ytree.h) and the event text cap (events.h).
 *
 * Running out of memory is made on purpose: this test program defines realloc, which every
 * allocation of the tree (and libyaml's growing buffers) goes through, and fails the k-th call
 * after it is armed, for every k until a parse needs fewer calls. */
#define _GNU_SOURCE /* RTLD_NEXT */
#include <dlfcn.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "events.h"
#include "grow.h"
#include "helpers.h"
#include "ytree.h"

/* The test's own state: the armed call to fail (-1: none) and the calls counted since. */
static long fail_at = -1, calls;

void *realloc(void *p, size_t n)
{
    static void *(*real)(void *, size_t);
    if (!real) {
        void *sym = dlsym(RTLD_NEXT, "realloc");
        memcpy(&real, &sym, sizeof real);
    }
    if (fail_at >= 0 && calls++ == fail_at) return NULL;
    return real(p, n);
}

static void arm(long k) { fail_at = k; calls = 0; }
static int hit(void) { int h = fail_at >= 0 && calls > fail_at; fail_at = -1; return h; }

static void grow_helper(void)
{
    size_t cap = 0;
    int *a = tg_grow(NULL, &cap, 0, sizeof *a);
    CHECK(a && cap == 64);
    for (size_t n = 0; a && n < 1000; n++) {
        int *b = tg_grow(a, &cap, n, sizeof *a);
        CHECK(b != NULL);
        if (!b) break;
        a = b;
        a[n] = (int)n;
        CHECK(cap > n && (cap == 64 || cap == 128 || cap == 256 || cap == 512 || cap == 1024));
    }
    CHECK(a && a[999] == 999 && a[0] == 0 && cap == 1024);
    int *same = tg_grow(a, &cap, 10, sizeof *a); /* room already */
    CHECK(same == a && cap == 1024);
    free(a);
    /* grow_to: a first capacity, doubled until it holds what is asked */
    cap = 0;
    char *c = grow_to(NULL, &cap, 5000, 1, 4096);
    CHECK(c && cap == 8192);
    char *d = grow_to(c, &cap, 8193, 1, 4096);
    CHECK(d && cap == 16384);
    if (d) c = d;
    free(c);
    cap = 0;
    double *x = grow_to(NULL, &cap, 7, sizeof *x, 7); /* exactly as large as asked */
    CHECK(x && cap == 7);
    free(x);
    /* failures leave the array and its capacity as they were */
    cap = 64;
    int *keep = malloc(64 * sizeof *keep);
    CHECK(grow_to(keep, &cap, SIZE_MAX / 2, sizeof *keep, 64) == NULL && cap == 64);
    CHECK(grow_to(keep, &cap, SIZE_MAX, 1, 64) == NULL && cap == 64);
    CHECK(tg_grow(keep, &cap, SIZE_MAX, 1) == NULL && cap == 64);
    arm(0);
    CHECK(tg_grow(keep, &cap, 64, sizeof *keep) == NULL && cap == 64);
    CHECK(hit());
    keep[63] = 7;
    int *more = tg_grow(keep, &cap, 64, sizeof *keep);
    CHECK(more && cap == 128 && more[63] == 7);
    free(more ? more : keep);
}

static const char DOC[] = "model: {name: t, description: 'a \"quoted\" text'}\n"
                          "neurons:\n  names: [a, b, c]\n  tau: [0.05, 0.05, 0.6]\n"
                          "  w: [[0, -2.0, 1], [3, 0, 0]]\n"
                          "muscles:\n  m1:\n    joints: {hip: 1}\n    terms: [{neuron: a, gain: 1.5}]\n"
                          "set:\n  neurons.tau.1: 0.07\n";

/* Parse DOC failing the k-th allocation, for every k: NULL and "out of memory", never a crash,
 * a leak or another message; with enough memory the same tree as without a failure. */
static void tree_out_of_memory(void)
{
    yt_error err = { { 0 } };
    ynode *want = yt_parse_string(DOC, "doc", 1, &err);
    CHECK(want != NULL);
    char *want_text = yt_emit_string(want, 1, NULL);
    CHECK(want_text != NULL);
    int failures = 0, done = 0;
    for (long k = 0; k < 100000 && !done; k++) {
        err.msg[0] = 0;
        arm(k);
        ynode *n = yt_parse_string(DOC, "doc", 1, &err);
        int h = hit();
        if (!h) {
            done = 1;
            CHECK(n != NULL);
        } else if (n) { /* a failure libyaml got over by itself: the tree is whole all the same */
            char *t = yt_emit_string(n, 1, NULL);
            CHECK(t && want_text && !strcmp(t, want_text));
            free(t);
        } else {
            failures++;
            if (strcmp(err.msg, "out of memory")) {
                CHECK_CONTAINS(err.msg, "out of memory");
                fprintf(stderr, "  failing allocation %ld\n", k);
            }
        }
        yt_free(n);
    }
    CHECK(done && failures > 20);
    /* a file: the same */
    const char *path = temp_yaml("oom", DOC);
    done = 0;
    for (long k = 0; k < 100000 && !done; k++) {
        arm(k);
        ynode *n = yt_parse_file(path, &err);
        done = !hit();
        if (!done && !n) CHECK(!strcmp(err.msg, "out of memory"));
        if (done) CHECK(n != NULL);
        yt_free(n);
    }
    CHECK(done);
    unlink(path);
    /* the tree's other functions: -1 or NULL, and the tree handed in stays whole */
    done = 0;
    for (long k = 0; k < 100000 && !done; k++) {
        ynode *root = yt_clone(want);
        ynode *layer = yt_parse_string("neurons: {beta: 2.5, extra: [1, 2]}\nnew: {a: 1}\n", "layer", 1, &err);
        CHECK(root && layer);
        if (!root || !layer) { yt_free(root); yt_free(layer); break; }
        arm(k);
        ynode *c = yt_clone(want);
        int merged = yt_merge(root, layer);
        int set = yt_set_path(root, "neurons.more.deep", yt_new_scalar("3", "--set", 0), &err);
        if (set) CHECK(!strcmp(err.msg, "out of memory"));
        char *text = yt_emit_string(root, 1, NULL);
        done = !hit();
        if (done) {
            CHECK(c && merged == 0 && set == 0 && text);
            CHECK(yt_find_path(root, "neurons.more.deep") && yt_find_path(root, "new.a") &&
                  yt_find_path(root, "neurons.beta"));
        }
        if (c && want_text) { /* a clone is whole or not at all */
            char *t = yt_emit_string(c, 1, NULL);
            CHECK(!t || !strcmp(t, want_text));
            free(t);
        }
        free(text);
        yt_free(c);
        yt_free(root);
    }
    CHECK(done);
    free(want_text);
    yt_free(want);
}

/* An event's text longer than events.csv keeps is an error, not a text cut short. */
static void event_cap(void)
{
    tg_sim *s = calloc(1, sizeof *s);
    CHECK(s != NULL);
    if (!s) return;
    /* the longest text the program writes: "ODE: " and ODE's message of up to 159 characters */
    char fits[sizeof ((tg_event *)0)->detail], over[sizeof ((tg_event *)0)->detail + 1];
    CHECK(sizeof fits >= 5 + 159 + 1);
    memset(fits, 'x', sizeof fits - 1);
    fits[sizeof fits - 1] = 0;
    memset(over, 'y', sizeof over - 1);
    over[sizeof over - 1] = 0;
    s->t = 1.5;
    CHECK(sim_event(s, "schedule", "%s", fits) == 0 && s->nev == 1 && !s->failure);
    CHECK(s->nev == 1 && !strcmp(s->ev[0].detail, fits) && !strcmp(s->ev[0].kind, "schedule") && s->ev[0].t == 1.5);
    CHECK(sim_event(s, "schedule", "%s", over) == -1 && s->nev == 1);
    CHECK(s->failure && strstr(s->failure, "191 characters"));
    s->failure = NULL;
    CHECK(sim_event(s, "a kind too long!", "x") == -1 && s->nev == 1 && s->failure);
    s->failure = NULL;
    arm(0);
    CHECK(sim_event(s, "state", "sg%d", 1) == 0 && !hit()); /* room already: no allocation */
    s->nev = s->capev;
    arm(0);
    CHECK(sim_event(s, "state", "sg%d", 2) == -1 && hit() && s->failure && strstr(s->failure, "out of memory"));
    free(s->ev);
    free(s);
}

void tests_grow(void)
{
    run_test("grow: doubling, failures, overflow", grow_helper);
    run_test("ytree: out of memory is an error", tree_out_of_memory);
    run_test("events: a text too long is an error", event_cap);
}
