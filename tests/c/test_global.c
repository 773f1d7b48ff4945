/* test_global.c: the global angle and the six global states, on numbers and on a posed body. */
#include <math.h>
#include <stdlib.h>

#include "blocks.h"
#include "check.h"
#include "helpers.h"
#include "sense.h"
#include "sim.h"

static void angle_formula(void)
{
    double cop[2] = { 0, 0 }, up[2] = { 0, 1 }, ahead[2] = { 0.1, 1 }, behind[2] = { -0.1, 1 };
    CHECK_NEAR(global_angle(cop, up), M_PI / 2, 1e-15);
    /* eq. 4.1 with the square root: acos((x_cop - x_cog) / r) */
    CHECK_NEAR(global_angle(cop, ahead), acos(-0.1 / sqrt(1.01)), 1e-15);
    CHECK(global_angle(cop, ahead) > M_PI / 2);
    CHECK(global_angle(cop, behind) < M_PI / 2);
    /* the rate is the angular velocity of the COG about the COP, positive moving forward */
    double v[2] = { 1.0, 0 };
    CHECK_NEAR(global_angle_rate(cop, up, v), 1.0, 1e-15);
    double v2[2] = { 0.5, -0.2 };
    double r2 = 0.1 * 0.1 + 1.0;
    CHECK_NEAR(global_angle_rate(cop, ahead, v2), (1.0 * 0.5 - 0.1 * -0.2) / r2, 1e-15);
}

static void states_table(void)
{
    tg_params p;
    memset(&p, 0, sizeof p);
    p.phi_threshold = M_PI / 2;
    double sg[TG_NSTATE];
    int both[2] = { 1, 1 }, right[2] = { 1, 0 }, left[2] = { 0, 1 }, none[2] = { 0, 0 };
    p.states_def = STATES_EQ43;
    CHECK(global_states(&p, both, 1, 1.0, sg) == 1);
    CHECK(global_states(&p, right, 1, 1.4, sg) == 2);
    CHECK(global_states(&p, right, 1, 1.7, sg) == 3);
    CHECK(global_states(&p, right, 0, 1.7, sg) == 3); /* eq. 4.3 ignores s_r in single support */
    CHECK(global_states(&p, both, 0, 1.0, sg) == 4);
    CHECK(global_states(&p, left, 0, 1.4, sg) == 5);
    CHECK(global_states(&p, left, 0, 1.7, sg) == 6);
    CHECK(global_states(&p, none, 1, 1.7, sg) == 0);
    int active = 0;
    global_states(&p, right, 1, 1.7, sg);
    for (int k = 0; k < TG_NSTATE; k++) active += sg[k] != 0;
    CHECK(active == 1 && sg[2] == 1);
    p.states_def = STATES_EQ44; /* the feet's order replaces the global angle */
    CHECK(global_states(&p, right, 1, 1.7, sg) == 2);
    CHECK(global_states(&p, right, 0, 1.4, sg) == 3);
    CHECK(global_states(&p, left, 0, 1.7, sg) == 5);
    CHECK(global_states(&p, left, 1, 1.4, sg) == 6);
    CHECK(global_states(&p, both, 1, 3.0, sg) == 1);
}

/* The 1991 walker in its initial posture, with two ground forces put in by hand. */
static void posed_body(void)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_registry *reg = calloc(1, sizeof *reg);
    yt_error err;
    const char *files[] = { "params/models/taga1991.yaml", NULL };
    CHECK(load_params(files, NULL, p, reg, &err) == 0);
    tg_sim *s = sim_create(p, reg, &err);
    CHECK(s != NULL);
    if (!s) { free(p); free(reg); return; }
    /* centre of gravity by hand: HAT at the hip, thighs and shanks at their mid-points */
    double th_r = 0.45 * M_PI, th_l = 0.57 * M_PI, hy = 1.09;
    double xs = 0.25 * cos(th_r) * 7 + 0.25 * cos(th_l) * 7 + (0.5 * cos(th_r) + 0.3 * cos(th_r)) * 4 +
                (0.5 * cos(th_l) + 0.3 * cos(th_l)) * 4;
    double ys = hy * 48 + (hy - 0.25 * sin(th_r)) * 7 + (hy - 0.25 * sin(th_l)) * 7 +
                (hy - 0.8 * sin(th_r)) * 4 + (hy - 0.8 * sin(th_l)) * 4;
    double cog[2] = { xs / 70.0, ys / 70.0 };
    /* ground forces: 300 N under the right ankle, 100 N under the left */
    double xr = 1.1 * cos(th_r), xl = 1.1 * cos(th_l);
    s->nrec = 2;
    s->rec[0] = (tg_ground_rec){ .pos = { xr, 0 }, .f = { 10, 300 }, .contact = 0 };
    s->rec[1] = (tg_ground_rec){ .pos = { xl, 0 }, .f = { -5, 100 }, .contact = 1 };
    sense_read(s);
    CHECK_NEAR(s->s.cog[0], cog[0], 1e-12);
    CHECK_NEAR(s->s.cog[1], cog[1], 1e-12);
    double cop = (300 * xr + 100 * xl) / 400;
    CHECK_NEAR(s->s.cop[0], cop, 1e-12);
    CHECK(s->s.on[0] == 1 && s->s.on[1] == 1);
    CHECK(s->s.right_front == 1);
    CHECK(s->s.state == 1);
    double c[2] = { cop, 0 };
    CHECK_NEAR(s->s.phi_meas, acos((cop - cog[0]) / hypot(cop - cog[0], cog[1])), 1e-12);
    CHECK_NEAR(s->s.th[params_segment(p, "r_thigh")], th_r, 1e-12);
    CHECK_NEAR(s->s.jth[params_joint(p, "r_knee")], 0.0, 1e-12);
    (void)c;
    /* only the left foot loaded: single left support, left behind: COG ahead of the COP */
    s->nrec = 1;
    s->rec[0] = (tg_ground_rec){ .pos = { xl, 0 }, .f = { 0, 500 }, .contact = 1 };
    sense_read(s);
    CHECK(s->s.on[0] == 0 && s->s.on[1] == 1);
    CHECK_NEAR(s->s.cop[0], xl, 1e-12);
    CHECK(s->s.phi_meas > M_PI / 2);
    CHECK(s->s.state == 6);
    /* per-state constants replace what the neurons sense, not the measurement (the run's
     * parameters are its own copy of the model: s->cur) */
    s->cur.phi_source = PHI_PER_STATE;
    sense_read(s);
    CHECK_NEAR(s->s.phi, p->phi_const[5], 0);
    CHECK_NEAR(s->s.dphi, p->dphi_const[5], 0);
    CHECK(s->s.phi_meas > M_PI / 2 && s->s.phi_meas != s->s.phi);
    sim_destroy(s);
    free(p);
    free(reg);
}

void tests_global(void)
{
    run_test("global angle: eq. 4.1 and its rate", angle_formula);
    run_test("global states: eq. 4.3 and eq. 4.4", states_table);
    run_test("global angle and states: posed body", posed_body);
}
