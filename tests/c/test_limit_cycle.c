/* test_limit_cycle.c: the eigenvalue routine on matrices with known eigenvalues, the return-map
 * distance and the convergence rule on a synthetic sequence of strides, the horizon stable
 * rule, and the Floquet estimate on linear maps with known multipliers (no ODE). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "eig.h"
#include "floquet.h"
#include "measures.h"
#include "poincare.h"

/* ---- eigenvalues ---------------------------------------------------------------------- */

/* Every expected eigenvalue (er, ei) is found once among (wr, wi), within tol. */
static int same_spectrum(int n, const double *wr, const double *wi, const double *er, const double *ei, double tol)
{
    int used[64] = { 0 };
    for (int k = 0; k < n; k++) {
        int hit = -1;
        for (int j = 0; j < n; j++)
            if (!used[j] && hypot(wr[j] - er[k], wi[j] - ei[k]) <= tol) { hit = j; break; }
        if (hit < 0) {
            fprintf(stderr, "eigenvalue %g%+gi not found among:", er[k], ei[k]);
            for (int j = 0; j < n; j++) fprintf(stderr, " %g%+gi", wr[j], wi[j]);
            fprintf(stderr, "\n");
            return 0;
        }
        used[hit] = 1;
    }
    return 1;
}

/* A = Q B Q^T with Q = I - 2 v v^T / v^T v (orthogonal): the eigenvalues of B. */
static void similar(int n, const double *B, const double *v, double *A)
{
    double Q[64 * 64], T[64 * 64], vv = 0;
    for (int i = 0; i < n; i++) vv += v[i] * v[i];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) Q[i * n + j] = (i == j) - 2 * v[i] * v[j] / vv;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++) s += Q[i * n + k] * B[k * n + j];
            T[i * n + j] = s;
        }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++) s += T[i * n + k] * Q[j * n + k];
            A[i * n + j] = s;
        }
}

