/* test_state.c: a loaded state is untrusted input (snapshot.c). A state's SHA-256 only shows
 * that it is whole: these states are altered and sealed again, as anyone who can write the file
 * can, and each must be refused, or continue without harm. */
#include <limits.h>
#include <openssl/evp.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "groups.h"
#include "load.h"
#include "odeguard.h"
#include "params.h"
#include "sim.h"
#include "snapio.h"
#include "snapshot.h"

#define MAGIC "taga-state 2\n"
#define SCENARIO "params/thesis/robustness-feedback.yaml"

typedef struct {
    ynode *root;
    tg_params *p;
    tg_registry *reg;
    char *compat;
} model;

static int model_load(model *m, const char *duration)
{
    memset(m, 0, sizeof *m);
    char *files[] = { SCENARIO };
    char dur[64];
    snprintf(dur, sizeof dur, "run.duration=%s", duration);
    char *sets[] = { "schedule.0.at.time=0.05", "schedule.0.factor=1.3", dur };
    yt_error err = { { 0 } };
    load_files read = { 0 };
    tg_groups *groups = calloc(1, sizeof *groups);
    m->root = load_layers_read(1, files, 3, sets, &read, &err);
    m->p = calloc(1, sizeof *m->p);
    m->reg = calloc(1, sizeof *m->reg);
    int bad = !m->root || !m->p || !m->reg || !groups || load_groups(&read, m->root, groups, &err) ||
              params_bind(m->root, groups, m->p, m->reg, &err);
    load_files_free(&read);
    free(groups);
    if (bad) {
        fprintf(stderr, "test_state: %s\n", err.msg);
        return -1;
    }
    m->compat = snapshot_compat_text(m->root);
    return m->compat ? 0 : -1;
}

static void model_free(model *m)
{
    yt_free(m->root);
    free(m->p);
    free(m->reg);
    free(m->compat);
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *b = malloc((size_t)len + 1);
    if (b && fread(b, 1, (size_t)len, f) != (size_t)len) {
        free(b);
        b = NULL;
    }
    fclose(f);
    *n = (size_t)len;
    return b;
}

/* A state's bytes (unpacked) back into a sealed file: the magic line, the packed bytes, the SHA-256. */
static unsigned char *seal(const unsigned char *payload, size_t n, size_t *out_n)
{
    unsigned char *packed = NULL;
    size_t pn = 0, ml = strlen(MAGIC);
    if (zeros_pack(payload, n, &packed, &pn)) return NULL;
    unsigned char *f = malloc(ml + pn + 32);
    memcpy(f, MAGIC, ml);
    memcpy(f + ml, packed, pn);
    free(packed);
    unsigned int mdlen = 0;
    EVP_Digest(f, ml + pn, f + ml + pn, &mdlen, EVP_sha256(), NULL);
    *out_n = ml + pn + 32;
    return f;
}

/* Where the blocks of a state's bytes begin: the model, the parameters now, `over` (sim_io follows). */
typedef struct {
    size_t model, now, over, sim;
} layout;

static size_t skip_blob(const unsigned char *b, size_t pos)
{
    size_t len;
    memcpy(&len, b + pos, sizeof len);
    return pos + sizeof len + len;
}

static layout layout_of(const unsigned char *b)
{
    layout L;
    size_t pos = skip_blob(b, 0);              /* version */
    pos = skip_blob(b, pos);                   /* compatibility text */
    L.model = pos + sizeof(size_t);
    pos = skip_blob(b, pos);
    L.now = pos + sizeof(size_t);
    pos = skip_blob(b, pos);
    L.over = pos;
    L.sim = pos + sizeof(int);
    return L;
}

/* Load (file, n) into a new simulation of m; then, if it loaded, 20 steps. 0 loaded, -1 refused. */
static int try_load(const model *m, const unsigned char *file, size_t n, char *msg, size_t msgn)
{
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(m->p, m->reg, &err);
    if (!s) return -2;
    snapshot_info info = { "test", m->compat, NULL, 0, 0 };
    snapshot_loaded ld;
    int rc = snapshot_load_bytes("altered.state", file, n, s, &info, &ld, &err);
    if (msg) snprintf(msg, msgn, "%s", err.msg);
    if (rc == 0) {
        for (int i = 0; i < 20 && !ld.over; i++)
            if (odeguard_step(s)) break;
        free(ld.trace);
    }
    sim_destroy(s);
    return rc;
}

/* payload with the int at off set to v, sealed and loaded */
static int load_with_int(const model *m, const unsigned char *payload, size_t n, size_t off, int v, char *msg,
                         size_t msgn)
{
    unsigned char *b = malloc(n);
    memcpy(b, payload, n);
    memcpy(b + off, &v, sizeof v);
    size_t fn = 0;
    unsigned char *f = seal(b, n, &fn);
    int rc = f ? try_load(m, f, fn, msg, msgn) : -2;
    free(f);
    free(b);
    return rc;
}

static int in_registry(const tg_registry *reg, size_t off)
{
    for (size_t k = 0; k < reg->n; k++) {
        const tg_reg_entry *e = &reg->e[k];
        size_t end = e->off + ((size_t)(e->rows - 1) * (size_t)e->stride + (size_t)e->cols) * sizeof(double);
        if (off + sizeof(int) > e->off && off < end) return 1;
    }
    return 0;
}

