/* test_published.c: the building blocks Taga 1995 added (params/models/taga1995-published.yaml),
 * by hand: a rectified feature, a one-sided impedance row, a limit with its own upper spring and
 * damper, the always-on viscosity, the state-dependent coupling Q alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "blocks.h"
#include "check.h"
#include "cpg.h"
#include "helpers.h"

static tg_params *published(void) { return load_model("params/models/taga1995-published.yaml", NULL); }

static tg_sense upright(const tg_params *p)
{
    tg_sense s;
    memset(&s, 0, sizeof s);
    for (int i = 0; i < p->nseg; i++) s.th[i] = M_PI / 2;
    s.th[params_segment(p, "hat")] = 0.55 * M_PI;
    s.th[params_segment(p, "r_foot")] = 0.9948;
    s.th[params_segment(p, "l_foot")] = 0.9948;
    s.phi = M_PI / 2;
    return s;
}

static void rectified_phi(void)
{
    tg_params *p = published();
    tg_sense s = upright(p);
    double S[TG_MAX_NEURON];
    int rk = params_neuron(p, "rknee_f");
    /* right stance half (sg2), phi below pi/2 by 0.1: S7 = -q5 f(pi/2 - phi) = -0.3 */
    s.state = 2;
    s.sg[1] = 1;
    s.on[0] = 1;
    s.phi = M_PI / 2 - 0.1;
    feedback_compute(p, &s, S);
    CHECK_NEAR(S[rk], -3.0 * 0.1, 1e-12);
    CHECK_NEAR(S[rk + 1], 3.0 * 0.1, 1e-12);
    /* phi above pi/2: the rectified term is 0 */
    s.phi = M_PI / 2 + 0.1;
    feedback_compute(p, &s, S);
    CHECK_NEAR(S[rk], 0, 1e-15);
    free(p);
}

static void one_sided_knee_and_limits(void)
{
    tg_params *p = published();
    tg_sense s = upright(p);
    double Tm[TG_MAX_MUSCLE] = { 0 }, Tr[TG_MAX_JOINT], Ti[TG_MAX_JOINT], Tp[TG_MAX_JOINT], Tj[TG_MAX_JOINT];
    int knee = params_joint(p, "r_knee");
    s.state = 1;
    s.sg[0] = 1;
    /* flexed 0.2 rad (joint angle -0.2) and flexing: pi5 f(0.2) + pi6 f(0.5) */
    s.jth[knee] = -0.2;
    s.jw[knee] = -0.5;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Ti[knee], 150 * 0.2 + 10 * 0.5, 1e-12);
    CHECK_NEAR(Tp[knee], -1.0 * -0.5, 1e-12); /* only the viscosity b2 inside the limits */
    /* extending: the damping part would pull against extension, so it is cut */
    s.jw[knee] = 0.5;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Ti[knee], 150 * 0.2, 1e-12);
    /* hyperextended by 0.01 rad and still extending: k1 and b4 x excess, plus b2 */
    s.jth[knee] = 0.01;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Ti[knee], 0, 1e-15); /* extended: no extensor impedance */
    CHECK_NEAR(Tp[knee], -1000 * 0.01 - 1000 * 0.01 * 0.5 - 1.0 * 0.5, 1e-12);
    /* flexed past 5 pi/6 by 0.01, flexing: k1 and b3 (not b4) x excess */
    s.jth[knee] = -5 * M_PI / 6 - 0.01;
    s.jw[knee] = -0.5;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Tp[knee], 1000 * 0.01 - 100 * 0.01 * -0.5 + 1.0 * 0.5, 1e-9);
    /* the hip impedance acts on the pelvis angle only while its own foot is on */
    int hip = params_joint(p, "r_hip");
    s.th[params_segment(p, "pelvis")] = 0.55 * M_PI + 0.1;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Ti[hip], 0, 1e-15);
    s.on[0] = 1;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    CHECK_NEAR(Ti[hip], 800 * 0.1, 1e-9);
    free(p);
}

static void coupling_alone(void)
{
    tg_params *p = published();
    tg_cpg c;
    cpg_build(p, &c);
    double y[TG_MAX_NEURON] = { 0 }, sg[TG_NSTATE] = { 0 }, Q[TG_MAX_NEURON];
    /* Q3 <- u7 w1 (sg4 + sg5 - sg6): in sg6 the term is -0.1 f(u7), and Q4 = -Q3 */
    y[params_neuron(p, "rknee_f")] = 2.0;
    sg[5] = 1;
    cpg_coupling(&c, y, sg, Q);
    CHECK_NEAR(Q[params_neuron(p, "rhip_f")], -0.2, 1e-15);
    CHECK_NEAR(Q[params_neuron(p, "rhip_e")], 0.2, 1e-15);
    /* Q11 <- u7 w1 (-sg4 + sg5 - sg6): -0.2 too */
    CHECK_NEAR(Q[params_neuron(p, "rank_f")], -0.2, 1e-15);
    /* no state, no coupling */
    sg[5] = 0;
    cpg_coupling(&c, y, sg, Q);
    for (int i = 0; i < p->nneuron; i++) CHECK_NEAR(Q[i], 0, 0);
    free(p);
}

void tests_published(void)
{
    run_test("published: rectified phi in S7", rectified_phi);
    run_test("published: one-sided knee, limits, viscosity, hip gate", one_sided_knee_and_limits);
    run_test("published: Q alone", coupling_alone);
}
