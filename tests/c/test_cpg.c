/* test_cpg.c: one explicit Euler step of the rhythm generator against a hand computation; the
 * rhythmic input (neurons.rhythmic_input) in it. */
#include <math.h>
#include <stdlib.h>

#include "blocks.h"
#include "check.h"

static tg_cpg cpg_of(const tg_params *p)
{
    tg_cpg c;
    cpg_build(p, &c);
    return c;
}

static tg_params *two_neurons(void)
{
    tg_params *p = calloc(1, sizeof *p);
    p->nneuron = 2;
    p->tau[0] = 0.1; p->tau[1] = 0.2;
    p->tau_prime[0] = 0.5; p->tau_prime[1] = 0.6;
    p->beta = 2.0;
    p->u0 = 1.0;
    p->w0[0][1] = -2.0; /* from neuron 2 to neuron 1 */
    p->w0[1][0] = -1.0;
    p->wk[0][0][1] = 0.5; /* state sg1: an extra 0.5 from neuron 2 to neuron 1 */
    p->wk[3][1][0] = 7.0; /* sg4 is not active: must not count */
    p->v_update = VUPD_TAU_PRIME;
    return p;
}

static void euler_step_by_hand(void)
{
    tg_params *p = two_neurons();
    double u[2] = { 0.3, 0.4 }, v[2] = { 0.1, 0.1 }, S[2] = { 0.05, -0.2 };
    double sg[TG_NSTATE] = { 1, 0, 0, 0, 0, 0 };
    /* du1 = (-0.3 - 2*0.1 - 2*0.4 + 1 + 0.5*0.4 + 0.05)/0.1 = -0.5
     * du2 = (-0.4 - 2*0.1 - 1*0.3 + 1 - 0.2)/0.2 = -0.5
     * dv1 = (-0.1 + 0.3)/0.5 = 0.4,  dv2 = (-0.1 + 0.4)/0.6 = 0.5 */
    tg_cpg c = cpg_of(p);
    cpg_euler_step(&c, u, v, S, sg, 0.01);
    CHECK_NEAR(u[0], 0.295, 1e-15);
    CHECK_NEAR(u[1], 0.395, 1e-15);
    CHECK_NEAR(v[0], 0.104, 1e-15);
    CHECK_NEAR(v[1], 0.105, 1e-15);
    free(p);
}

static void euler_step_eq31_v_update(void)
{
    tg_params *p = two_neurons();
    p->v_update = VUPD_TAU; /* eq. 3.1 as printed: v divided by tau, not tau' */
    double u[2] = { 0.3, 0.4 }, v[2] = { 0.1, 0.1 }, S[2] = { 0.05, -0.2 };
    double sg[TG_NSTATE] = { 1, 0, 0, 0, 0, 0 };
    tg_cpg c = cpg_of(p);
    cpg_euler_step(&c, u, v, S, sg, 0.01);
    CHECK_NEAR(u[0], 0.295, 1e-15);
    CHECK_NEAR(v[0], 0.1 + 0.01 * 0.2 / 0.1, 1e-15);
    CHECK_NEAR(v[1], 0.1 + 0.01 * 0.3 / 0.2, 1e-15);
    free(p);
}

static void negative_v_is_rectified(void)
{
    tg_params *p = two_neurons();
    double u[2] = { -1.0, -1.0 }, v[2] = { -3.0, 0.0 }, S[2] = { 0, 0 };
    double sg[TG_NSTATE] = { 0 };
    /* f(v) = 0 for v < 0: du1 = (1 + 1)/0.1 = 20; y = 0 so no coupling */
    tg_cpg c = cpg_of(p);
    cpg_euler_step(&c, u, v, S, sg, 0.001);
    CHECK_NEAR(u[0], -1.0 + 0.02, 1e-15);
    free(p);
}

/* The rhythmic input: d_i(t) = w_i A sin(2 pi t / T + phase), added to u0 in the step. */
static void rhythmic_input_in_the_step(void)
{
    tg_params *p = two_neurons();
    p->rin_enabled = 1;
    p->rin_amplitude = 0.4;
    p->rin_period = 2.0;
    p->rin_phase = 0.5;
    p->rin_weight[0] = 1.0;
    p->rin_weight[1] = -0.5;
    tg_cpg c = cpg_of(p);
    double d[2] = { 9, 9 }, t = 0.3;
    double a = 0.4 * sin(2 * M_PI * 0.3 / 2.0 + 0.5); /* 0.4 sin(0.3 pi + 0.5) = 0.396711... */
    CHECK(cpg_drive(&c, t, d) == 1);
    CHECK_NEAR(d[0], a, 1e-15);
    CHECK_NEAR(d[1], -0.5 * a, 1e-15);
    CHECK_NEAR(a, 0.396711, 1e-6);
    /* the step with the drive held: u0 + d_i, the rest as euler_step_by_hand */
    double u[2] = { 0.3, 0.4 }, v[2] = { 0.1, 0.1 }, S[2] = { 0.05, -0.2 }, buf[2];
    double sg[TG_NSTATE] = { 1, 0, 0, 0, 0, 0 };
    const double *in = cpg_input(&c, t, S, buf);
    CHECK(in == buf);
    CHECK_NEAR(in[0], 0.05 + a, 1e-15);
    cpg_euler_step(&c, u, v, in, sg, 0.01);
    CHECK_NEAR(u[0], 0.295 + 0.01 * a / 0.1, 1e-14);
    CHECK_NEAR(u[1], 0.395 + 0.01 * (-0.5 * a) / 0.2, 1e-14);
    CHECK_NEAR(v[0], 0.104, 1e-15);
    /* a quarter period later with phase 0: the sine's peak */
    p->rin_phase = 0;
    c = cpg_of(p);
    cpg_drive(&c, 0.5, d);
    CHECK_NEAR(d[0], 0.4, 1e-15);
    free(p);
}

/* Off (no block, amplitude 0 or no weight): the input is S itself, the step the one without it. */
static void rhythmic_input_off_is_the_plain_step(void)
{
    tg_params *p = two_neurons();
    double S[2] = { 0.05, -0.2 }, buf[2], d[2] = { 7, 7 };
    p->rin_amplitude = 0.4; /* no block: ignored */
    p->rin_period = 1.0;
    p->rin_weight[0] = 1.0;
    tg_cpg c = cpg_of(p);
    CHECK(cpg_drive(&c, 0.3, d) == 0 && d[0] == 7);
    CHECK(cpg_input(&c, 0.3, S, buf) == S);
    p->rin_enabled = 1;
    p->rin_amplitude = 0;
    c = cpg_of(p);
    CHECK(cpg_input(&c, 0.3, S, buf) == S);
    p->rin_amplitude = 0.4;
    p->rin_weight[0] = 0;
    c = cpg_of(p);
    CHECK(cpg_input(&c, 0.3, S, buf) == S);
    free(p);
}

void tests_cpg(void)
{
    run_test("cpg: rhythmic input in the step", rhythmic_input_in_the_step);
    run_test("cpg: rhythmic input off", rhythmic_input_off_is_the_plain_step);
    run_test("cpg: Euler step by hand", euler_step_by_hand);
    run_test("cpg: eq. 3.1 v update", euler_step_eq31_v_update);
    run_test("cpg: f(v) rectified", negative_v_is_rectified);
}