static void eigenvalues_known(void)
{
    double wr[64], wi[64];
    /* 1 x 1 and a triangular matrix: the diagonal */
    double a1[1] = { -3.5 };
    CHECK(eig_nonsym(1, a1, wr, wi) == 0 && wr[0] == -3.5 && wi[0] == 0);
    double tri[9] = { 2, 5, -1, 0, -1, 7, 0, 0, 0.5 };
    double etr[3] = { 2, -1, 0.5 }, ezero[8] = { 0 };
    CHECK(eig_nonsym(3, tri, wr, wi) == 0 && same_spectrum(3, wr, wi, etr, ezero, 1e-12));
    /* a rotation and scaling: r (cos t +- i sin t) */
    double r = 0.9, t = 0.7;
    double rot[4] = { r * cos(t), -r * sin(t), r * sin(t), r * cos(t) };
    double erot[2] = { r * cos(t), r * cos(t) }, eirot[2] = { r * sin(t), -r * sin(t) };
    CHECK(eig_nonsym(2, rot, wr, wi) == 0 && same_spectrum(2, wr, wi, erot, eirot, 1e-12));
    /* the companion matrix of (x - 1)(x + 2)(x^2 + 2x + 5) = x^4 + 3x^3 + 5x^2 + x - 10 */
    double comp[16] = { -3, -5, -1, 10, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 };
    double ec[4] = { 1, -2, -1, -1 }, eic[4] = { 0, 0, 2, -2 };
    CHECK(eig_nonsym(4, comp, wr, wi) == 0 && same_spectrum(4, wr, wi, ec, eic, 1e-9));
    /* a 7 x 7 block diagonal, two complex pairs among reals of mixed sizes, hidden by an
     * orthogonal similarity */
    int n = 7;
    double B[49] = { 0 }, A[49], v[7] = { 1, -2, 0.5, 3, 1, -1, 2 };
    B[0 * 7 + 0] = 1.2;
    B[1 * 7 + 1] = 0.3; B[1 * 7 + 2] = -0.8; B[2 * 7 + 1] = 0.5; B[2 * 7 + 2] = 0.3; /* 0.3 +- i sqrt(0.4) */
    B[3 * 7 + 3] = -0.95;
    B[4 * 7 + 4] = 1e-3;
    B[5 * 7 + 5] = -0.2; B[5 * 7 + 6] = 2.0; B[6 * 7 + 5] = -0.02; B[6 * 7 + 6] = -0.2; /* -0.2 +- 0.2i */
    for (int i = 0; i < 7; i++)
        for (int j = i + 1; j < 7; j++)
            if (!(i == 1 && j == 2) && !(i == 5 && j == 6)) B[i * 7 + j] = 0.1 * (i + 1) - 0.05 * j; /* upper part */
    similar(n, B, v, A);
    double eb[7] = { 1.2, 0.3, 0.3, -0.95, 1e-3, -0.2, -0.2 };
    double eib[7] = { 0, sqrt(0.4), -sqrt(0.4), 0, 0, 0.2, -0.2 };
    CHECK(eig_nonsym(n, A, wr, wi) == 0 && same_spectrum(n, wr, wi, eb, eib, 1e-9));
    /* sorted by modulus, a pair's positive imaginary part first */
    eig_sort(n, wr, wi);
    CHECK_NEAR(wr[0], 1.2, 1e-9);
    CHECK_NEAR(wr[1], -0.95, 1e-9);
    CHECK(wi[2] > 0 && wi[3] < 0 && fabs(wr[2] - 0.3) < 1e-9);
    for (int k = 1; k < n; k++) CHECK(hypot(wr[k], wi[k]) <= hypot(wr[k - 1], wi[k - 1]) + 1e-12);
    /* a Jordan block of size 3: the triple root, to the accuracy a defective one allows */
    double jb[9] = { 0.5, 1, 0, 0, 0.5, 1, 0, 0, 0.5 }, ej[3] = { 0.5, 0.5, 0.5 };
    CHECK(eig_nonsym(3, jb, wr, wi) == 0 && same_spectrum(3, wr, wi, ej, ezero, 1e-5));
    /* a larger random-looking matrix: the trace and the determinant's sign follow */
    double big[40 * 40], trace = 0, sum = 0;
    unsigned seed = 12345;
    for (int i = 0; i < 40 * 40; i++) {
        seed = seed * 1103515245u + 12345u;
        big[i] = ((seed >> 8) % 2001) / 1000.0 - 1.0;
    }
    for (int i = 0; i < 40; i++) trace += big[i * 40 + i];
    CHECK(eig_nonsym(40, big, wr, wi) == 0);
    for (int i = 0; i < 40; i++) sum += wr[i];
    CHECK_NEAR(sum, trace, 1e-9);
    /* refused: n < 1, a non-finite entry */
    double bad[4] = { 1, NAN, 0, 1 };
    CHECK(eig_nonsym(0, bad, wr, wi) == -1);
    CHECK(eig_nonsym(2, bad, wr, wi) == -1);
}

/* ---- the return map on a synthetic walk ---------------------------------------------------- */

/* A model of one segment (the root, 1 m long) and one neuron: 7 components (root.y,
 * angle.body, root.vx, root.vy, rate.body, u.n, v.n). */
static tg_params *one_body(void)
{
    tg_params *p = calloc(1, sizeof *p);
    p->nseg = 1;
    snprintf(p->seg[0].name, TG_NAME, "body");
    p->seg[0].length = 1;
    p->nneuron = 1;
    snprintf(p->neuron[0], TG_NAME, "n");
    p->ground = GROUND_ODE;
    p->filter = FILTER_OFF;
    p->dphi_kind = DPHI_COG_VELOCITY;
    p->settle_time = 2.0;
    p->lc_tol = 0.5;
    p->lc_strides = 3;
    p->min_speed = 0.5;
    p->after_settle = 0.5;
    p->last_cycles = 3;
    return p;
}

/* n strides of period T from t0, the reduced state at the start of stride i being base + d[i]
 * times (1, 0, ...) in units of the root height's scale (0.01 m), and the end state of the
 * last one base + d[n]; their return-map distances set as outcome.c sets them. Each stride
 * walks 1 m, with the global states in order and no flight. */
