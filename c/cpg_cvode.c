/* cpg_cvode.c: the rhythm generator advanced by SUNDIALS CVODE, the accurate reference.
 *
 * The 2N states (u, then v) follow eq. 2.1-2.2 with the sensory input S and the global state
 * held over each physics step, as the Euler path holds them. CVODE integrates with BDF and
 * Newton iterations, the linear systems solved densely
 * with the exact Jacobian (numerics.cvode.linear_solver: dense) or with CVODE's diagonal
 * approximation of the Jacobian (diagonal). A stop time at the end of
 * each physics step keeps the solver from stepping past it with the old input. The solver's
 * history carries over from step to step; it is built anew only where the right-hand side
 * jumps: a change of global state, or a change of the neural parameters by the schedule.
 * Every SUNDIALS call is checked and a failure names the call (cvode_failure). It builds with
 * SUNDIALS 6 and 7 (7 removed realtype and CVodeSetErrHandlerFn, and takes a SUNComm).
 */
#include <cvode/cvode.h>
#include <cvode/cvode_diag.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "cpg_cvode.h"

#include <stdio.h>

#include "grow.h"

#if SUNDIALS_VERSION_MAJOR >= 7
#define TG_SUN_COMM SUN_COMM_NULL
#else
#define TG_SUN_COMM NULL
#endif

struct tg_cpg_cvode {
    SUNContext ctx;
    void *mem;
    N_Vector y;
    SUNMatrix A;
    SUNLinearSolver LS;
    int n, started, diagonal;
    double rtol, atol;
    long steps; /* internal steps over every reinitialisation */
    int flag;   /* the failing call's return flag */
    const char *failed; /* the SUNDIALS call that failed, or NULL */
    char why[96];
    double t;
    const tg_cpg *cpg;
    const double *S, *sg;
    /* The inputs since the last (re)initialisation, so that a saved state can rebuild the
     * solver's history bit for bit by replaying them (snapshot.c): the state it restarted
     * from, then per physics step t1, S and the global state. */
    double t_init, *x_init;
    double *log;    /* rows of 1 + n + TG_NSTATE doubles */
    size_t nlog, caplog;
};

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
    (void)t;
    tg_cpg_cvode *c = data;
    const double *x = N_VGetArrayPointer(y);
    double *dx = N_VGetArrayPointer(ydot);
    cpg_rhs(c->cpg, x, x + c->n, c->S, c->sg, dx, dx + c->n);
    return 0;
}

/* The Jacobian of eq. 2.1-2.2, exact where f is differentiable (f' = 1 above 0, else 0). */
static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *data, N_Vector t1, N_Vector t2,
                    N_Vector t3)
{
    (void)t; (void)fy; (void)t1; (void)t2; (void)t3;
    tg_cpg_cvode *c = data;
    const tg_cpg *g = c->cpg;
    const double *x = N_VGetArrayPointer(y);
    int n = c->n;
    SUNMatZero(J);
    for (int i = 0; i < n; i++) {
        double inv = 1.0 / g->tau[i];
        SM_ELEMENT_D(J, i, i) = -inv;
        if (x[n + i] > 0) SM_ELEMENT_D(J, i, n + i) = -g->beta * inv;
        SM_ELEMENT_D(J, n + i, n + i) = -1.0 / g->tv[i];
        if (x[i] > 0) SM_ELEMENT_D(J, n + i, i) = 1.0 / g->tv[i];
    }
    for (int m = 0; m <= TG_NSTATE; m++) {
        double scale = m == 0 ? 1.0 : c->sg[m - 1];
        if (scale == 0) continue;
        for (int i = 0; i < n; i++)
            for (int q = g->start[m][i]; q < g->start[m][i + 1]; q++) {
                int j = g->col[m][q];
                if (x[j] > 0) SM_ELEMENT_D(J, i, j) += scale * g->val[m][q] / g->tau[i];
            }
    }
    return 0;
}

#if SUNDIALS_VERSION_MAJOR < 7
static void quiet(int code, const char *module, const char *function, char *msg, void *data)
{
    (void)code; (void)module; (void)function; (void)msg; (void)data; /* failures are returned */
}
#endif

