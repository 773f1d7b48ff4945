/* feedback.c: sensory input S_i, a sum of rows gain x feature x gate (thesis 2.4), all
 * multiplied by neurons.feedback_scale (the factor F of thesis 4.7.2). */
#include "feedback.h"

double gate_value(const tg_gate *g, const tg_sense *s)
{
    switch (g->kind) {
    case GATE_ALWAYS: return 1;
    case GATE_CONTACT: return s->on[g->foot] ? 1 : 0;
    case GATE_NO_CONTACT: return s->on[g->foot] ? 0 : 1;
    case GATE_STATE: return s->state > 0 && (g->states & (1u << (s->state - 1))) ? 1 : 0;
    }
    return 0;
}

static double feature_raw(const tg_feature *f, const tg_sense *s)
{
    switch (f->kind) {
    case FEAT_ANGLE: return s->th[f->seg] - f->ref;
    case FEAT_ANGVEL: return s->w[f->seg];
    case FEAT_JOINT_ANGLE: return s->jth[f->joint] - f->ref;
    case FEAT_JOINT_VEL: return s->jw[f->joint];
    case FEAT_PHI: return s->phi - f->ref;
    case FEAT_DPHI: return s->dphi;
    case FEAT_CONST: return 1;
    }
    return 0;
}

/* the feature, rectified when the row says so: above f(x - ref), below f(ref - x) */
static double feature_value(const tg_feature *f, const tg_sense *s)
{
    double x = feature_raw(f, s);
    if (f->rect == RECT_ABOVE) return x > 0 ? x : 0;
    if (f->rect == RECT_BELOW) return x < 0 ? -x : 0;
    return x;
}

void feedback_compute(const tg_params *p, const tg_sense *s, double *S)
{
    for (int i = 0; i < p->nneuron; i++) S[i] = 0;
    for (int r = 0; r < p->nfeed; r++) {
        const tg_feed *fd = &p->feed[r];
        double g = gate_value(&fd->gate, s);
        if (g != 0) S[fd->neuron] += fd->gain * feature_value(&fd->feat, s) * g;
    }
    for (int i = 0; i < p->nneuron; i++) S[i] *= p->feedback_scale;
}
