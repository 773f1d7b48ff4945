/* neural.c: the rhythm generator over one physics step (thesis 3.3): Euler with
 * numerics.cpg_substeps steps of dt/N, S and the global state held over the physics step, with
 * numerics.cpg_shadow a CVODE copy beside it on the same inputs (Euler's error); or CVODE
 * alone. The rhythmic input (neurons.rhythmic_input) is held with S (cpg_input). */
#include "neural.h"

#include <math.h>

#include "cpg.h"
#include "cpg_cvode.h"

/* Advance a CVODE copy of the generator (the integrator, or Euler's shadow) over the physics
 * step, creating it on first use and restarting it only where the right-hand side jumped: a
 * change of global state or of the neural parameters (only one copy runs in a simulation). */
static int cvode_step(tg_sim *s, tg_cpg_cvode **c, double *u, double *v, const double *S, double dt)
{
    const tg_params *p = s->p;
    if (!*c) {
        *c = cvode_create(p->nneuron, p->cvode_rtol, p->cvode_atol, p->cvode_diagonal);
        if (!*c) return -1;
    }
    int restart = s->s.state != s->cvode_state || s->cpg_changed;
    s->cvode_state = s->s.state;
    s->cpg_changed = 0;
    return cvode_advance(*c, &s->cpg, u, v, S, s->s.sg, s->t, s->t + dt, restart);
}

int neural_advance(tg_sim *s, double dt)
{
    const tg_params *p = s->p;
    double buf[TG_MAX_NEURON];
    const double *S = cpg_input(&s->cpg, s->t, s->S, buf); /* S, and the rhythmic input if any */
    if (p->cpg_integrator == CPG_CVODE) return cvode_step(s, &s->cvode, s->u, s->v, S, dt);
    if (p->cpg_shadow && !s->sh_failed) {
        /* the same inputs, integrated by CVODE alone from the same start: Euler's error */
        if (!s->shadow)
            for (int i = 0; i < p->nneuron; i++) { s->u_sh[i] = s->u[i]; s->v_sh[i] = s->v[i]; }
        if (cvode_step(s, &s->shadow, s->u_sh, s->v_sh, S, dt)) s->sh_failed = 1;
    }
    double h = dt / p->cpg_substeps;
    for (int k = 0; k < p->cpg_substeps; k++) cpg_euler_step(&s->cpg, s->u, s->v, S, s->s.sg, h);
    if (p->cpg_shadow && !s->sh_failed) {
        for (int i = 0; i < p->nneuron; i++) {
            double d = fabs(tg_f(s->u[i]) - tg_f(s->u_sh[i]));
            s->sh_sq[i] += d * d;
            if (d > s->sh_max[i]) s->sh_max[i] = d;
        }
        s->sh_n++;
    }
    return 0;
}