static tg_sim *walk(tg_params *p, int n, double t0, double T, const double *d)
{
    tg_sim *s = calloc(1, sizeof *s);
    s->p = s->model = p;
    s->stride = calloc((size_t)n, sizeof *s->stride);
    s->seq = calloc(6 * (size_t)n, sizeof *s->seq);
    sec_layout L;
    poincare_layout(p, &L);
    for (int i = 0; i <= n; i++) {
        tg_stride *st = i < n ? &s->stride[i] : &s->cur_stride;
        st->t0 = t0 + i * T;
        st->t1 = st->t0 + T;
        st->x0 = i * 1.0;
        st->x1 = st->x0 + 1.0;
        st->n = 100;
        st->sec_ok = 1;
        for (int k = 0; k < L.n; k++) st->sec[k] = 0.1 * k;
        st->sec[0] += d[i] * SEC_SCALE_LENGTH;
        if (i > 0) s->stride[i - 1].rm_dist = poincare_distance(&L, s->stride[i - 1].sec, st->sec);
        for (int k = 0; k < 6 && i < n; k++) s->seq[6 * i + k] = (tg_state_change){ st->t0 + k * T / 6, k + 1 };
    }
    s->nstride = (size_t)n;
    s->nseq = 6 * (size_t)n;
    s->t = t0 + n * T;
    return s;
}

static void done(tg_sim *s)
{
    free(s->stride);
    free(s->seq);
    free(s);
}

static void return_map_distance(void)
{
    tg_params *p = one_body();
    sec_layout L;
    poincare_layout(p, &L);
    CHECK(L.n == 7 && L.npos == 2);
    char nm[64];
    poincare_name(p, &L.c[1], nm, sizeof nm);
    CHECK(!strcmp(nm, "angle.body"));
    poincare_name(p, &L.c[5], nm, sizeof nm);
    CHECK(!strcmp(nm, "u.n"));
    /* the scaled RMS: 1 cm of height and 0.1 of u, in 7 components: sqrt((1 + 1) / 7) */
    double a[7] = { 0 }, b[7] = { 0 };
    b[0] = 0.01;
    b[5] = 0.1;
    CHECK_NEAR(poincare_distance(&L, a, b), sqrt(2.0 / 7), 1e-12);
    CHECK_NEAR(poincare_distance(&L, b, a), sqrt(2.0 / 7), 1e-12);
    CHECK(poincare_distance(&L, a, a) == 0);
    /* Taga's spring ground adds two anchor components per contact point, the sensed filter one
     * rate per segment, the global angle's filter and difference one each */
    p->ncontact = 2;
    p->ground = GROUND_SPRING;
    p->filter = FILTER_SENSED;
    p->dphi_filter_tau = 0.1;
    p->dphi_kind = DPHI_DIFFERENCE;
    poincare_layout(p, &L);
    CHECK(L.n == 7 + 4 + 1 + 2);
    free(p);
}

