/* odeguard: ODE's failures as results instead of an aborted process (odeguard.c).
 *
 * ODE reports a failed check (a bad mass, a NaN in a matrix, a broken invariant) through its
 * error and debug handlers and then calls exit() or abort(). These functions install handlers
 * that leave the failing ODE call with longjmp back to a setjmp point around the ODE calls of
 * the set-up and of each step: at set-up the model is refused (exit 2, ODE's message), during a
 * run the walker has exploded (events.csv and summary.json give ODE's message). ODE's
 * non-fatal messages go to standard error, prefixed "taga: ODE message", the first few of a run.
 */
#ifndef TAGA_ODEGUARD_H
#define TAGA_ODEGUARD_H

#include <stddef.h>

#include "sim.h"

/* sim_create under the guard. An ODE failure: NULL and err = "ODE refused the model: ...". */
tg_sim *odeguard_create(const tg_params *p, tg_registry *reg, yt_error *err);

/* sim_step under the guard. An ODE failure ends the run as exploded: the event "exploded"
 * with "ODE: <message>", and 1 (the run is over). */
int odeguard_step(tg_sim *s);

/* dCloseODE, unless a guarded call of this thread failed: ODE's state is then not whole (the
 * failed step's job is still in its threading's job list) and dCloseODE would fail an assertion
 * of its own; the process is about to end, so nothing is closed. Called once, at the end. */
void odeguard_close(void);

/* fn(arg) under the guard: 0, or -1 with ODE's message in msg (the tests use it). */
int odeguard_call(void (*fn)(void *), void *arg, char *msg, size_t n);

#endif
