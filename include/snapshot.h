/* snapshot.h: a run's whole state in a file, to continue it bit for bit (snapshot.c).
 *
 * `taga run ... --save-state FILE --save-state-at T` ends the run at T (or just before its
 * first scheduled change, with `--save-state-at change`) and writes FILE; `taga run ...
 * --load-state FILE` continues from it. The continued run writes the same trace.csv,
 * events.csv and summary.json (timing fields aside) as the run that was never split.
 *
 * What a state holds: the parameters as the run began and as they are now (the schedule
 * writes into them), every ODE body (position, rotation, velocities, mass), the ground
 * records and spring anchors of the last step, the neurons, the filter and global-angle state,
 * the outcome tracking (touchdowns, strides, states, events), the schedule's position, ODE's
 * random seed, each CVODE solver's history as the inputs that built it (replayed on load), and
 * the trace rows written so far. Both realisations of the joints (numerics.planar) can be
 * saved: a body's rotation comes back bit for bit (snapshot.c, put_rotation). ODE joints are
 * rebuilt from the parameters, as at the start; contact joints live for one step only, so none
 * is open between steps.
 *
 * A state continues a run whose parameters are the same except `run.*`, the numbers of
 * scheduled changes that had not fired yet (their time or place, value, factor, ramp, force,
 * duration), and what only judges a run or decides where it ends (outcome.measure.horizon,
 * outcome.stop_when_converged): this is how every run of a sweep starts from one shared
 * prefix, and how a long confirmation of a sweep's verdict goes on from where the sweep's run
 * stopped early. Anything else that differs is refused with the first differing line.
 */
#ifndef TAGA_SNAPSHOT_H
#define TAGA_SNAPSHOT_H

#include <stddef.h>

#include "run.h"
#include "ytree.h"

/* The parameters a state must share with the run that continues it, as text (the resolved
 * tree without sources, `run` and `schedule`). Caller frees. */
char *snapshot_compat_text(const ynode *root);

typedef struct {
    const char *version;  /* the program's version: a state continues only on the same build */
    const char *compat;   /* snapshot_compat_text of the run's parameters */
    const char *trace;    /* trace.csv written so far (NULL: the run wrote none) */
    size_t trace_len;
    int over;             /* the run had ended when it was saved: 1 by the walker's doing (a
                           * fall, an explosion), SNAPSHOT_STOPPED by the stop rule */
} snapshot_info;

/* snapshot_info.over of a run that outcome.stop_when_converged ended (outcome_stop_rule): a
 * continuing run whose own rule would not end it there goes on from the state. */
#define SNAPSHOT_STOPPED 2

/* Write the state of s to path (atomically: path.part, fsync, rename). 0, or -1 with err. */
int snapshot_save(const char *path, tg_sim *s, const snapshot_info *info, yt_error *err);

/* What a loaded state brings besides the simulation: owned by the caller (free trace). */
typedef struct {
    char *trace;
    size_t trace_len;
    int has_trace, over;
    double t;  /* the state's time (s) and step, on this run's step grid */
    long step;
    double time_shift;  /* s: this run's clock minus the state's (another numerics.dt: at most dt/2) */
    int changes;        /* what this run changes where it goes on: LOAD_CHANGE paths, radii, added changes */
    char changed[1024]; /* the paths of those parameters, comma-separated */
} snapshot_loaded;

/* Restore the state in path into s, a simulation just created from the continuing run's
 * parameters (info->compat their text). 0, or -1 with err. The file is untrusted input: its
 * SHA-256 only shows it whole, so every count, index, flag and parameter in it is checked
 * against this run before it is used, and a state saved past this run's run.duration is
 * refused. */
int snapshot_load(const char *path, tg_sim *s, const snapshot_info *info, snapshot_loaded *out,
                  yt_error *err);

/* The same from the file's bytes (file, len), read elsewhere; path names it in messages (the
 * state fuzzer, tests/fuzz/fuzz_state.c). */
int snapshot_load_bytes(const char *path, const unsigned char *file, size_t len, tg_sim *s,
                        const snapshot_info *info, snapshot_loaded *out, yt_error *err);

#endif