static void convergence(void)
{
    tg_params *p = one_body();
    /* distances (root height steps, in cm) 10, 5, 2, 1.1, 0.3, 0.2, 0.1, 0.05: the distances
     * are |d[i+1] - d[i]| / sqrt(7); below tol 0.5 from stride 3 on */
    double d[9] = { 0, 10, 15, 17, 18.1, 18.4, 18.6, 18.7, 18.75 };
    tg_sim *s = walk(p, 8, 1.0, 1.0, d);
    for (int i = 0; i < 8; i++) CHECK_NEAR(s->stride[i].rm_dist, fabs(d[i + 1] - d[i]) / sqrt(7), 1e-9);
    /* strides 3..7 have distances 0.416, 0.113, 0.076, 0.038, 0.019 (< 0.5): 3 in a row at
     * stride 5, whose window of heel strikes (d = 17 .. 18.6: 1.6 cm, 0.60) is still too wide;
     * stride 6's (18.1 .. 18.7: 0.6 cm, 0.23) is not */
    CHECK(poincare_converged(s, 0, 0.5, 3) == 6);
    for (int i = 0; i < 8; i++) s->stride[i].t_close = s->stride[i].t1 + 0.02;
    double at;
    CHECK(measures_converged(s, &at) == 6);
    CHECK_NEAR(at, s->stride[6].t1 + 0.02, 1e-12);
    /* only strides after the start-up count (settle_time): from t = 6, strides 5.. */
    CHECK(poincare_converged(s, 6.0, 0.5, 3) == 7);
    CHECK(poincare_converged(s, 6.5, 0.5, 3) == -1); /* only 2 strides left */
    /* a tighter tolerance is never met; more strides neither */
    CHECK(poincare_converged(s, 0, 0.01, 3) == -1);
    CHECK(poincare_converged(s, 0, 0.5, 9) == -1);
    /* an unknown section (NaN distance) starts the count again */
    s->stride[5].rm_dist = NAN;
    CHECK(poincare_converged(s, 0, 0.5, 3) == -1);
    s->stride[5].rm_dist = 0.076;
    /* a slow drift: every step below tol, the window not */
    double drift[9] = { 0, 1, 2, 3, 4, 5, 6, 7, 8 }; /* 1 cm a stride: 0.378 each, 3 strides 1.13 */
    tg_sim *w = walk(p, 8, 1.0, 1.0, drift);
    CHECK(w->stride[4].rm_dist < 0.5);
    CHECK(poincare_converged(w, 0, 0.5, 3) == -1);
    CHECK(poincare_converged(w, 0, 0.5, 1) == 0); /* one stride: its two ends, 0.378 apart */
    /* a scheduled change that has not come yet: no convergence */
    p->nsched = 1;
    CHECK(measures_converged(s, &at) == -1 && isnan(at));
    p->nsched = 0;
    done(s);
    done(w);
    free(p);
}

static void stable_horizon_rule(void)
{
    tg_params *p = one_body();
    p->stable_rule = STABLE_HORIZON;
    p->horizon = 30;
    p->hold_time = 5;
    double d[41];
    for (int i = 0; i <= 40; i++) d[i] = 0;
    tg_sim *s = walk(p, 40, 1.0, 1.0, d); /* a perfect cycle, 1 m/s, to t = 41 */
    for (size_t i = 0; i < s->nstride; i++) s->stride[i].t_close = s->stride[i].t1;
    double since;
    int early = -1;
    CHECK(measures_stable_rule(s, &since, &early) == 1 && early == 0); /* lasted the horizon (2 + 30) */
    CHECK_NEAR(since, 2.0, 0);
    CHECK_NEAR(measures_horizon_end(s), 32.0, 1e-12); /* where a run may stop: the verdict is decided */
    /* a run that ends within half a step of the horizon has lasted it (its last step is the nearest) */
    double t_end = s->t;
    p->dt = 1.3e-4; /* the fixture's dt is 0, which would make these half-step checks vacuous */
    s->t = 32.0 - 0.4 * p->dt;
    CHECK(measures_stable_rule(s, &since, &early) == 1 && early == 0);
    CHECK(measures_horizon_passed(s));          /* where outcome_track stops the run */
    s->t = 32.0 - 0.6 * p->dt;
    CHECK(!measures_horizon_passed(s));         /* more than half a step before it: not yet */
    s->t = t_end;
    /* ended at t = 20 without falling: stable early, since it had converged (at 5) */
    s->t = 20;
    s->nstride = 19;
    CHECK(measures_stable_rule(s, &since, &early) == 1 && early == 1);
    /* the same without convergence: too short to judge */
    p->lc_strides = 50;
    CHECK(measures_stable_rule(s, &since, &early) == -1);
    p->lc_strides = 3;
    /* a fall before the horizon: not stable, converged or not */
    s->fallen = 1;
    s->fall_time = 19.5;
    CHECK(measures_stable_rule(s, &since, &early) == 0);
    s->fallen = 0;
    /* a flight phase in one of the last strides */
    s->stride[17].flight = 0.01;
    CHECK(measures_stable_rule(s, &since, &early) == 0);
    s->stride[17].flight = 0;
    /* a global state out of order in the last strides */
    s->seq[6 * 17 + 3].state = 5;
    CHECK(measures_stable_rule(s, &since, &early) == 0);
    CHECK(measures_states_in_order(s, s->stride[10].t0, s->stride[16].t1) == 1);
    CHECK(measures_states_in_order(s, s->stride[15].t0, s->stride[18].t1) == 0);
    s->seq[6 * 17 + 3].state = 4;
    /* too slow */
    p->min_speed = 2;
    CHECK(measures_stable_rule(s, &since, &early) == 0);
    p->min_speed = 0.5;
    /* the hold rule (the default) is not the horizon rule: 20 s > 2 + 5 is enough for it */
    p->stable_rule = STABLE_HOLD;
    CHECK(measures_stable_rule(s, &since, &early) == 1 && early == 0);
    CHECK(measures_horizon_end(s) == -1); /* the hold rule has no horizon to stop at */
    CHECK(!measures_horizon_passed(s));
    done(s);
    free(p);
}