static void resealed(void)
{
    model m;
    CHECK(model_load(&m, "1") == 0);
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(m.p, m.reg, &err);
    CHECK(s != NULL);
    if (!s) return;
    long k = lround(0.1 / m.p->dt); /* past the change at 0.05 s: the schedule has changed numbers */
    while (s->step < k) odeguard_step(s);
    const char *path = "build/test-state.state";
    snapshot_info info = { "test", m.compat, NULL, 0, 0 };
    CHECK(snapshot_save(path, s, &info, &err) == 0);
    sim_destroy(s);
    size_t fn = 0;
    unsigned char *file = slurp(path, &fn), *payload = NULL;
    remove(path);
    size_t ml = strlen(MAGIC), n = 0;
    CHECK(file && fn > ml + 32);
    if (!file) return;
    CHECK(zeros_unpack(file + ml, fn - ml - 32, 1ul << 30, &payload, &n) == 0);
    free(file);
    layout L = layout_of(payload);
    char msg[YT_ERR_LEN];

    /* as saved, sealed again: it loads (the test's sealing is the program's) */
    size_t sn = 0;
    unsigned char *same = seal(payload, n, &sn);
    CHECK(try_load(&m, same, sn, msg, sizeof msg) == 0);
    free(same);

    /* the reproducer: the feedback count 1,000,000 (ASan: feedback.c:34 index out of
     * bounds), in the block as the schedule made it and in the model's */
    size_t nfeed = offsetof(tg_params, nfeed), subst = offsetof(tg_params, cpg_substeps);
    CHECK(load_with_int(&m, payload, n, L.now + nfeed, 1000000, msg, sizeof msg) == -1);
    CHECK_CONTAINS(msg, "differ from this run's at byte");
    CHECK(load_with_int(&m, payload, n, L.model + nfeed, 1000000, msg, sizeof msg) == -1);
    CHECK_CONTAINS(msg, "as its run began");
    /* cpg_substeps = INT_MAX: a run that never ends */
    CHECK(load_with_int(&m, payload, n, L.now + subst, INT_MAX, msg, sizeof msg) == -1);
    CHECK(load_with_int(&m, payload, n, L.now + offsetof(tg_params, nneuron), -1, msg, sizeof msg) == -1);
    CHECK(load_with_int(&m, payload, n, L.now + offsetof(tg_params, fall_height_seg), 99, msg, sizeof msg) == -1);
    /* the end flag, and the count of ground records (sim_io: proj_cs, rec, then nrec) */
    CHECK(load_with_int(&m, payload, n, L.over, 7, msg, sizeof msg) == -1);
    size_t nrec = L.sim + sizeof(((tg_sim *)0)->proj_cs) + sizeof(((tg_sim *)0)->rec);
    CHECK(load_with_int(&m, payload, n, nrec, 1000000, msg, sizeof msg) == -1);
    CHECK_CONTAINS(msg, "ground contacts");

    /* every int of both parameter blocks that holds a small number (the counts, indices, enums
     * and flags): INT_MAX, or -1, there is refused, but in a number the schedule changes */
    int tried = 0, refused = 0;
    CHECK(load_with_int(&m, payload, n, L.now + offsetof(tg_params, nsched), 5, msg, sizeof msg) == -1);
    for (size_t block = 0; block < 2; block++) {
        size_t base = block ? L.now : L.model;
        for (size_t off = 0; off + sizeof(int) <= sizeof(tg_params); off += sizeof(int)) {
            int v;
            memcpy(&v, payload + base + off, sizeof v);
            if (v < 1 || v > 1000) continue;
            int bad = (int)(off / sizeof(int)) % 2 ? INT_MAX : -1;
            int rc = load_with_int(&m, payload, n, base + off, bad, msg, sizeof msg);
            tried++;
            refused += rc == -1;
            if (rc != -1) CHECK(block == 1 && in_registry(m.reg, off));
        }
    }
    CHECK(tried > 100);
    CHECK(refused >= tried - 10);
    printf("  resealed parameter ints: %d tried, %d refused\n", tried, refused);

    /* the rest of the state: seeded single-int changes after the parameter blocks; each is
     * refused, or loads and steps without harm (the sanitizers watch: make asan) */
    srand(22);
    int loaded = 0, ints = 0;
    for (int t = 0; t < 400; t++) {
        size_t off = L.sim + (size_t)rand() % (n - L.sim - sizeof(int));
        off -= off % sizeof(int);
        static const int vals[] = { INT_MAX, INT_MIN, -1, 1000000, 7, 2 };
        int rc = load_with_int(&m, payload, n, off, vals[t % 6], NULL, 0);
        CHECK(rc == 0 || rc == -1);
        loaded += rc == 0;
        ints++;
    }
    printf("  resealed state ints: %d tried, %d loaded\n", ints, loaded);
    free(payload);
    model_free(&m);
}

/* A state saved later than the continuing run's duration is refused. */
static void past_the_end(void)
{
    model m, shorter;
    CHECK(model_load(&m, "1") == 0);
    CHECK(model_load(&shorter, "0.08") == 0);
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(m.p, m.reg, &err);
    CHECK(s != NULL);
    if (!s) return;
    long k = lround(0.1 / m.p->dt);
    while (s->step < k) odeguard_step(s);
    const char *path = "build/test-state-end.state";
    snapshot_info info = { "test", m.compat, NULL, 0, 0 };
    CHECK(snapshot_save(path, s, &info, &err) == 0);
    sim_destroy(s);
    size_t fn = 0;
    unsigned char *file = slurp(path, &fn);
    remove(path);
    char msg[YT_ERR_LEN];
    CHECK(file && try_load(&m, file, fn, msg, sizeof msg) == 0);
    CHECK(file && try_load(&shorter, file, fn, msg, sizeof msg) == -1);
    CHECK_CONTAINS(msg, "past this run's end");
    free(file);
    model_free(&m);
    model_free(&shorter);
}

void tests_state(void)
{
    run_test("state: resealed alterations refused", resealed);
    run_test("state: saved past the run's duration", past_the_end);
}
