/* sim.c: the run state created from the model, and the step loop (see include/sim.h for the
 * order). */
#include "sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "events.h"
#include "feedback.h"
#include "ground.h"
#include "neural.h"
#include "outcome.h"
#include "schedule.h"
#include "sense.h"
#include "torque.h"

tg_sim *sim_create(const tg_params *model, tg_registry *reg, yt_error *err)
{
    tg_sim *s = calloc(1, sizeof *s);
    if (!s) {
        yt_fail(err, "out of memory");
        return NULL;
    }
    s->model = model;
    s->cur = *model;
    s->p = &s->cur;
    const tg_params *p = s->p;
    s->reg = reg;
    s->world = dWorldCreate();
    dWorldSetAutoDisableFlag(s->world, 0);
    dWorldSetQuickStepNumIterations(s->world, p->quick_iterations);
    s->space = dSimpleSpaceCreate(0);
    s->plane = dCreatePlane(0, 0, 1, 0, 0); /* y = 0, outside the walker's space */
    s->contact_group = dJointGroupCreate(0);
    if (body_build(s, err)) {
        sim_destroy(s);
        return NULL;
    }
    cpg_build(p, &s->cpg);
    for (int i = 0; i < p->nneuron; i++) {
        s->u[i] = p->u_init[i];
        s->v[i] = p->v_init[i];
        s->y[i] = tg_f(s->u[i]);
    }
    body_read(s);
    for (int i = 0; i < p->nseg; i++) s->w_filt[i] = s->w_raw[i];
    double P[2];
    body_point(s, p->fall_height_seg, p->seg[p->fall_height_seg].com, P);
    s->start_height = P[1];
    double cogv[2];
    body_cog(s, s->s.cog, cogv);
    s->x_start = s->s.cog[0];
    s->s.phi_meas = s->phi_prev = M_PI / 2;
    s->deb_state = s->raw_state = -1;
    s->changed_at = -1;
    if (schedule_init(s, err)) {
        sim_destroy(s);
        return NULL;
    }
    return s;
}

void sim_destroy(tg_sim *s)
{
    if (!s) return;
    cvode_free(s->cvode);
    cvode_free(s->shadow);
    schedule_free(s);
    if (s->contact_group) dJointGroupDestroy(s->contact_group);
    if (s->plane) dGeomDestroy(s->plane);
    if (s->space) dSpaceDestroy(s->space);
    if (s->world) dWorldDestroy(s->world);
    free(s->td);
    free(s->stride);
    free(s->seq);
    free(s->ev);
    free(s);
}

/* 4. external forces: start-up corrections (thesis 3.7) */
static void corrections(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int k = 0; k < p->nforce; k++) {
        const tg_force *f = &p->force[k];
        if (s->t < f->start || s->t >= f->start + f->duration) continue;
        double P[2];
        body_point(s, f->seg, f->frac, P);
        dBodyAddForceAtPos(s->body[f->seg], f->f[0], f->f[1], 0, P[0], P[1], 0);
    }
    if (p->hold_enabled && s->t < p->hold_until && s->s.on[0] != s->s.on[1]) {
        int foot = s->s.on[0] ? 0 : 1;
        const tg_contact *c = &p->contact[p->hold_contact[foot]];
        double P[2];
        body_point_at(s, &c->at, P);
        dBodyAddForceAtPos(s->body[c->at.seg], p->hold_force[0], p->hold_force[1], 0, P[0], P[1], 0);
    }
}

static void filter_bodies(tg_sim *s)
{
    const tg_params *p = s->p;
    if (p->filter != FILTER_BODIES) return;
    for (int i = 0; i < p->nseg; i++) {
        if (!s->primary[i]) continue;
        const dReal *w = dBodyGetAngularVel(s->body[i]);
        double wz = p->filter_alpha * s->w_filt[i] + (1 - p->filter_alpha) * (-w[2]);
        for (int k = i; k < p->nseg; k++)
            if (s->body[k] == s->body[i]) s->w_filt[k] = wz;
        dBodySetAngularVel(s->body[i], w[0], w[1], -wz);
    }
}

/* The neurons' outputs, the muscles and the joint torques from the present u and sense. */
static void torques_from_neurons(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int i = 0; i < p->nneuron; i++) s->y[i] = tg_f(s->u[i]);
    muscles_compute(p, s->y, &s->s, s->Tm);
    joint_torques(p, s->Tm, &s->s, s->Tr, s->Ti, s->Tp, s->Tj);
}

void sim_evaluate(tg_sim *s)
{
    if (s->step != 0) return;
    sense_read(s);
    feedback_compute(s->p, &s->s, s->S);
    torques_from_neurons(s);
}

int sim_step(tg_sim *s)
{
    const tg_params *p = s->p;
    schedule_apply(s);
    sense_read(s);
    feedback_compute(p, &s->s, s->S);
    if (neural_advance(s, p->dt)) {
        s->exploded = 1;
        if (p->cpg_integrator == CPG_CVODE) sim_event(s, "exploded", "cpg integrator failed: %s", cvode_failure(s->cvode));
        else sim_event(s, "exploded", "cpg integrator failed");
        return 1;
    }
    torques_from_neurons(s);
    body_apply_joint_torques(s);
    body_gravity(s);
    corrections(s);
    schedule_forces(s);
    ground_before_step(s);
    if (p->stepper == STEP_QUICK) dWorldQuickStep(s->world, p->dt);
    else dWorldStep(s->world, p->dt);
    ground_after_step(s);
    body_project(s);
    filter_bodies(s);
    s->step++;
    s->t = s->step * p->dt;
    int over = outcome_track(s);
    return over || s->failure;
}
