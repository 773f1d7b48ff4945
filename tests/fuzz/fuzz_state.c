/* fuzz_state.c: libFuzzer target for loading a state file (snapshot.c), a state being untrusted
 * input (make fuzz, README).
 *
 * An input is a state file without its magic line and its SHA-256, i.e. the packed bytes: the
 * target seals it (the magic line before, the SHA-256 after) as anyone who can write a state
 * file can, so that the fuzzer's changes reach the loader's checks instead of stopping at the
 * digest. Most changes of packed bytes keep the packing valid (a literal byte is still a
 * literal). The state is loaded into a simulation of one fixed run (TAGA_FUZZ_STATE_FILE, with
 * the sets below: a scheduled change at 0.05 s, CVODE's shadow for a history to replay) and, when
 * it loads, stepped and summarised under the ODE guard; then into a run that changes what a
 * state may take where it goes on (another dt, CVODE as the integrator, the filter, the ground,
 * a contact radius, the states' definition, a change added at 0.25 s), the same way.
 *
 * Seeds: with TAGA_FUZZ_STATE_SEEDS=DIR the target first runs that simulation and writes its
 * states at a few times into DIR, as inputs (make fuzz does this before fuzzing).
 */
#include <math.h>
#include <openssl/evp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>
#include <ode/ode.h>

#include "groups.h"
#include "load.h"
#include "odeguard.h"
#include "outcome.h"
#include "params.h"
#include "sim.h"
#include "snapshot.h"
#include "summary.h"
#include "ytree.h"

#define MAGIC "taga-state 2\n"
#define FUZZ_STEPS 20
#define FUZZ_VERSION "fuzz"

static tg_params *params, *params2;
static tg_registry *reg, *reg2;
static char *compat, *compat2;

static void seal(const unsigned char *data, size_t n, unsigned char *out)
{
    size_t ml = strlen(MAGIC);
    memcpy(out, MAGIC, ml);
    memcpy(out + ml, data, n);
    unsigned int mdlen = 0;
    EVP_Digest(out, ml + n, out + ml + n, &mdlen, EVP_sha256(), NULL);
}

/* The run's states at a few times, as inputs: each file without its magic line and SHA-256. */
static void write_seeds(const char *dir)
{
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(params, reg, &err);
    if (!s) {
        fprintf(stderr, "fuzz_state: %s\n", err.msg);
        exit(1);
    }
    const double at[] = { 0, 0.02, 0.06, 0.15 };
    for (size_t k = 0; k < sizeof at / sizeof at[0]; k++) {
        long step = lround(at[k] / params->dt);
        while (s->step < step)
            if (odeguard_step(s)) break;
        char path[4096], tmp[4096 + 8];
        snprintf(path, sizeof path, "%s/state-%.2f", dir, at[k]);
        snprintf(tmp, sizeof tmp, "%s.full", path);
        snapshot_info info = { FUZZ_VERSION, compat, NULL, 0, 0 };
        if (snapshot_save(tmp, s, &info, &err)) {
            fprintf(stderr, "fuzz_state: %s\n", err.msg);
            exit(1);
        }
        FILE *f = fopen(tmp, "rb"), *g = fopen(path, "wb");
        if (!f || !g) exit(1);
        fseek(f, 0, SEEK_END);
        long len = ftell(f);
        fseek(f, (long)strlen(MAGIC), SEEK_SET);
        long body = len - (long)strlen(MAGIC) - 32;
        for (long i = 0; i < body; i++) fputc(fgetc(f), g);
        fclose(f);
        fclose(g);
        remove(tmp);
    }
    sim_destroy(s);
}

/* The parameters of one fixed run (the scenario file with these sets), bound, and its
 * compatibility text; the target stops when they are refused. */
static void bind_run(const char *path, char **sets, int nsets, tg_params **p, tg_registry **r, char **text,
                     const char *which)
{
    char *files[] = { (char *)path };
    yt_error err = { { 0 } };
    load_files read = { 0 };
    static tg_groups groups; /* the model's groups file, as taga reads it (load.h) */
    ynode *root = load_layers_read(1, files, nsets, sets, &read, &err);
    *p = calloc(1, sizeof **p);
    *r = calloc(1, sizeof **r);
    int bad = !root || load_groups(&read, root, &groups, &err);
    load_files_free(&read);
    if (bad || !*p || !*r || params_bind(root, &groups, *p, *r, &err) || !(*text = snapshot_compat_text(root))) {
        fprintf(stderr, "fuzz_state: %s: %s\n", which, err.msg);
        exit(1);
    }
    yt_free(root);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    dInitODE2(0);
    const char *path = getenv("TAGA_FUZZ_STATE_FILE") ? getenv("TAGA_FUZZ_STATE_FILE")
                                                        : "params/thesis/robustness-feedback.yaml";
    char *sets[] = { "schedule.0.at.time=0.05", "schedule.0.factor=1.3", "numerics.cpg_shadow=cvode",
                     "run.duration=0.3" };
    bind_run(path, sets, (int)(sizeof sets / sizeof sets[0]), &params, &reg, &compat, "the run");
    char *changed[] = { ("schedule=[{name: scale, at: {time: 0.05}, action: scale, group: feedback, factor: 1.3}, "
                         "{name: more, at: {time: 0.25}, action: scale, group: rhythmic, factor: 1.1}]"),
                        "numerics.cpg_shadow=cvode",
                        "run.duration=0.3", "numerics.dt=0.0002", "numerics.cpg_integrator=cvode",
                        "numerics.angular_velocity_filter.alpha=0.5", "world.ground.mu=3.0",
                        "contacts.r_heel.radius=0.01", "global_states.definition=eq4.4" };
    bind_run(path, changed, (int)(sizeof changed / sizeof changed[0]), &params2, &reg2, &compat2, "the changed run");
    if (getenv("TAGA_FUZZ_STATE_SEEDS")) write_seeds(getenv("TAGA_FUZZ_STATE_SEEDS"));
    return 0;
}

/* Load the sealed file into a new simulation of p and, when it loads, step and summarise it. */
static void load_and_step(const unsigned char *file, size_t n, const tg_params *p, tg_registry *r, const char *text)
{
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(p, r, &err);
    if (!s) return;
    snapshot_info info = { FUZZ_VERSION, text, NULL, 0, 0 };
    snapshot_loaded ld;
    if (snapshot_load_bytes("fuzz.state", file, n, s, &info, &ld, &err) == 0) {
        int over = ld.over;
        for (int i = 0; i < FUZZ_STEPS && !over && s->step < lround(p->duration / p->dt); i++)
            over = odeguard_step(s);
        outcome_finish(s);
        json_decref(summary_json(s));
        free(ld.trace);
    }
    sim_destroy(s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t n = strlen(MAGIC) + size + 32;
    unsigned char *file = malloc(n);
    if (!file) return 0;
    seal(data, size, file);
    load_and_step(file, n, params, reg, compat);
    load_and_step(file, n, params2, reg2, compat2);
    free(file);
    return 0;
}
