/* test_tables.c: the sensory feedback and muscle tables of the 1991 model, by hand. */
#include <math.h>
#include <stdlib.h>

#include "blocks.h"
#include "check.h"
#include "helpers.h"

static tg_params *taga1991(const char *const *sets) { return load_model("params/models/taga1991.yaml", sets); }

static tg_sense posed(const tg_params *p)
{
    tg_sense s;
    memset(&s, 0, sizeof s);
    s.th[params_segment(p, "r_thigh")] = M_PI / 2 + 0.1;
    s.th[params_segment(p, "l_thigh")] = M_PI / 2 - 0.2;
    s.th[params_segment(p, "r_shank")] = M_PI / 2 + 0.05;
    s.th[params_segment(p, "l_shank")] = M_PI / 2 - 0.3;
    s.w[params_segment(p, "r_shank")] = 0.7;
    s.w[params_segment(p, "r_thigh")] = -2.0;
    s.on[0] = 1; /* right foot loaded, left in the air */
    return s;
}

static void feedback_rows(void)
{
    tg_params *p = taga1991(NULL);
    tg_sense s = posed(p);
    double S[TG_MAX_NEURON];
    feedback_compute(p, &s, S);
    /* Feed1 = 1.5 (0.1) - 1.0 (-0.2) + 1.5 (0.05) h(R) + 1.5 h(L) */
    CHECK_NEAR(S[params_neuron(p, "rhip_f")], 0.15 + 0.2 + 0.075, 1e-12);
    CHECK_NEAR(S[params_neuron(p, "rhip_e")], -(0.15 + 0.2 + 0.075), 1e-12);
    /* Feed3 = 1.5 (-0.2) - 1.0 (0.1) + 1.5 (-0.3) h(L) + 1.5 h(R) */
    CHECK_NEAR(S[params_neuron(p, "lhip_f")], -0.3 - 0.1 + 1.5, 1e-12);
    /* Feed5 uses the left shank while the left foot is loaded: it is not */
    CHECK_NEAR(S[params_neuron(p, "rknee_f")], 0, 0);
    /* Feed8 = 3 (x11 - pi/2) h(R) */
    CHECK_NEAR(S[params_neuron(p, "lknee_e")], 3 * 0.05, 1e-12);
    /* Feed9 = 1.5 (pi/2 - x11) h(R) + 3 (pi/2 - x14) h(L) - 1.5 dx11 h(R) */
    CHECK_NEAR(S[params_neuron(p, "rank_f")], -0.075 - 1.05, 1e-12);
    free(p);
    /* the factor F of thesis 4.7.2 multiplies every S_i */
    const char *sets[] = { "neurons.feedback_scale=2", NULL };
    p = taga1991(sets);
    feedback_compute(p, &s, S);
    CHECK_NEAR(S[params_neuron(p, "rhip_f")], 2 * 0.425, 1e-12);
    free(p);
}

static void muscles_and_joints(void)
{
    tg_params *p = taga1991(NULL);
    tg_sense s = posed(p);
    double y[TG_MAX_NEURON] = { 0 };
    y[params_neuron(p, "rhip_f")] = 0.5;
    y[params_neuron(p, "rhip_e")] = 2.0;
    y[params_neuron(p, "rank_e")] = 1.0;
    y[params_neuron(p, "lank_e")] = 1.0;
    double Tm[TG_MAX_MUSCLE], Tr[TG_MAX_JOINT], Ti[TG_MAX_JOINT], Tp[TG_MAX_JOINT], Tj[TG_MAX_JOINT];
    muscles_compute(p, y, &s, Tm);
    int mre = -1, mle = -1;
    for (int m = 0; m < p->nmuscle; m++) {
        if (!strcmp(p->muscle[m].name, "r_ankle_extensor")) mre = m;
        if (!strcmp(p->muscle[m].name, "l_ankle_extensor")) mle = m;
    }
    CHECK_NEAR(Tm[mre], 124.0, 1e-12); /* right foot loaded */
    CHECK_NEAR(Tm[mle], 0.0, 0);       /* left ankle torque only while the left foot is loaded */
    int knee = params_joint(p, "r_knee");
    s.jth[knee] = 0.01; /* hyperextended by 0.01 rad */
    s.jw[knee] = 0.5;
    joint_torques(p, Tm, &s, Tr, Ti, Tp, Tj);
    int hip = params_joint(p, "r_hip");
    CHECK_NEAR(Tr[hip], 85 * 2.0 - 15 * 0.5, 1e-12);
    /* hip viscosity b1 |x5 - pi/2| dx5 of the thigh */
    CHECK_NEAR(Ti[hip], -10 * 0.1 * -2.0, 1e-12);
    CHECK_NEAR(Tj[hip], Tr[hip] + Ti[hip], 1e-12);
    /* knee: b2 and the extension limit kk * 0.01 + bk * 0.01 * dtheta */
    CHECK_NEAR(Ti[knee], -10 * 0.5, 1e-12);
    CHECK_NEAR(Tp[knee], -10000 * 0.01 - 1000 * 0.01 * 0.5, 1e-9);
    CHECK_NEAR(Tr[params_joint(p, "r_ankle")], 124.0, 1e-12);
    free(p);
}

void tests_tables(void)
{
    run_test("feedback: rows of the 1991 model", feedback_rows);
    run_test("torques: muscles, impedance, limits", muscles_and_joints);
}
