/* odeguard.c: ODE's error and debug handlers leave through longjmp (see include/odeguard.h).
 *
 * ODE's handlers are process-wide function pointers without user data, so the innermost guard
 * of the thread is kept in a thread-local pointer; it is set only while a guarded call runs.
 */
#include "odeguard.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "events.h"

#define ODE_MESSAGES_SHOWN 3

typedef struct guard {
    jmp_buf jb;
    char msg[160];
    struct guard *outer;
} guard;

static _Thread_local guard *current;
static _Thread_local int messages; /* ODE's non-fatal messages since the last set-up */
static _Thread_local int failed;   /* a guarded call was left by longjmp (odeguard_close) */

static void on_failure(int num, const char *fmt, va_list ap, const char *kind)
{
    if (!current) { /* an ODE call outside every guard: still no abort */
        fprintf(stderr, "taga: ODE %s %d: ", kind, num);
        vfprintf(stderr, fmt, ap);
        fprintf(stderr, "\n");
        exit(1);
    }
    vsnprintf(current->msg, sizeof current->msg, fmt, ap);
    longjmp(current->jb, 1);
}

static void on_error(int num, const char *fmt, va_list ap) { on_failure(num, fmt, ap, "error"); }
static void on_debug(int num, const char *fmt, va_list ap) { on_failure(num, fmt, ap, "internal error"); }

static void on_message(int num, const char *fmt, va_list ap)
{
    (void)num;
    if (++messages > ODE_MESSAGES_SHOWN) return;
    fprintf(stderr, "taga: ODE message: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, messages == ODE_MESSAGES_SHOWN ? " (further ODE messages are not shown)\n" : "\n");
}

static void install(void)
{
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
    dSetMessageHandler(on_message);
}

int odeguard_call(void (*fn)(void *), void *arg, char *msg, size_t n)
{
    install();
    guard g;
    g.msg[0] = 0;
    g.outer = current;
    current = &g;
    if (setjmp(g.jb)) {
        current = g.outer;
        failed = 1;
        if (msg) snprintf(msg, n, "%s", g.msg);
        return -1;
    }
    fn(arg);
    current = g.outer;
    return 0;
}

typedef struct {
    const tg_params *p;
    tg_registry *reg;
    yt_error *err;
    tg_sim *s;
} create_args;

static void create_fn(void *a)
{
    create_args *c = a;
    c->s = sim_create(c->p, c->reg, c->err);
}

tg_sim *odeguard_create(const tg_params *p, tg_registry *reg, yt_error *err)
{
    create_args c = { p, reg, err, NULL };
    char msg[160];
    messages = 0;
    if (odeguard_call(create_fn, &c, msg, sizeof msg)) {
        /* the half-built world cannot be reached any more: the command ends with exit 2 */
        yt_fail(err, "ODE refused the model: %s (check the segments' masses, inertias and sizes)", msg);
        return NULL;
    }
    return c.s;
}

typedef struct {
    tg_sim *s;
    int done;
} step_args;

static void step_fn(void *a)
{
    step_args *st = a;
    st->done = sim_step(st->s);
}

int odeguard_step(tg_sim *s)
{
    step_args st = { s, 0 };
    char msg[160];
    if (odeguard_call(step_fn, &st, msg, sizeof msg)) {
        fprintf(stderr, "taga: ODE failed at t = %.4f s: %s\n", s->t, msg);
        char *where = strstr(msg, " [");
        if (where && strchr(where, ']') && !strchr(where, ']')[1]) *where = 0; /* ODE's " [file:line]" */
        s->exploded = 1;
        sim_event(s, "exploded", "ODE: %s", msg);
        return 1;
    }
    return st.done;
}

void odeguard_close(void)
{
    /* After a longjmp out of ODE its process-wide state is not whole: a failure inside
     * dWorldStep leaves the step's job in the default threading's job list, and dCloseODE's
     * assertion on it (m_job_list == NULL in ~dxtemplateJobListContainer) would reach the
     * debug handler outside every guard: exit 1 after a run that had written its results
     * (found by the fuzzer). The process ends next, and what dCloseODE would free goes with it. */
    if (!failed) dCloseODE();
}

