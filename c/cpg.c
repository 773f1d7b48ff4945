/* cpg.c: the neural rhythm generator, 14 (or any number of) neurons of eq. 2.1-2.2.
 *
 *   tau_i du_i/dt  = -u_i - beta f(v_i) + sum_j w0_ij f(u_j) + u0 + Q_i + S_i
 *   tau'_i dv_i/dt = -v_i + f(u_i),       Q_i = sum_k s_gk sum_j wk_ij f(u_j)
 *
 * The rhythmic input of Taga 1995 Part II ("the step cycle could be entrained by a rhythmic
 * input to the neural oscillators"), neurons.rhythmic_input, is added to u0 of each neuron with
 * its weight: d_i(t) = w_i A sin(2 pi t / T + phase), t the run's time. The integrators hold it
 * over the physics step, at the step's start, beside the sensory input (cpg_input).
 *
 * numerics.v_update selects tau'_i (eq. 2.1, the default) or tau_i (eq. 3.1 as printed) in
 * the v equation. The integrators: Euler (here) and CVODE (cpg_cvode.c); neural.c runs the
 * configured one over each physics step.
 */
#include <math.h>

#include "cpg.h"

static void compress(const double m[TG_MAX_NEURON][TG_MAX_NEURON], int n, int *start,
                     unsigned char *col, double *val)
{
    int k = 0;
    for (int i = 0; i < n; i++) {
        start[i] = k;
        for (int j = 0; j < n; j++)
            if (m[i][j] != 0) {
                col[k] = (unsigned char)j;
                val[k++] = m[i][j];
            }
    }
    start[n] = k;
}

void cpg_build(const tg_params *p, tg_cpg *c)
{
    c->n = p->nneuron;
    c->beta = p->beta;
    c->u0 = p->u0;
    for (int i = 0; i < c->n; i++) {
        c->tau[i] = p->tau[i];
        c->tv[i] = p->v_update == VUPD_TAU ? p->tau[i] : p->tau_prime[i];
    }
    c->drive_amp = p->rin_enabled ? p->rin_amplitude : 0;
    c->drive_period = p->rin_period;
    c->drive_phase = p->rin_phase;
    c->drive = 0;
    for (int i = 0; i < c->n; i++) {
        c->drive_w[i] = p->rin_enabled ? p->rin_weight[i] : 0;
        c->drive |= c->drive_amp != 0 && c->drive_w[i] != 0 && c->drive_period > 0;
    }
    compress(p->w0, c->n, c->start[0], c->col[0], c->val[0]);
    for (int k = 0; k < TG_NSTATE; k++) compress(p->wk[k], c->n, c->start[k + 1], c->col[k + 1], c->val[k + 1]);
}

/* sum over the compressed rows of matrix m: acc_i += scale * sum_j m_ij y_j */
static void add_rows(const tg_cpg *c, int m, double scale, const double *y, double *acc)
{
    const int *st = c->start[m];
    const unsigned char *col = c->col[m];
    const double *val = c->val[m];
    for (int i = 0; i < c->n; i++) {
        double a = 0;
        for (int q = st[i]; q < st[i + 1]; q++) a += val[q] * y[col[q]];
        acc[i] += scale * a;
    }
}

void cpg_rhs(const tg_cpg *c, const double *u, const double *v, const double *S, const double *sg,
             double *du, double *dv)
{
    int N = c->n;
    double y[TG_MAX_NEURON], in[TG_MAX_NEURON];
    for (int j = 0; j < N; j++) {
        y[j] = tg_f(u[j]);
        in[j] = -u[j] - c->beta * tg_f(v[j]) + c->u0 + S[j];
    }
    add_rows(c, 0, 1.0, y, in);
    for (int k = 0; k < TG_NSTATE; k++)
        if (sg[k] != 0 && c->start[k + 1][N] > 0) add_rows(c, k + 1, sg[k], y, in);
    for (int i = 0; i < N; i++) {
        du[i] = in[i] / c->tau[i];
        dv[i] = (-v[i] + y[i]) / c->tv[i];
    }
}

void cpg_coupling(const tg_cpg *c, const double *y, const double *sg, double *Q)
{
    for (int i = 0; i < c->n; i++) Q[i] = 0;
    for (int k = 0; k < TG_NSTATE; k++)
        if (sg[k] != 0 && c->start[k + 1][c->n] > 0) add_rows(c, k + 1, sg[k], y, Q);
}

int cpg_drive(const tg_cpg *c, double t, double *d)
{
    if (!c->drive) return 0;
    double a = c->drive_amp * sin(2 * M_PI * t / c->drive_period + c->drive_phase);
    for (int i = 0; i < c->n; i++) d[i] = c->drive_w[i] * a;
    return 1;
}

const double *cpg_input(const tg_cpg *c, double t, const double *S, double *buf)
{
    if (!cpg_drive(c, t, buf)) return S;
    for (int i = 0; i < c->n; i++) buf[i] += S[i];
    return buf;
}

void cpg_euler_step(const tg_cpg *c, double *u, double *v, const double *S, const double *sg, double h)
{
    double du[TG_MAX_NEURON], dv[TG_MAX_NEURON];
    cpg_rhs(c, u, v, S, sg, du, dv);
    for (int i = 0; i < c->n; i++) {
        u[i] += h * du[i];
        v[i] += h * dv[i];
    }
}
