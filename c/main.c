/* main.c: the taga command line. */
#include <errno.h>
#include <getopt.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomicfile.h"
#include "cpg_cvode.h"
#include "floquet.h"
#include "groups.h"
#include "grow.h"
#include "load.h"
#include "odeguard.h"
#include "measures.h"
#include "outcome.h"
#include "dump.h"
#include "outcheck.h"
#include "output.h"
#include "params.h"
#include "paramsdoc.h"
#include "schedule.h"
#include "sim.h"
#include "snapshot.h"
#include "summary.h"
#include "sources.h"
#include "version.h"
#include "ynum.h"

static const char *USAGE =
    "usage: taga run FILE... [--set PATH=VALUE]... [--duration S] [--out DIR] [--trace-every S]\n"
    "                        [--no-trace | --trace-columns LIST] [--no-sync] [--quiet | --progress]\n"
    "                        [--save-state FILE [--save-state-at T|change]] [--load-state FILE\n"
    "                        [--trace-from-state]]\n"
    "                        [--dump FILE]\n"
    "       taga floquet FILE... [--set PATH=VALUE]... [--duration S] [--at T] [--eps E] [--phases K]\n"
    "                            --out DIR [--quiet]\n"
    "       taga check FILE... [--set PATH=VALUE]... [--sources]\n"
    "       taga resolve FILE... [--set PATH=VALUE]... [--hash | --numbers | --hash-each LINES]\n"
    "       taga params-reference\n"
    "       taga --help | --version\n";

static const char *HELP =
    "\n"
    "Taga's neuro-musculo-skeletal walker (Biol. Cybern. 1991, 1995) on the Open Dynamics Engine,\n"
    "as re-implemented by the thesis \"Simulation of Biped Walking: Implementing Taga's Model in\n"
    "PyODE\" (Morago Guijarro, 2008). Every coefficient comes from the parameter files.\n"
    "\n"
    "commands:\n"
    "  run      simulate and write DIR/summary.json, trace.csv, events.csv and\n"
    "           params.resolved.yaml (running that file alone reproduces the run bit for bit)\n"
    "  floquet  the gait's Floquet multipliers: run to the first right heel strike after T where\n"
    "           the gait has converged (outcome.limit_cycle.tol, outcome.limit_cycle.strides),\n"
    "           save the state there (DIR/section.state), perturb each coordinate of the reduced\n"
    "           state on the section by +-E of its scale, simulate a stride from each, and write\n"
    "           DIR/floquet.json: the return map's Jacobian (rows and columns named), its\n"
    "           eigenvalues and the largest |multiplier| (below 1: the limit cycle is stable)\n"
    "  check    validate the parameters and build the model without running it\n"
    "  resolve  print the fully resolved parameters (YAML) on standard output; with --hash,\n"
    "           only their hash (as summary.json params_hash) and the program version; with\n"
    "           --numbers, every value read as a number or a boolean, as JSON (path: value);\n"
    "           with --hash-each LINES (a file, or - for standard input), the files read once and\n"
    "           for each line, a JSON list of more PATH=VALUE texts, its hash and the version\n"
    "           as --hash prints them, or `error: MESSAGE` (the pipeline's cache check)\n"
    "  params-reference  every key of the parameter files with its kind, allowed values, range,\n"
    "           and unit, as Markdown from the reader's own tables (params/REFERENCE.md)\n"
    "\n"
    "parameters, applied in this order:\n"
    "  FILE...             a model file (params/models/*.yaml), then scenario files\n"
    "                      (params/thesis/*.yaml, params/scenarios/*.yaml). A first file with\n"
    "                      `extends: PATH` builds on the file it names; a scenario alone (no model:\n"
    "                      block, no extends:) on the default walker, named by walker.yaml of the\n"
    "                      folder above its own (params/walker.yaml); later files only add to or\n"
    "                      override what is there.\n"
    "  --set PATH=VALUE    override one value; PATH is dotted (neurons.u0, world.ground.k,\n"
    "                      muscles.m04_r_hip_extensor.terms.0.gain), VALUE is YAML (5.5, [1, 0], true)\n"
    "  --duration S        same as --set run.duration=S\n"
    "  --trace-every S     same as --set run.trace_every=S (seconds between trace rows)\n"
    "\n"
    "run options:\n"
    "  --out DIR           output folder (default: runs/<name of the last FILE>)\n"
    "  --no-trace          do not write trace.csv (faster for sweeps)\n"
    "  --trace-columns LIST  write only these columns of trace.csv (comma-separated names of its\n"
    "                      header, kept in the header's order, values as in the full trace):\n"
    "                      cheaper for a reader that needs a few (the calibration's gait card)\n"
    "  --dump FILE         also write the blocks of Taga's diagram as computed, a CSV row before the\n"
    "                      first step, after each of the first 3 steps and at every trace row:\n"
    "                      sensed angles and rates, contacts, states, phi, u v f(u) S Q per neuron,\n"
    "                      rhythmic torque per muscle, rhythmic/impedance/passive/total per joint\n"
    "                      (for checking the equations from outside; not with the state options)\n"
    "  --no-sync           do not fsync DIR's files and folders: a kill still leaves the old or the\n"
    "                      new run whole, a power loss may not (for throwaway runs: a calibration's\n"
    "                      candidates, which it writes to a temporary folder)\n"
    "  --progress          progress on standard error (default when it is a terminal)\n"
    "  --quiet             no progress and no closing line\n"
    "  --save-state FILE   write the run's whole state to FILE when it ends (bodies, neurons,\n"
    "                      filter, CVODE, outcome tracking, schedule position, events, trace)\n"
    "  --save-state-at T   end the run at t = T s (at most run.duration) and save it there;\n"
    "                      `change`: just before its first scheduled change fires (the prefix a\n"
    "                      sweep's runs share)\n"
    "  --load-state FILE   continue a saved run bit for bit: its trace.csv, events.csv and\n"
    "                      summary.json are those of the run never split (timing aside). The\n"
    "                      parameters must be the saved run's, except run.*, the numbers of\n"
    "                      scheduled changes that had not fired (at, value, factor, ramp, ...),\n"
    "                      outcome.measure.horizon and outcome.stop_when_converged: a run that\n"
    "                      the early stop ended goes on from its end when this run's rule would\n"
    "                      not have stopped it there (a sweep's run continued into a longer one).\n"
    "                      It may also change, from the state's time on: numerics.dt,\n"
    "                      cpg_integrator, cpg_substeps, cpg_shadow, cvode.*,\n"
    "                      angular_velocity_filter.*; world.gravity, world.ground.k, b, mu;\n"
    "                      contacts.*.radius; global_states.definition; global_angle.sensed,\n"
    "                      per_state_from, per_state.*; add scheduled changes after the state's\n"
    "                      (firing after its time or place); and hold other initial.*,\n"
    "                      neurons.initial, model.* and start-up corrections that have ended (a\n"
    "                      state of another model file with the same bodies). Such a run is\n"
    "                      judged from the state's time and traces from it (summary.json\n"
    "                      state_loaded.changed); anything else is refused, naming its path\n"
    "  --trace-from-state  with --load-state: write trace.csv from the state's time on (for a\n"
    "                      state saved without its trace)\n"
    "\n"
    "floquet options:\n"
    "  --at T              look for the section after t = T s (default outcome.measure.settle_time);\n"
    "                      the run goes on to run.duration (--duration) for the gait to converge\n"
    "  --eps E             the perturbation, in units of each coordinate's scale (default 1:\n"
    "                      1 cm, 0.01 rad, 0.1 m/s or rad/s, 0.1 in u and v; at most 10)\n"
    "  --phases K          average each stride over K starts within a time step (default 4,\n"
    "                      1 to 64): the steps make the return map a fine staircase\n"
    "  --out DIR           the folder for floquet.json and section.state (required)\n"
    "\n"
    "check options:\n"
    "  --sources           also require every value in the files to carry its source\n"
    "\n"
    "summary.json also gives the gait's return map at right heel strike: return_map,\n"
    "return_map_distance and converged (outcome.limit_cycle.tol, outcome.limit_cycle.strides);\n"
    "with --set outcome.stop_when_converged=true a run ends where it has converged\n"
    "(stopped_early). `stable` follows outcome.measure.stable_rule: hold (hold_time after the\n"
    "last change) or horizon (outcome.measure.horizon; the global states in order and no flight\n"
    "over the last strides; a run that converged before it is judged where it ended).\n"
    "\n"
    "exit status: 0 when the run completed (a walker that falls or explodes is a result, see\n"
    "summary.json `outcome`; so is a failure inside ODE: exploded), 2 for bad input (nothing is\n"
    "written), 1 when the output cannot be written or another run holds DIR (a run locks DIR and\n"
    "replaces it whole when it is complete). c/README.md documents the files, the limits of the\n"
    "input, the conventions and the fall rule; params/REFERENCE.md every parameter key.\n";

