/* test_measures.c: the gait measures and the stable rule on strides set by hand (no ODE). */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "measures.h"

/* A run state with n strides of period T from t0, each advancing the centre of gravity by
 * L, with the global angle between phi0 +- a and its rate between 1 +- b; a touchdown of the
 * other foot half way, a step ahead by L/2. */
static tg_sim *walked(tg_params *p, int n, double t0, double T, double L, double a, double b)
{
    tg_sim *s = calloc(1, sizeof *s);
    s->p = s->model = p;
    s->stride = calloc((size_t)n, sizeof *s->stride);
    s->td = calloc(2 * (size_t)n, sizeof *s->td);
    for (int i = 0; i < n; i++) {
        tg_stride *st = &s->stride[i];
        st->t0 = t0 + i * T;
        st->t1 = st->t0 + T;
        st->x0 = i * L;
        st->x1 = st->x0 + L;
        st->phi_min = 1.5 - a;
        st->phi_max = 1.5 + a;
        st->dphi_min = 1 - b;
        st->dphi_max = 1 + b;
        st->n = 100;
        st->dphi_sum = 100 * 1.0; /* mean rate 1 */
        s->td[2 * i] = (tg_touchdown){ .t = st->t0, .foot = 0, .x_self = i * L + L / 2, .x_other = i * L };
        s->td[2 * i + 1] = (tg_touchdown){ .t = st->t0 + T / 2, .foot = 1, .x_self = i * L + L, .x_other = i * L + L / 2 };
    }
    s->nstride = (size_t)n;
    s->ntd = 2 * (size_t)n;
    s->t = t0 + n * T;
    return s;
}

static void done(tg_sim *s)
{
    free(s->stride);
    free(s->td);
    free(s);
}

static void gait_measures(void)
{
    tg_params *p = calloc(1, sizeof *p);
    tg_sim *s = walked(p, 10, 2.0, 0.8, 1.2, 0.1, 0.3);
    tg_gait g = measures_gait(s, 0, 100, 0);
    CHECK(g.n == 10);
    CHECK_NEAR(g.period, 0.8, 1e-12);
    CHECK_NEAR(g.speed, 1.2 / 0.8, 1e-12);
    CHECK_NEAR(g.step_length, 0.6, 1e-12);     /* each touchdown half a stride ahead of the other foot */
    CHECK_NEAR(g.phi_amp, 0.1, 1e-12);          /* half the peak to peak */
    CHECK_NEAR(g.phi_mean, 1.5, 1e-12);
    CHECK_NEAR(g.dphi_amp, 0.3, 1e-12);
    CHECK_NEAR(g.dphi_mean, 1.0, 1e-12);
    /* the last 3 strides only, and only strides that lie wholly inside [t0, t1] */
    g = measures_gait(s, 0, 100, 3);
    CHECK(g.n == 3 && g.first == 7);
    g = measures_gait(s, 2.5, 6.0, 0); /* strides from 2.8 (index 1) ending by 6.0 (index 3: 4.4-5.2) */
    CHECK(g.n == 4 && g.first == 1);
    g = measures_gait(s, 50, 100, 0);  /* none: NaN, not 0 */
    CHECK(g.n == 0 && isnan(g.speed) && isnan(g.period));
    done(s);
    free(p);
}

static void stable_rule(void)
{
    tg_params *p = calloc(1, sizeof *p);
    p->settle_time = 2.0;
    p->hold_time = 5.0;
    p->min_speed = 0.5;
    p->after_settle = 0.5;
    /* no scheduled change: walked forward from the settle time for longer than hold_time */
    tg_sim *s = walked(p, 10, 2.0, 0.8, 1.2, 0.1, 0.3); /* ends at t = 10 */
    double since = 0;
    CHECK(measures_stable(s, &since) == 1);
    CHECK_NEAR(since, 2.0, 0);
    /* too short to judge: the run ended before settle + hold without falling */
    s->t = 6.0;
    CHECK(measures_stable(s, &since) == -1);
    /* a fall before settle + hold is not stable, however fast it walked */
    s->t = 10.0;
    s->fallen = 1;
    s->fall_time = 6.0;
    CHECK(measures_stable(s, &since) == 0);
    /* a fall after the hold still counts as stable (the rule's horizon is hold_time) */
    s->fall_time = 7.5;
    CHECK(measures_stable(s, &since) == 1);
    s->fallen = 0;
    /* an explosion is never stable */
    s->exploded = 1;
    CHECK(measures_stable(s, &since) == 0);
    s->exploded = 0;
    /* too slow: stable only at min_speed or more */
    p->min_speed = 2.0;
    CHECK(measures_stable(s, &since) == 0);
    /* a scheduled change that never came is not stable */
    p->min_speed = 0.5;
    p->nsched = 1;
    CHECK(measures_stable(s, &since) == 0);
    CHECK_NEAR(since, -1, 0);
    done(s);
    free(p);
}

void tests_measures(void)
{
    run_test("measures: gait over strides set by hand", gait_measures);
    run_test("measures: the stable rule", stable_rule);
}