/* ---- Floquet on linear maps -------------------------------------------------------------- */

typedef struct {
    int n;
    double A[36];  /* the map's linear part */
    double q;      /* a quadratic term, which central differences cancel */
    double g[6];   /* the section g . x = 0 (g[0] = 1: component 0 is the dependent one) */
} lin_map;

static int lin_apply(void *ctx, const double *x, double *y)
{
    lin_map *m = ctx;
    for (int r = 0; r < m->n; r++) {
        y[r] = 0;
        for (int c = 0; c < m->n; c++) y[r] += m->A[r * m->n + c] * x[c];
        y[r] += m->q * x[1] * x[1];
    }
    return 0;
}

static int lin_project(void *ctx, double *x)
{
    lin_map *m = ctx;
    double s = 0;
    for (int c = 1; c < m->n; c++) s += m->g[c] * x[c];
    x[0] = -s / m->g[0];
    return 0;
}

/* inverse by Gauss-Jordan (no pivoting needed for the matrices below) */
static void inverse(int n, const double *S, double *Si)
{
    double a[6 * 12];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 2 * n; j++) a[i * 2 * n + j] = j < n ? S[i * n + j] : (j - n == i);
    for (int c = 0; c < n; c++) {
        double piv = a[c * 2 * n + c];
        for (int j = 0; j < 2 * n; j++) a[c * 2 * n + j] /= piv;
        for (int i = 0; i < n; i++)
            if (i != c) {
                double f = a[i * 2 * n + c];
                for (int j = 0; j < 2 * n; j++) a[i * 2 * n + j] -= f * a[c * 2 * n + j];
            }
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) Si[i * n + j] = a[i * 2 * n + n + j];
}

static void mul(int n, const double *A, const double *B, double *C)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++) s += A[i * n + k] * B[k * n + j];
            C[i * n + j] = s;
        }
}