typedef struct {
    const char *cmd;
    char **files;
    int nfiles;
    char **sets;  /* PATH=VALUE in the order given (--duration and --trace-every among them) */
    int nsets;
    char **owned; /* the sets this parser wrote, freed with the options */
    int nowned;
    const char *out;
    int trace, quiet, progress, sources, help, hash, numbers, nosync, trace_from_state;
    const char *save_state, *load_state;
    const char *hash_each;     /* resolve --hash-each FILE: one hash per line of extra sets */
    const char *trace_columns; /* --trace-columns LIST, NULL: every column */
    const char *dump;          /* --dump FILE: the blocks of every step as a CSV (dump.h) */
    int save_at_change;
    double save_at; /* < 0: at the end */
    double at, eps; /* floquet: < 0 for the defaults */
    int phases;     /* floquet: 0 for the default */
} opts;

static void opts_free(opts *o)
{
    for (int i = 0; i < o->nowned; i++) free(o->owned[i]);
    free(o->owned);
    free(o->files);
    free(o->sets);
}

static int bad(const char *fmt, const char *arg)
{
    fprintf(stderr, "taga: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n%s", USAGE);
    return 2;
}

enum { OPT_SET = 256, OPT_DURATION, OPT_TRACE_EVERY, OPT_OUT, OPT_NO_TRACE, OPT_NO_SYNC, OPT_QUIET, OPT_PROGRESS, OPT_SOURCES,
       OPT_HASH, OPT_NUMBERS, OPT_SAVE_STATE, OPT_SAVE_STATE_AT, OPT_LOAD_STATE, OPT_AT, OPT_EPS, OPT_PHASES,
       OPT_TRACE_COLUMNS, OPT_HASH_EACH, OPT_DUMP, OPT_TRACE_FROM_STATE };