/* A SUNDIALS call's flag (0 success, < 0 failure; CVode's positive returns are successes):
 * on failure the call's name is kept for cvode_failure, and -1. */
static int ck(tg_cpg_cvode *c, int flag, const char *call)
{
    if (flag >= 0) return 0;
    c->flag = flag;
    c->failed = call;
    return -1;
}

/* A constructor's result: NULL is a failure of that call. */
static int ck_new(tg_cpg_cvode *c, const void *made, const char *call)
{
    return made ? 0 : ck(c, -1, call);
}

/* The solver proper, started at t0 from the state in c->y. Every restart builds it anew, so
 * that nothing of its history before the restart (the linear solver's Jacobian, step-size and
 * convergence estimates, which CVodeReInit keeps) carries over: the history since the last
 * restart is then all a saved state needs to rebuild it (cvode_replay). */
static void solver_free(tg_cpg_cvode *c)
{
    if (c->mem) CVodeFree(&c->mem);
    if (c->LS) SUNLinSolFree(c->LS);
    if (c->A) SUNMatDestroy(c->A);
    c->mem = NULL;
    c->LS = NULL;
    c->A = NULL;
}

static int solver_init(tg_cpg_cvode *c, double t0)
{
    solver_free(c);
    c->mem = CVodeCreate(CV_BDF, c->ctx);
    if (ck_new(c, c->mem, "CVodeCreate") ||
        ck(c, CVodeInit(c->mem, rhs, t0, c->y), "CVodeInit") ||
        ck(c, CVodeSStolerances(c->mem, c->rtol, c->atol), "CVodeSStolerances") ||
        ck(c, CVodeSetUserData(c->mem, c), "CVodeSetUserData") ||
        ck(c, CVodeSetMaxNumSteps(c->mem, 100000), "CVodeSetMaxNumSteps") ||
        ck(c, CVodeSetMaxErrTestFails(c->mem, 50), "CVodeSetMaxErrTestFails") ||
        ck(c, CVodeSetMaxConvFails(c->mem, 50), "CVodeSetMaxConvFails"))
        return -1;
#if SUNDIALS_VERSION_MAJOR < 7
    if (ck(c, CVodeSetErrHandlerFn(c->mem, quiet, NULL), "CVodeSetErrHandlerFn")) return -1;
#endif
    if (c->diagonal) return ck(c, CVDiag(c->mem), "CVDiag");
    c->A = SUNDenseMatrix(2 * c->n, 2 * c->n, c->ctx);
    if (ck_new(c, c->A, "SUNDenseMatrix")) return -1;
    c->LS = SUNLinSol_Dense(c->y, c->A, c->ctx);
    if (ck_new(c, c->LS, "SUNLinSol_Dense") ||
        ck(c, CVodeSetLinearSolver(c->mem, c->LS, c->A), "CVodeSetLinearSolver") ||
        ck(c, CVodeSetJacFn(c->mem, jacobian), "CVodeSetJacFn"))
        return -1;
    return 0;
}

tg_cpg_cvode *cvode_create(int n, double rtol, double atol, int diagonal)
{
    tg_cpg_cvode *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->n = n;
    c->rtol = rtol;
    c->atol = atol;
    c->diagonal = diagonal;
    c->x_init = calloc(2 * (size_t)n, sizeof *c->x_init);
    if (!c->x_init) goto fail;
    if (ck(c, SUNContext_Create(TG_SUN_COMM, &c->ctx), "SUNContext_Create")) goto fail;
#if SUNDIALS_VERSION_MAJOR >= 7
    /* failures are returned and named here: SUNDIALS' own handler would print them */
    if (ck(c, SUNContext_ClearErrHandlers(c->ctx), "SUNContext_ClearErrHandlers")) goto fail;
#endif
    c->y = N_VNew_Serial(2 * n, c->ctx);
    if (ck_new(c, c->y, "N_VNew_Serial")) goto fail;
    N_VConst(0.0, c->y);
    if (solver_init(c, 0.0)) goto fail;
    return c;
fail:
    cvode_free(c);
    return NULL;
}

