/* dump.c: the blocks of one step as a CSV row (include/dump.h). */
#include "dump.h"

#include <string.h>

#include "cpg.h"

int dump_open(tg_dump *d, const char *path, const tg_params *p, int sync, yt_error *err)
{
    yt_error inner = { { 0 } };
    if (atomic_open(&d->file, path, sync, &inner)) {
        yt_fail(err, "--dump %s: %s", path, inner.msg);
        return -1;
    }
    d->f = d->file.f;
    FILE *f = d->f;
    fprintf(f, "t");
    for (int i = 0; i < p->nseg; i++) fprintf(f, ",th_%s,w_%s", p->seg[i].name, p->seg[i].name);
    for (int j = 0; j < p->njoint; j++) fprintf(f, ",jth_%s,jw_%s", p->joint[j].name, p->joint[j].name);
    fprintf(f, ",on_r,on_l,front_r");
    for (int k = 0; k < TG_NSTATE; k++) fprintf(f, ",sg%d", k + 1);
    fprintf(f, ",phi,dphi");
    for (int i = 0; i < p->nneuron; i++) {
        const char *n = p->neuron[i];
        fprintf(f, ",u_%s,v_%s,y_%s,S_%s,Q_%s", n, n, n, n, n);
    }
    for (int m = 0; m < p->nmuscle; m++) fprintf(f, ",Tm_%s", p->muscle[m].name);
    for (int j = 0; j < p->njoint; j++) {
        const char *n = p->joint[j].name;
        fprintf(f, ",Tr_%s,Ti_%s,Tp_%s,T_%s", n, n, n, n);
    }
    fprintf(f, "\n");
    return 0;
}

void dump_row(tg_dump *d, const tg_sim *s)
{
    const tg_params *p = s->p;
    const tg_sense *se = &s->s;
    FILE *f = d->f;
    double Q[TG_MAX_NEURON];
    cpg_coupling(&s->cpg, s->y, se->sg, Q);
    fprintf(f, "%.17g", s->t);
    for (int i = 0; i < p->nseg; i++) fprintf(f, ",%.17g,%.17g", se->th[i], se->w[i]);
    for (int j = 0; j < p->njoint; j++) fprintf(f, ",%.17g,%.17g", se->jth[j], se->jw[j]);
    fprintf(f, ",%d,%d,%d", se->on[0], se->on[1], se->right_front);
    for (int k = 0; k < TG_NSTATE; k++) fprintf(f, ",%.17g", se->sg[k]);
    fprintf(f, ",%.17g,%.17g", se->phi, se->dphi);
    for (int i = 0; i < p->nneuron; i++)
        fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.17g", s->u[i], s->v[i], s->y[i], s->S[i], Q[i]);
    for (int m = 0; m < p->nmuscle; m++) fprintf(f, ",%.17g", s->Tm[m]);
    for (int j = 0; j < p->njoint; j++) fprintf(f, ",%.17g,%.17g,%.17g,%.17g", s->Tr[j], s->Ti[j], s->Tp[j], s->Tj[j]);
    fprintf(f, "\n");
}

int dump_close(tg_dump *d, int ok, yt_error *err)
{
    if (!d->f) return 0;
    d->f = NULL;
    if (!ok) {
        atomic_abort(&d->file);
        return 0;
    }
    yt_error inner = { { 0 } };
    if (atomic_commit(&d->file, &inner)) { /* closes it, also on failure */
        yt_fail(err, "--dump %s: %s", d->file.path, inner.msg);
        return -1;
    }
    return 0;
}