static const struct option LONG_OPTS[] = {
    { "set", required_argument, NULL, OPT_SET },
    { "duration", required_argument, NULL, OPT_DURATION },
    { "trace-every", required_argument, NULL, OPT_TRACE_EVERY },
    { "out", required_argument, NULL, OPT_OUT },
    { "no-trace", no_argument, NULL, OPT_NO_TRACE },
    { "trace-columns", required_argument, NULL, OPT_TRACE_COLUMNS },
    { "dump", required_argument, NULL, OPT_DUMP },
    { "no-sync", no_argument, NULL, OPT_NO_SYNC },
    { "quiet", no_argument, NULL, OPT_QUIET },
    { "progress", no_argument, NULL, OPT_PROGRESS },
    { "sources", no_argument, NULL, OPT_SOURCES },
    { "hash", no_argument, NULL, OPT_HASH },
    { "hash-each", required_argument, NULL, OPT_HASH_EACH },
    { "numbers", no_argument, NULL, OPT_NUMBERS },
    { "save-state", required_argument, NULL, OPT_SAVE_STATE },
    { "save-state-at", required_argument, NULL, OPT_SAVE_STATE_AT },
    { "load-state", required_argument, NULL, OPT_LOAD_STATE },
    { "trace-from-state", no_argument, NULL, OPT_TRACE_FROM_STATE },
    { "at", required_argument, NULL, OPT_AT },
    { "eps", required_argument, NULL, OPT_EPS },
    { "phases", required_argument, NULL, OPT_PHASES },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

/* A set written by the parser (run.duration=S, run.trace_every=S). */
static int add_owned_set(opts *o, const char *path, const char *value)
{
    size_t n = strlen(path) + strlen(value) + 2;
    char *t = malloc(n);
    if (!t) return -1;
    snprintf(t, n, "%s=%s", path, value);
    o->owned[o->nowned++] = t;
    o->sets[o->nsets++] = t;
    return 0;
}

static int parse_args(int argc, char **argv, opts *o)
{
    memset(o, 0, sizeof *o);
    o->trace = 1;
    o->progress = -1;
    o->save_at = -1;
    o->at = o->eps = -1;
    o->cmd = argv[1];
    o->files = calloc((size_t)argc, sizeof *o->files);
    o->sets = calloc((size_t)argc, sizeof *o->sets);
    o->owned = calloc((size_t)argc, sizeof *o->owned);
    if (!o->files || !o->sets || !o->owned) return bad("out of memory%s", "");
    /* the options follow the command: getopt_long sees argv[1..] as its program and options */
    int n = argc - 1;
    char **av = argv + 1;
    optind = 1;
    opterr = 0;
    for (;;) {
        int c = getopt_long(n, av, "h", LONG_OPTS, NULL);
        if (c == -1) break;
        switch (c) {
        case OPT_SET: o->sets[o->nsets++] = optarg; break;
        case OPT_DURATION:
            if (add_owned_set(o, "run.duration", optarg)) return bad("out of memory%s", "");
            break;
        case OPT_TRACE_EVERY:
            if (add_owned_set(o, "run.trace_every", optarg)) return bad("out of memory%s", "");
            break;
        case OPT_OUT: o->out = optarg; break;
        case OPT_NO_TRACE: o->trace = 0; break;
        case OPT_TRACE_COLUMNS: o->trace_columns = optarg; break;
        case OPT_DUMP: o->dump = optarg; break;
        case OPT_NO_SYNC: o->nosync = 1; break;
        case OPT_TRACE_FROM_STATE: o->trace_from_state = 1; break;
        case OPT_QUIET: o->quiet = 1; break;
        case OPT_PROGRESS: o->progress = 1; break;
        case OPT_SOURCES: o->sources = 1; break;
        case OPT_HASH: o->hash = 1; break;
        case OPT_HASH_EACH: o->hash_each = optarg; break;
        case OPT_NUMBERS: o->numbers = 1; break;
        case OPT_SAVE_STATE: o->save_state = optarg; break;
        case OPT_LOAD_STATE: o->load_state = optarg; break;
        case OPT_SAVE_STATE_AT:
            if (!strcmp(optarg, "change")) o->save_at_change = 1;
            else {
                char *end = NULL;
                o->save_at = strtod(optarg, &end);
                if (end == optarg || *end || !isfinite(o->save_at) || o->save_at < 0)
                    return bad("--save-state-at %s: a time >= 0 in seconds, or `change`", optarg);
            }
            break;
        case OPT_AT:
        case OPT_EPS: {
            char *end = NULL;
            double v = strtod(optarg, &end);
            int is_at = c == OPT_AT;
            if (end == optarg || *end || !isfinite(v) || (is_at ? v < 0 || v > 1e9 : v <= 0 || v > FLOQUET_MAX_EPS))
                return bad(is_at ? "--at %s: a time >= 0 in seconds"
                                 : "--eps %s: a number > 0 and at most 10 (units of each coordinate's scale)", optarg);
            *(is_at ? &o->at : &o->eps) = v;
            break;
        }
        case OPT_PHASES: {
            char *end = NULL;
            long v = strtol(optarg, &end, 10);
            if (end == optarg || *end || v < 1 || v > FLOQUET_MAX_PHASES)
                return bad("--phases %s: a whole number from 1 to 64", optarg);
            o->phases = (int)v;
            break;
        }
        case 'h': o->help = 1; break;
        case ':': return bad("%s needs a value", av[optind - 1]);
        default:
            if (optopt && optopt < 256) {
                char opt[3] = { '-', (char)optopt, 0 };
                return bad("unknown option %s", opt);
            }
            /* a long option that needs a value and got none, or one that does not exist */
            for (const struct option *lo = LONG_OPTS; lo->name; lo++)
                if (lo->val == optopt && optopt) return bad("%s needs a value", av[optind - 1]);
            return bad("unknown option %s", av[optind - 1]);
        }
    }
    for (int i = optind; i < n; i++) o->files[o->nfiles++] = av[i];
    if (o->nfiles == 0 && !o->help) return bad("%s needs at least one parameter file", o->cmd);
    /* an empty path names nothing: refused before anything is read */
    const char *paths[][2] = { { "--out", o->out }, { "--dump", o->dump }, { "--save-state", o->save_state },
                               { "--load-state", o->load_state }, { "--hash-each", o->hash_each } };
    for (size_t i = 0; i < sizeof paths / sizeof paths[0]; i++)
        if (paths[i][1] && !*paths[i][1]) return bad("%s '': an empty path (name the file or folder)", paths[i][0]);
    if ((o->save_at >= 0 || o->save_at_change) && !o->save_state) return bad("--save-state-at needs --save-state FILE%s", "");
    if ((o->save_state || o->load_state) && strcmp(o->cmd, "run")) return bad("--save-state and --load-state are options of run, not %s", o->cmd);
    if (o->nosync && strcmp(o->cmd, "run")) return bad("--no-sync is an option of run, not %s", o->cmd);
    if (o->trace_from_state && !o->load_state)
        return bad("--trace-from-state goes with --load-state (the trace then starts at the state's time)%s", "");
    if (o->hash_each && (strcmp(o->cmd, "resolve") || o->numbers))
        return bad("--hash-each is an option of resolve (with or without --hash), not of %s or with --numbers", o->cmd);
    if (o->trace_columns && strcmp(o->cmd, "run")) return bad("--trace-columns is an option of run, not %s", o->cmd);
    if (o->dump && strcmp(o->cmd, "run")) return bad("--dump is an option of run, not %s", o->cmd);
    if (o->dump && (o->save_state || o->load_state))
        return bad("--dump cannot be combined with --save-state or --load-state (it checks a run from its start)%s", "");
    if (o->trace_columns && !o->trace) return bad("--trace-columns and --no-trace exclude each other%s", "");
    if (o->trace_columns && (o->save_state || o->load_state))
        return bad("--trace-columns cannot be combined with --save-state or --load-state (a state holds the whole "
                   "trace)%s", "");
    if ((o->at >= 0 || o->eps > 0 || o->phases) && strcmp(o->cmd, "floquet"))
        return bad("--at, --eps and --phases are options of floquet, not %s", o->cmd);
    if (!strcmp(o->cmd, "floquet") && !o->help && !o->out) return bad("floquet needs --out DIR%s", "");
    return 0;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The parameters of a command: loaded, merged and bound. */
typedef struct {
    tg_params *p;
    tg_registry *reg;
    tg_groups *groups; /* the model's robustness groups (groups.h) */
    ynode *root;
    load_files read; /* every parameter file read: inputs no output may replace (outcheck.h) */
} loaded;

static void unload(loaded *l)
{
    load_files_free(&l->read);
    yt_free(l->root);
    free(l->p);
    free(l->reg);
    free(l->groups);
}

/* Load, merge, bind. On failure prints the error and returns -1. */
static int load(const opts *o, loaded *l)
{
    l->p = calloc(1, sizeof *l->p);
    l->reg = calloc(1, sizeof *l->reg);
    l->groups = calloc(1, sizeof *l->groups);
    l->root = NULL;
    memset(&l->read, 0, sizeof l->read);
    yt_error err = { { 0 } };
    if (!l->p || !l->reg || !l->groups) {
        fprintf(stderr, "taga: out of memory\n");
        unload(l);
        return -1;
    }
    l->root = load_layers_read(o->nfiles, o->files, o->nsets, o->sets, &l->read, &err);
    if (!l->root || load_groups(&l->read, l->root, l->groups, &err) || params_bind(l->root, l->groups, l->p, l->reg, &err) ||
        schedule_check_values(l->root, l->p, l->reg, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        unload(l);
        return -1;
    }
    return 0;
}

/* The groups the tree's changes name, put back into it as its `groups:` block (load_groups_block)
 * for the resolved file, which then reproduces the run without a groups file. 0, or -1 when out
 * of memory. After the hash: the hash already holds the groups' paths (tree_hash). */
static int attach_groups(loaded *l)
{
    ynode *block;
    if (load_groups_block(l->root, l->groups, &block)) return -1;
    return block ? yt_map_put(l->root, "groups", block) : 0;
}

/* The model built in ODE: the checks only a world can make (e.g. connectivity). */
static tg_sim *build(loaded *l)
{
    yt_error err = { { 0 } };
    tg_sim *s = odeguard_create(l->p, l->reg, &err); /* ODE's own failures: exit 2, not abort */
    if (!s) fprintf(stderr, "taga: %s\n", err.msg);
    return s;
}

static int cmd_check(const opts *o)
{
    loaded l;
    if (load(o, &l)) return 2;
    tg_sim *s = build(&l);
    int rc = s ? 0 : 2;
    for (int i = 0; s && o->sources && i < o->nfiles; i++)
        if (sources_check_file(o->files[i], stderr)) rc = 2;
    if (s && o->sources && sources_check_sets(l.root, stderr)) rc = 2;
    if (rc == 0)
        printf("ok: %s: %d segments, %d joints, %d neurons, %d muscles, %d feedback rows\n", l.p->model_name,
               l.p->nseg, l.p->njoint, l.p->nneuron, l.p->nmuscle, l.p->nfeed);
    if (s) sim_destroy(s);
    unload(&l);
    return rc;
}

/* One line of --hash-each: its JSON list of PATH=VALUE texts applied to a copy of the files'
 * tree, bound (checked) and hashed; the hash, or NULL with msg. */
static const char *hash_line(const ynode *base, const tg_groups *groups, const char *line, size_t n, char hash[65],
                             char *msg, size_t cap)
{
    json_error_t je;
    json_t *sets = json_loadb(line, n, 0, &je);
    ynode *root = NULL;
    tg_params *p = NULL;
    tg_registry *reg = NULL;
    yt_error err = { { 0 } };
    msg[0] = 0;
    if (!json_is_array(sets)) snprintf(msg, cap, "not a JSON list of PATH=VALUE texts");
    else if (!(root = yt_clone(base)) || !(p = calloc(1, sizeof *p)) || !(reg = calloc(1, sizeof *reg)))
        snprintf(msg, cap, "out of memory");
    for (size_t i = 0; !msg[0] && i < json_array_size(sets); i++) {
        const char *set = json_string_value(json_array_get(sets, i));
        if (!set) snprintf(msg, cap, "item %zu is not a text PATH=VALUE", i + 1);
        else if (load_apply_set(root, set, &err)) snprintf(msg, cap, "%s", err.msg);
    }
    if (!msg[0] && (params_bind(root, groups, p, reg, &err) || schedule_check_values(root, p, reg, &err)))
        snprintf(msg, cap, "%s", err.msg);
    if (!msg[0] && tree_hash(root, groups, hash)) snprintf(msg, cap, "out of memory");
    for (char *c = msg; *c; c++)
        if (*c == '\n') *c = ' ';
    json_decref(sets);
    yt_free(root);
    free(p);
    free(reg);
    return msg[0] ? NULL : hash;
}

/* Limits of --hash-each's input (c/README.md, "The command line"). The pipeline's lines are a JSON
 * list of a few PATH=VALUE texts, about 100 bytes, a few thousand per process at most
 * (pipeline/taga/run/stamps.py, one process per scenario); a line may carry --set values of up to
 * YT_MAX_BYTES each, so it may be twice that long. Past a limit the input is refused (exit 2):
 * an endless line (/dev/zero) no longer grows the process without bound. */
#define HASH_EACH_MAX_LINE (2 * (size_t)YT_MAX_BYTES)
#define HASH_EACH_MAX_LINES 1000000L
#define HASH_EACH_MAX_BYTES ((size_t)256 << 20)

/* One line of in (with its '\n', if any) into *line (of *cap bytes, grown up to the limit):
 * its length, 0 at the end of the input, or -1 for a line past HASH_EACH_MAX_LINE (or no memory
 * for it: -2). Bytes are bytes: a NUL is kept (json_loadb refuses it). */
static long read_line(FILE *in, char **line, size_t *cap)
{
    size_t n = 0;
    int c;
    while ((c = getc(in)) != EOF) {
        if (n >= HASH_EACH_MAX_LINE) return -1;
        if (n + 1 >= *cap) {
            char *b = grow_to(*line, cap, n + 2, 1, 4096);
            if (!b) return -2;
            *line = b;
        }
        (*line)[n++] = (char)c;
        if (c == '\n') break;
    }
    return (long)n;
}

/* resolve --hash-each FILE: the files (and --set) read once, then for each line of FILE (`-`:
 * standard input) "HASH VERSION", or "error: MESSAGE" for a line whose parameters are refused:
 * what --hash prints for each run, without a process per run (the pipeline's cache check).
 * FILE is a regular file (a FIFO, a device, a socket or a folder is refused before it is read);
 * standard input is read as it comes, within the same limits. */
static int resolve_each(const opts *o)
{
    yt_error err = { { 0 } };
    load_files read = { 0 };
    tg_groups *groups = calloc(1, sizeof *groups);
    ynode *base = groups ? load_layers_read(o->nfiles, o->files, o->nsets, o->sets, &read, &err) : NULL;
    if (!groups) yt_fail(&err, "out of memory");
    if (base && load_groups(&read, base, groups, &err)) {
        yt_free(base);
        base = NULL;
    }
    load_files_free(&read);
    if (!base) {
        fprintf(stderr, "taga: %s\n", err.msg);
        free(groups);
        return 2;
    }
    FILE *in = stdin;
    struct stat st;
    if (strcmp(o->hash_each, "-") && !stat(o->hash_each, &st) && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "taga: --hash-each %s: cannot read: %s\n", o->hash_each, strerror(EISDIR));
        yt_free(base);
        free(groups);
        return 2;
    }
    if (strcmp(o->hash_each, "-") && !(in = yt_open_regular(o->hash_each, &err))) {
        /* missing, a folder, a FIFO, a device: the input is wrong (exit 2), as for a parameter file */
        fprintf(stderr, "taga: --hash-each %s\n", err.msg);
        yt_free(base);
        free(groups);
        return 2;
    }
    char *line = NULL, hash[65], msg[YT_ERR_LEN + 64];
    size_t cap = 0, total = 0;
    long n, lineno = 0;
    int rc = 0;
    while ((n = read_line(in, &line, &cap)) > 0) {
        lineno++;
        total += (size_t)n;
        if (lineno > HASH_EACH_MAX_LINES || total > HASH_EACH_MAX_BYTES) {
            fprintf(stderr, "taga: --hash-each %s:%ld: more than %s (at most %ld lines and %zu bytes in one call: "
                    "split the runs among several)\n", o->hash_each, lineno,
                    lineno > HASH_EACH_MAX_LINES ? "the lines one call answers" : "the bytes one call reads",
                    HASH_EACH_MAX_LINES, HASH_EACH_MAX_BYTES);
            rc = 2;
            break;
        }
        if (hash_line(base, groups, line, (size_t)n, hash, msg, sizeof msg)) printf("%s %s\n", hash, TAGA_VERSION);
        else printf("error: --hash-each %s:%ld: %s\n", o->hash_each, lineno, msg);
    }
    if (n == -1)
        fprintf(stderr, "taga: --hash-each %s:%ld: a line longer than %zu bytes (a line is a JSON list of "
                "PATH=VALUE texts)\n", o->hash_each, lineno + 1, HASH_EACH_MAX_LINE);
    else if (n == -2) fprintf(stderr, "taga: --hash-each %s: out of memory\n", o->hash_each);
    if (n < 0) rc = n == -1 ? 2 : 1;
    if (!rc && ferror(in)) {
        fprintf(stderr, "taga: --hash-each %s: cannot read: %s\n", o->hash_each, strerror(errno));
        rc = 1;
    }
    free(line);
    if (in != stdin) fclose(in);
    yt_free(base);
    free(groups);
    return fflush(stdout) ? 1 : rc;
}

static int cmd_resolve(const opts *o)
{
    if (o->hash_each) return resolve_each(o);
    loaded l;
    if (load(o, &l)) return 2;
    int rc;
    if (o->hash) {
        char hash[65];
        rc = tree_hash(l.root, l.groups, hash) ? 1 : 0;
        if (!rc) printf("%s %s\n", hash, TAGA_VERSION);
    } else if (o->numbers) {
        rc = yn_dump_numbers(stdout, l.root) ? 1 : 0;
    } else {
        rc = attach_groups(&l) ? (fprintf(stderr, "taga: out of memory\n"), 1) : yt_emit_file(stdout, l.root, 1) ? 1 : 0;
    }
    unload(&l);
    return rc;
}

/* A loaded state, checked against this run (trace columns included): 0, or 2 with a message. */
static int load_state(const opts *o, tg_sim *s, const snapshot_info *info, snapshot_loaded *ld)
{
    yt_error err = { { 0 } };
    const char *why = NULL;
    if (snapshot_load(o->load_state, s, info, ld, &err)) why = err.msg;
    else if (o->trace && !ld->has_trace && !ld->changes && !o->trace_from_state)
        why = "--load-state: the state's run wrote no trace.csv, so this one cannot write the whole trace: "
              "load it with --no-trace, or save the state from a run with a trace (a run that changes "
              "something where it goes on, or --trace-from-state, writes its trace from the state's time)";
    if (!why && o->trace && !ld->changes && !o->trace_from_state) {
        size_t hl = 0;
        char *h = output_trace_header_text(s->model, &hl);
        if (!h || ld->trace_len < hl || memcmp(h, ld->trace, hl))
            why = "--load-state: the state's trace.csv has other columns than this run's (another schedule or model)";
        free(h);
    }
    if (!why) return 0;
    fprintf(stderr, "taga: %s\n", why);
    return 2;
}

/* The summary of a run: the measures, then what main knows (files, timing, hash). */
static json_t *run_summary(const opts *o, const tg_sim *s, const char *hash, double wall, int saved,
                           const snapshot_loaded *ld)
{
    const tg_params *p = s->model;
    json_t *sum = summary_json(s);
    if (!sum) return NULL;
    json_object_set_new(sum, "model", json_string(p->model_name));
    json_object_set_new(sum, "duration", json_real(p->duration));
    json_object_set_new(sum, "dt", json_real(p->dt));
    /* over what this process simulated: a run continued from a state did not make its steps
     * (ld is all zeros when no state was loaded) */
    long steps = s->step - ld->step;
    json_object_set_new(sum, "wall_time", json_real(wall));
    json_object_set_new(sum, "real_time_factor", json_real(wall > 0 ? (s->t - ld->t) / wall : 0));
    json_object_set_new(sum, "step_cost_us", json_real(steps > 0 ? 1e6 * wall / steps : 0));
    json_object_set_new(sum, "params_hash", json_string(hash));
    json_object_set_new(sum, "cpg_steps", json_integer(s->cvode ? cvode_steps(s->cvode)
                                                                 : s->step * (long)p->cpg_substeps));
    json_object_set_new(sum, "version", json_string(TAGA_VERSION));
    json_object_set_new(sum, "build", json_string(TAGA_BUILD));
    /* saved before its first step (--save-state-at 0, or a change at t = 0): nothing was
     * simulated, so nothing is judged; the state is the run's start */
    if (saved && s->step == 0) json_object_set_new(sum, "outcome", json_string("not_started"));
    json_t *files = json_array();
    for (int i = 0; i < o->nfiles; i++) json_array_append_new(files, json_string(o->files[i]));
    json_object_set_new(sum, "files", files);
    json_t *sets = json_array();
    for (int i = 0; i < o->nsets; i++) json_array_append_new(sets, json_string(o->sets[i]));
    json_object_set_new(sum, "sets", sets);
    if (o->load_state) {
        json_t *changed = json_array();
        for (const char *c = ld->changed; *c;) { /* the paths, comma-separated */
            size_t n = strcspn(c, ",");
            json_array_append_new(changed, json_stringn(c, n));
            c += n + (c[n] == ',');
        }
        int added = ld->changes - (int)json_array_size(changed);
        json_object_set_new(sum, "state_loaded", json_pack("{s:s, s:f, s:f, s:o, s:i}", "file", o->load_state, "time",
                                                           ld->t, "time_shift", ld->time_shift, "changed", changed,
                                                           "added_changes", added));
    }
    if (saved) json_object_set_new(sum, "state_saved", json_pack("{s:s, s:f}", "file", o->save_state, "time", s->t));
    return sum;
}

/* The command's outputs (named, and in DIR: names[]) checked against each other and its inputs
 * before anything is simulated or written (outcheck.h): 0, or 2 with the message. */
static int check_outputs(const opts *o, const loaded *l, const char *dir, const char *const *names, int nnames)
{
    oc_output out[8];
    oc_input *in = calloc((size_t)l->read.n + 1, sizeof *in);
    char paths[6][4200];
    int nout = 0, nin = 0;
    if (!in) {
        fprintf(stderr, "taga: out of memory\n");
        return 1;
    }
    for (int i = 0; i < nnames && i < 6; i++) {
        snprintf(paths[i], sizeof paths[i], "%.4000s/%s", dir, names[i]);
        out[nout++] = (oc_output){ paths[i], "--out", OC_IN_DIR };
    }
    if (o->dump) out[nout++] = (oc_output){ o->dump, "--dump", OC_NAMED };
    if (o->save_state) out[nout++] = (oc_output){ o->save_state, "--save-state", OC_NAMED };
    for (const char *f = l->read.text; f && f < l->read.text + l->read.len; f += strlen(f) + 1)
        in[nin++] = (oc_input){ f, "the parameter file" };
    if (o->load_state) in[nin++] = (oc_input){ o->load_state, "the state it loads, --load-state" };
    yt_error err = { { 0 } };
    int rc = outcheck(out, nout, in, nin, &err) ? 2 : 0;
    if (rc) fprintf(stderr, "taga: %s\n", err.msg);
    free(in);
    return rc;
}

/* taga floquet: the gait's Floquet multipliers (floquet.c) into DIR/floquet.json. */
static int cmd_floquet(const opts *o)
{
    loaded l;
    if (load(o, &l)) return 2;
    tg_sim *s = build(&l); /* the model must build in ODE */
    if (!s) {
        unload(&l);
        return 2;
    }
    sim_destroy(s);
    static const char *const FLOQUET_FILES[] = { "floquet.json", "section.state", ".section-next.state" };
    int rc = check_outputs(o, &l, o->out, FLOQUET_FILES, 3);
    if (rc) {
        unload(&l);
        return rc;
    }
    yt_error err = { { 0 } };
    char hash[65], *compat = NULL, *text = NULL;
    json_t *out = NULL;
    if (tree_hash(l.root, l.groups, hash) || !(compat = snapshot_compat_text(l.root)) || !(out = json_object())) {
        fprintf(stderr, "taga: out of memory\n");
        rc = 1;
        goto done;
    }
    snapshot_info info = { TAGA_VERSION, compat, NULL, 0, 0 };
    floquet_opts fo = { o->at >= 0 ? o->at : l.p->settle_time, o->eps > 0 ? o->eps : FLOQUET_EPS,
                        o->phases ? o->phases : FLOQUET_PHASES, o->out, o->quiet };
    if ((rc = floquet_command(l.p, l.reg, &info, &fo, out, &err))) {
        fprintf(stderr, "taga: %s\n", err.msg);
        goto done;
    }
    json_t *files = json_array(), *sets = json_array();
    for (int i = 0; i < o->nfiles; i++) json_array_append_new(files, json_string(o->files[i]));
    for (int i = 0; i < o->nsets; i++) json_array_append_new(sets, json_string(o->sets[i]));
    json_object_set_new(out, "files", files);
    json_object_set_new(out, "sets", sets);
    json_object_set_new(out, "params_hash", json_string(hash));
    json_object_set_new(out, "version", json_string(TAGA_VERSION));
    char path[4200];
    snprintf(path, sizeof path, "%s/floquet.json", o->out);
    if (!(text = json_dumps(out, JSON_INDENT(1) | JSON_REAL_PRECISION(10)))) {
        fprintf(stderr, "taga: out of memory\n");
        rc = 1;
    } else if (atomic_write(path, text, strlen(text), 1, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        rc = 1;
    } else if (!o->quiet)
        fprintf(stderr, "taga: %s: largest |multiplier| %.4f (%zu multipliers), %.1f s; results in %s\n",
                l.p->model_name, json_real_value(json_object_get(out, "max_abs_multiplier")),
                json_array_size(json_object_get(out, "multipliers")),
                json_real_value(json_object_get(out, "wall_time")), path);
done:
    free(text);
    json_decref(out);
    free(compat);
    unload(&l);
    return rc;
}

static int cmd_run(const opts *o)
{
    loaded l;
    if (load(o, &l)) return 2;
    tg_sim *s = build(&l);
    if (!s) {
        unload(&l);
        return 2;
    }
    const tg_params *p = s->model;
    char outdir[4096];
    if (o->out) snprintf(outdir, sizeof outdir, "%s", o->out);
    else { /* runs/<name of the last file, without folder and extension> */
        const char *last = o->files[o->nfiles - 1], *slash = strrchr(last, '/');
        const char *base = slash ? slash + 1 : last, *dot = strrchr(base, '.');
        snprintf(outdir, sizeof outdir, "runs/%.*s", dot ? (int)(dot - base) : (int)strlen(base), base);
    }
    static const char *const RUN_FILES[] = { "trace.csv", "events.csv", "params.resolved.yaml", "summary.json" };
    int rc = check_outputs(o, &l, outdir, RUN_FILES, 4);
    if (rc) {
        sim_destroy(s);
        unload(&l);
        return rc;
    }
    yt_error err = { { 0 } };
    int opened = 0, saved = 0;
    char *compat = NULL;
    json_t *sum = NULL;
    snapshot_loaded ld = { 0 };
    tg_dump dump = { 0 };
    tg_output out;
    char hash[65];
    if (tree_hash(l.root, l.groups, hash)) {
        fprintf(stderr, "taga: out of memory\n");
        rc = 1;
        goto done;
    }
    if (o->save_state || o->load_state) {
        if (!(compat = snapshot_compat_text(l.root))) {
            fprintf(stderr, "taga: out of memory\n");
            rc = 1;
            goto done;
        }
    }
    snapshot_info info = { TAGA_VERSION, compat, NULL, 0, 0 };
    if (o->load_state && (rc = load_state(o, s, &info, &ld))) goto done;
    /* a time the run never reaches would save where it ends, as if no time were given */
    long last_k = lround(p->duration / p->dt), at_k = o->save_at >= 0 ? lround(o->save_at / p->dt) : -1;
    if (at_k > last_k || (at_k >= 0 && at_k < ld.step)) {
        fprintf(stderr, "taga: --save-state-at %g: %s (allowed: from %g to run.duration = %g s; without "
                "--save-state-at the state is saved where the run ends)\n", o->save_at,
                at_k > last_k ? "past the run's end" : "before the loaded state's time", ld.t, p->duration);
        rc = 2;
        goto done;
    }
    if (output_open(&out, outdir, o->trace, !o->nosync, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        rc = 1;
        goto done;
    }
    opened = 1;
    if (o->trace_columns && output_trace_select(&out, p, o->trace_columns, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        rc = 2;
        goto done;
    }
    int progress = o->quiet ? 0 : o->progress >= 0 ? o->progress : isatty(2);
    long trace_k = lround(p->trace_every / p->dt);
    if (trace_k < 1) trace_k = 1;
    long nsteps = lround(p->duration / p->dt);
    long progress_k = lround(1.0 / p->dt);
    long save_k = o->save_at >= 0 ? lround(o->save_at / p->dt) : -1;
    if (o->load_state && !ld.changes && !o->trace_from_state) output_trace_raw(&out, ld.trace, ld.trace_len);
    else { /* from the start, or from a state where this run changes something: from its time */
        output_trace_header(&out, p);
        output_trace_row(&out, s);
    }
    int over = ld.over;
    if (o->dump) {
        if (dump_open(&dump, o->dump, p, !o->nosync, &err)) {
            fprintf(stderr, "taga: %s\n", err.msg);
            rc = 1;
            goto done;
        }
        sim_evaluate(s);
        dump_row(&dump, s);
    }
    double t0 = now();
    while (!over && s->step < nsteps) {
        if (o->save_state && (s->step == save_k || (o->save_at_change && schedule_would_fire(s)))) break;
        int done = odeguard_step(s); /* an ODE failure: exploded, with ODE's message */
        if (s->step % trace_k == 0) output_trace_row(&out, s);
        if (o->dump && (s->step <= DUMP_FIRST_STEPS || s->step % trace_k == 0)) dump_row(&dump, s);
        if (progress && s->step % progress_k == 0) {
            double el = now() - t0;
            fprintf(stderr, "\rtaga: t = %6.1f / %.1f s  x = %6.2f m  %5.1fx real time ", s->t, p->duration,
                    s->s.cog[0], el > 0 ? s->t / el : 0);
        }
        if (done) over = 1;
    }
    double wall = now() - t0;
    if (progress) fprintf(stderr, "\n");
    if (o->save_state && !s->failure) {
        /* before outcome_finish, which closes the open stride */
        info.over = !over ? 0 : s->stop_reason != STOP_NONE ? SNAPSHOT_STOPPED : 1;
        info.trace = o->trace ? output_trace_text(&out, &info.trace_len) : NULL;
        if (o->trace && !info.trace) {
            fprintf(stderr, "taga: --save-state %s: cannot read back trace.csv\n", o->save_state);
            rc = 1;
        } else if (snapshot_save(o->save_state, s, &info, &err)) {
            fprintf(stderr, "taga: %s\n", err.msg);
            rc = 1;
        } else saved = 1;
        free((char *)info.trace);
        if (rc) goto done; /* the state could not be written: neither are the run's files */
    }
    /* the last step's row when the run ended off the trace's grid: after the state, which a
     * run that goes on from it continues on the grid */
    if (over && s->step % trace_k != 0) output_trace_row(&out, s);
    outcome_finish(s);
    if (s->failure) { /* not the walker's doing: the run could not go on or end (out of memory) */
        fprintf(stderr, "taga: the run stopped at t = %.4f s: %s\n", s->t, s->failure);
        rc = 1;
        goto done;
    }
    if (!(sum = run_summary(o, s, hash, wall, saved, &ld))) {
        fprintf(stderr, "taga: out of memory\n");
        rc = 1;
    } else if (dump_close(&dump, 1, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        rc = 1;
    } else if (attach_groups(&l)) {
        fprintf(stderr, "taga: out of memory\n");
        rc = 1;
    } else if (output_finish(&out, s, l.root, sum, &err)) {
        fprintf(stderr, "taga: %s\n", err.msg);
        rc = 1;
    } else if (!o->quiet) {
        json_t *sp = json_object_get(sum, "mean_speed"), *per = json_object_get(sum, "stride_period");
        fprintf(stderr, "taga: %s: %s after %.2f s, distance %.2f m", p->model_name, measures_outcome(s), s->t,
                json_real_value(json_object_get(sum, "distance")));
        if (json_is_real(sp)) fprintf(stderr, ", speed %.3f m/s", json_real_value(sp));
        if (json_is_real(per)) fprintf(stderr, ", stride %.3f s", json_real_value(per));
        fprintf(stderr, "; %.1fx real time; results in %s\n", wall > 0 ? s->t / wall : 0, outdir);
    }
done:
    dump_close(&dump, 0, &err);
    if (opened) output_abort(&out);
    json_decref(sum);
    free(ld.trace);
    free(compat);
    sim_destroy(s);
    unload(&l);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "%s", USAGE); return 2; }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        printf("%s%s", USAGE, HELP);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("taga %s (ODE %s %s, SUNDIALS %s; build: %s)\n", TAGA_VERSION, TAGA_ODE_VERSION,
               dCheckConfiguration("ODE_double_precision") ? "double precision" : "single precision",
               TAGA_SUNDIALS_VERSION, TAGA_BUILD);
        return 0;
    }
    if (!strcmp(argv[1], "params-reference")) {
        if (argc > 2) return bad("params-reference takes no arguments (found %s)", argv[2]);
        if (paramsdoc_write(stdout)) { fprintf(stderr, "taga: params-reference: cannot write the output\n"); return 1; }
        return 0;
    }
    if (strcmp(argv[1], "run") && strcmp(argv[1], "check") && strcmp(argv[1], "resolve") && strcmp(argv[1], "floquet"))
        return bad("unknown command '%s'", argv[1]);
    opts o;
    int rc = parse_args(argc, argv, &o);
    int ode = !rc;
    if (ode && !dInitODE2(0)) { /* once for the process */
        fprintf(stderr, "taga: ODE could not be initialised\n");
        opts_free(&o);
        return 1;
    }
    if (!rc && o.help) {
        printf("%s%s", USAGE, HELP);
        rc = -1;
    }
    if (!rc) {
        if (!strcmp(o.cmd, "run")) rc = cmd_run(&o);
        else if (!strcmp(o.cmd, "floquet")) rc = cmd_floquet(&o);
        else if (!strcmp(o.cmd, "check")) rc = cmd_check(&o);
        else rc = cmd_resolve(&o);
    }
    if (ode) odeguard_close(); /* dCloseODE, unless ODE failed under a guard */
    opts_free(&o);
    return rc < 0 ? 0 : rc;
}