static int log_input(tg_cpg_cvode *c, double t1, const double *S, const double *sg)
{
    size_t row = 1 + (size_t)c->n + TG_NSTATE;
    double *b = grow_to(c->log, &c->caplog, c->nlog + 1, row * sizeof *b, 1024);
    if (!b) return -1;
    c->log = b;
    double *r = c->log + c->nlog++ * row;
    r[0] = t1;
    memcpy(r + 1, S, (size_t)c->n * sizeof *S);
    memcpy(r + 1 + c->n, sg, TG_NSTATE * sizeof *sg);
    return 0;
}

int cvode_advance(tg_cpg_cvode *c, const tg_cpg *cpg, double *u, double *v, const double *S,
                  const double *sg, double t0, double t1, int restart)
{
    c->cpg = cpg;
    c->S = S;
    c->sg = sg;
    double *x = N_VGetArrayPointer(c->y);
    if (!c->started || restart) {
        long k = 0;
        if (c->started && ck(c, CVodeGetNumSteps(c->mem, &k), "CVodeGetNumSteps")) return -1;
        c->steps += k;
        for (int i = 0; i < c->n; i++) {
            x[i] = u[i];
            x[c->n + i] = v[i];
            c->x_init[i] = u[i];
            c->x_init[c->n + i] = v[i];
        }
        c->t_init = t0;
        c->nlog = 0;
        if (solver_init(c, t0)) return -1;
        c->started = 1;
    }
    if (log_input(c, t1, S, sg)) return ck(c, CV_MEM_FAIL, "growing the input log");
    if (ck(c, CVodeSetStopTime(c->mem, t1), "CVodeSetStopTime")) return -1;
    sunrealtype tret;
    if (ck(c, CVode(c->mem, t1, c->y, &tret, CV_NORMAL), "CVode")) return -1;
    for (int i = 0; i < c->n; i++) {
        u[i] = x[i];
        v[i] = x[c->n + i];
    }
    c->t = tret;
    return 0;
}

long cvode_steps(const tg_cpg_cvode *c)
{
    long n = 0;
    if (c && c->mem && c->started) CVodeGetNumSteps(c->mem, &n);
    return c ? c->steps + n : 0;
}

const char *cvode_failure(tg_cpg_cvode *c)
{
    if (!c) return "CVODE could not be created";
    if (!c->failed) return "no failure";
    char *name = CVodeGetReturnFlagName(c->flag); /* allocated by SUNDIALS */
    snprintf(c->why, sizeof c->why, "%s: %s", c->failed, name ? name : "failed");
    free(name);
    return c->why;
}

void cvode_free(tg_cpg_cvode *c)
{
    if (!c) return;
    solver_free(c);
    if (c->y) N_VDestroy(c->y);
    if (c->ctx) SUNContext_Free(&c->ctx);
    free(c->x_init);
    free(c->log);
    free(c);
}

int cvode_history(const tg_cpg_cvode *c, cvode_hist *h)
{
    memset(h, 0, sizeof *h);
    if (!c || !c->started) return 0;
    h->started = 1;
    h->steps_before = c->steps;
    h->t_init = c->t_init;
    h->x_init = c->x_init;
    h->log = c->log;
    h->nlog = c->nlog;
    return 0;
}

int cvode_replay(tg_cpg_cvode *c, const tg_cpg *cpg, const cvode_hist *h, double *u, double *v)
{
    if (!h->started) return 0;
    size_t row = 1 + (size_t)c->n + TG_NSTATE;
    double t0 = h->t_init;
    for (int i = 0; i < c->n; i++) {
        u[i] = h->x_init[i];
        v[i] = h->x_init[c->n + i];
    }
    c->started = 0;
    for (size_t k = 0; k < h->nlog; k++) {
        const double *r = h->log + k * row;
        if (cvode_advance(c, cpg, u, v, r + 1, r + 1 + c->n, t0, r[0], k == 0)) return -1;
        t0 = r[0];
    }
    c->steps = h->steps_before;
    /* the inputs now point into the replayed log: the next advance sets them again */
    c->S = c->sg = NULL;
    return 0;
}