static void floquet_linear(void)
{
    /* a map with known multipliers: J comes out as A (in scaled units), whatever eps (central
     * differences are exact on the quadratic term, whose slope is 0 at x0) */
    lin_map m = { .n = 4, .q = 0.7 };
    double D[16] = { 0.9, 0, 0, 0, 0, -0.4, 0, 0, 0, 0, 0.2, -0.5, 0, 0, 0.5, 0.2 };
    double S[16] = { 1, 0.2, 0, 0.1, 0, 1, 0.3, 0, 0.5, 0, 1, 0.2, 0, 0.1, 0, 1 }, Si[16], T[16];
    inverse(4, S, Si);
    mul(4, S, D, T);
    mul(4, T, Si, m.A);
    double x0[4] = { 0.1, 0, 0.3, 0.05 }, scale[4] = { 1, 0.01, 0.1, 2 }, J[16], wr[4], wi[4];
    int bad = 0;
    CHECK(floquet_jacobian(lin_apply, NULL, &m, 4, -1, x0, scale, 1e-3, J, &bad) == 0);
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) CHECK_NEAR(J[r * 4 + c], m.A[r * 4 + c] * scale[c] / scale[r], 1e-7);
    CHECK(eig_nonsym(4, J, wr, wi) == 0);
    double e[4] = { 0.9, -0.4, 0.2, 0.2 }, ei[4] = { 0, 0, 0.5, -0.5 };
    CHECK(same_spectrum(4, wr, wi, e, ei, 1e-7));

    /* a Poincare map: the linear flow map Phi (eigenvalue 1 along the flow f, the others mu)
     * followed by the projection back onto the section g . x = 0 along f. On the section's own
     * coordinates (component 0 fixed by the constraint) the multipliers are the mu, without
     * the trivial 1. */
    int n = 5;
    double Dn[25] = { 0 }, Sn[25], Sni[25], Tn[25], Phi[25];
    Dn[0] = 1;                              /* along the flow */
    Dn[6] = 0.6; Dn[7] = -0.3; Dn[11] = 0.3; Dn[12] = 0.6; /* 0.6 +- 0.3i */
    Dn[18] = -0.8;
    Dn[24] = 0.05;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) Sn[i * n + j] = (i == j) + (j == 0 ? 0.3 * (i + 1) : 0) + (i < j ? 0.1 : 0);
    inverse(n, Sn, Sni);
    mul(n, Sn, Dn, Tn);
    mul(n, Tn, Sni, Phi);
    double f[5], g[5] = { 1, 0.3, -0.2, 0.1, 0.4 }, gf = 0;
    for (int i = 0; i < n; i++) f[i] = Sn[i * n + 0]; /* the first column: the flow direction */
    for (int i = 0; i < n; i++) gf += g[i] * f[i];
    lin_map P = { .n = n, .q = 0 };
    memcpy(P.g, g, sizeof g);
    for (int i = 0; i < n; i++) /* P = (I - f g^T / g.f) Phi */
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++) s += ((i == k) - f[i] * g[k] / gf) * Phi[k * n + j];
            P.A[i * n + j] = s;
        }
    double xs[5] = { 0 }, sc[5] = { 1, 1, 1, 1, 1 }, Jm[16], mr[4], mi[4];
    CHECK(floquet_jacobian(lin_apply, lin_project, &P, n, 0, xs, sc, 0.01, Jm, NULL) == 0);
    CHECK(eig_nonsym(4, Jm, mr, mi) == 0);
    double em[4] = { 0.6, 0.6, -0.8, 0.05 }, eim[4] = { 0.3, -0.3, 0, 0 };
    CHECK(same_spectrum(4, mr, mi, em, eim, 1e-9));
    /* the whole map's Jacobian has the same multipliers and a 0 for the flow direction */
    double Jf[25], fr[5], fi[5];
    CHECK(floquet_jacobian(lin_apply, NULL, &P, n, -1, xs, sc, 0.01, Jf, NULL) == 0);
    CHECK(eig_nonsym(n, Jf, fr, fi) == 0);
    double ef[5] = { 0.6, 0.6, -0.8, 0.05, 0 }, eif[5] = { 0.3, -0.3, 0, 0, 0 };
    CHECK(same_spectrum(n, fr, fi, ef, eif, 1e-9));
}

static int failing(void *ctx, const double *x, double *y)
{
    (void)ctx;
    (void)y;
    return x[2] > 0.5 ? -1 : 0;
}

static void floquet_failure(void)
{
    double x[3] = { 0, 0, 0.4 }, sc[3] = { 1, 1, 1 }, J[9];
    int bad = -1;
    CHECK(floquet_jacobian(failing, NULL, NULL, 3, -1, x, sc, 0.2, J, &bad) == -1 && bad == 2);
}

void tests_limit_cycle(void)
{
    run_test("eig: matrices with known eigenvalues", eigenvalues_known);
    run_test("poincare: the return-map distance", return_map_distance);
    run_test("poincare: convergence on a synthetic walk", convergence);
    run_test("measures: the horizon stable rule", stable_horizon_rule);
    run_test("floquet: linear maps with known multipliers", floquet_linear);
    run_test("floquet: a failing map names its column", floquet_failure);
}
