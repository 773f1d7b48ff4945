/* poincare.c: the Poincare section at right heel strike, the reduced state there and the
 * return-map distance (see include/poincare.h for the definitions). */
#include "poincare.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "body.h"
#include "cpg.h"

static int is_point(const tg_params *p, int seg) { return p->seg[seg].length == 0; }

static void add(sec_layout *L, sec_kind k, int i, double scale)
{
    if (L->n >= TG_MAX_SEC) return; /* cannot happen: TG_MAX_SEC counts every kind (run.h) */
    L->c[L->n].kind = k;
    L->c[L->n].i = i;
    L->c[L->n].scale = scale;
    L->n++;
}

void poincare_layout(const tg_params *p, sec_layout *L)
{
    memset(L, 0, sizeof *L);
    int placed[TG_MAX_SEG] = { 0 };
    int r = p->root.seg;
    add(L, SEC_ROOT_Y, r, SEC_SCALE_LENGTH);
    L->order[0] = r;
    L->via[0] = -1;
    L->from[0] = -1;
    L->coord[0] = -1;
    if (!is_point(p, r)) {
        L->coord[0] = L->n;
        add(L, SEC_ANGLE, r, SEC_SCALE_ANGLE);
    }
    L->nseg = 1;
    placed[r] = 1;
    /* breadth first through hinge and fixed joints, as body.c places the initial posture */
    for (int pass = 0; pass < p->nseg; pass++)
        for (int j = 0; j < p->njoint; j++) {
            const tg_joint *jt = &p->joint[j];
            if (jt->type == TG_TORQUE || jt->body1 < 0 || jt->body2 < 0) continue;
            int from, to;
            if (placed[jt->body1] && !placed[jt->body2]) { from = jt->body1; to = jt->body2; }
            else if (placed[jt->body2] && !placed[jt->body1]) { from = jt->body2; to = jt->body1; }
            else continue;
            int k = L->nseg++;
            L->order[k] = to;
            L->via[k] = j;
            L->from[k] = from;
            L->coord[k] = -1;
            placed[to] = 1;
            if (jt->type != TG_HINGE) continue; /* fixed: the relative angle is held */
            if (is_point(p, to)) continue;      /* a point has no angle of its own */
            L->coord[k] = L->n;
            if (is_point(p, from)) add(L, SEC_ANGLE, to, SEC_SCALE_ANGLE);
            else add(L, SEC_JOINT, j, SEC_SCALE_ANGLE);
        }
    L->npos = L->n;
    add(L, SEC_ROOT_VX, r, SEC_SCALE_SPEED);
    add(L, SEC_ROOT_VY, r, SEC_SCALE_SPEED);
    for (int k = 1; k < L->npos; k++)
        add(L, L->c[k].kind == SEC_JOINT ? SEC_JOINT_RATE : SEC_RATE, L->c[k].i, SEC_SCALE_RATE);
    for (int i = 0; i < p->nneuron; i++) add(L, SEC_U, i, SEC_SCALE_NEURON);
    for (int i = 0; i < p->nneuron; i++) add(L, SEC_V, i, SEC_SCALE_NEURON);
    if (p->ground == GROUND_SPRING)
        for (int c = 0; c < p->ncontact; c++) {
            add(L, SEC_ANCHOR_X, c, SEC_SCALE_LENGTH);
            add(L, SEC_ANCHOR_Y, c, SEC_SCALE_LENGTH);
        }
    if (p->filter == FILTER_SENSED)
        for (int k = 0; k < L->nseg; k++) add(L, SEC_FILTER, L->order[k], SEC_SCALE_RATE);
    if (p->dphi_filter_tau > 0) add(L, SEC_DPHI_FILTER, 0, SEC_SCALE_RATE);
    if (p->dphi_kind == DPHI_DIFFERENCE) add(L, SEC_PHI_PREV, 0, SEC_SCALE_ANGLE);
}

void poincare_name(const tg_params *p, const sec_comp *c, char *buf, size_t n)
{
    const char *seg = c->i >= 0 && c->i < p->nseg ? p->seg[c->i].name : "?";
    const char *jnt = c->i >= 0 && c->i < p->njoint ? p->joint[c->i].name : "?";
    const char *neu = c->i >= 0 && c->i < p->nneuron ? p->neuron[c->i] : "?";
    const char *con = c->i >= 0 && c->i < p->ncontact ? p->contact[c->i].name : "?";
    switch (c->kind) {
    case SEC_ROOT_Y: snprintf(buf, n, "root.y"); break;
    case SEC_ANGLE: snprintf(buf, n, "angle.%s", seg); break;
    case SEC_JOINT: snprintf(buf, n, "joint.%s", jnt); break;
    case SEC_ROOT_VX: snprintf(buf, n, "root.vx"); break;
    case SEC_ROOT_VY: snprintf(buf, n, "root.vy"); break;
    case SEC_RATE: snprintf(buf, n, "rate.%s", seg); break;
    case SEC_JOINT_RATE: snprintf(buf, n, "joint_rate.%s", jnt); break;
    case SEC_U: snprintf(buf, n, "u.%s", neu); break;
    case SEC_V: snprintf(buf, n, "v.%s", neu); break;
    case SEC_ANCHOR_X: snprintf(buf, n, "anchor_x.%s", con); break;
    case SEC_ANCHOR_Y: snprintf(buf, n, "anchor_y.%s", con); break;
    case SEC_FILTER: snprintf(buf, n, "filter.%s", seg); break;
    case SEC_DPHI_FILTER: snprintf(buf, n, "dphi_filter"); break;
    case SEC_PHI_PREV: snprintf(buf, n, "phi_prev"); break;
    }
}

/* A segment's angle in Taga's convention now, continuous with the last one sensed (as
 * body_read computes it, without writing it). */
static double seg_angle(const tg_sim *s, int i)
{
    const dReal *R = dBodyGetRotation(s->body[i]);
    double th = s->p->angle0[i] - atan2(R[4], R[0]);
    double prev = s->th_raw[i];
    while (th - prev > M_PI) th -= 2 * M_PI;
    while (th - prev < -M_PI) th += 2 * M_PI;
    return th;
}

static double seg_rate(const tg_sim *s, int i) { return -dBodyGetAngularVel(s->body[i])[2]; }

void poincare_read(const tg_sim *s, const sec_layout *L, double *x)
{
    const tg_params *p = s->p;
    double P[2], V[2];
    body_point(s, p->root.seg, p->root.frac, P);
    body_point_vel(s, p->root.seg, p->root.frac, V);
    for (int k = 0; k < L->n; k++) {
        const sec_comp *c = &L->c[k];
        const tg_joint *jt = &p->joint[c->i];
        double v = 0;
        switch (c->kind) {
        case SEC_ROOT_Y: v = P[1]; break;
        case SEC_ANGLE: v = seg_angle(s, c->i); break;
        case SEC_JOINT: v = seg_angle(s, jt->body1) - seg_angle(s, jt->body2); break;
        case SEC_ROOT_VX: v = V[0]; break;
        case SEC_ROOT_VY: v = V[1]; break;
        case SEC_RATE: v = seg_rate(s, c->i); break;
        case SEC_JOINT_RATE: v = seg_rate(s, jt->body1) - seg_rate(s, jt->body2); break;
        case SEC_U: v = s->u[c->i]; break;
        case SEC_V: v = s->v[c->i]; break;
        case SEC_ANCHOR_X:
        case SEC_ANCHOR_Y:
            if (s->spring_active[c->i]) {
                double X[2];
                body_point_at(s, &p->contact[c->i].at, X);
                int a = c->kind == SEC_ANCHOR_Y;
                v = s->spring_anchor[c->i][a] - X[a];
            }
            break;
        case SEC_FILTER: v = s->w_filt[c->i]; break;
        case SEC_DPHI_FILTER: v = s->dphi_filt; break;
        case SEC_PHI_PREV: v = s->phi_prev; break;
        }
        x[k] = v;
    }
}

/* Place body b (holding segment seg) so that seg's point at frac is at P moving at V, its
 * rotation and angular velocity already set. */
static void place_at(tg_sim *s, int seg, double frac, const double P[2], const double V[2])
{
    dBodyID b = s->body[seg];
    double q[2], vq[2];
    dBodySetPosition(b, 0, 0, 0);
    dBodySetLinearVel(b, 0, 0, 0);
    body_point(s, seg, frac, q);      /* the point relative to the body's origin */
    body_point_vel(s, seg, frac, vq); /* its velocity from the rotation alone */
    dBodySetPosition(b, P[0] - q[0], P[1] - q[1], 0);
    dBodySetLinearVel(b, V[0] - vq[0], V[1] - vq[1], 0);
}

int poincare_write(tg_sim *s, const sec_layout *L, const double *x)
{
    const tg_params *p = s->p;
    for (int k = 0; k < L->n; k++)
        if (!isfinite(x[k])) return -1;
    /* every segment's angle and rate: from the components, held (a point) or fixed to the
     * segment before it (a fixed joint keeps the relative angle it has) */
    double th[TG_MAX_SEG], w[TG_MAX_SEG];
    int rate0 = L->npos + 2; /* the rates follow the coordinates and the root's two velocities */
    for (int k = 0; k < L->nseg; k++) {
        int seg = L->order[k], from = L->from[k], ci = L->coord[k];
        if (ci >= 0) {
            const sec_comp *c = &L->c[ci];
            double q = x[ci], qd = x[rate0 + ci - 1];
            if (c->kind == SEC_ANGLE) {
                th[seg] = q;
                w[seg] = qd;
            } else { /* a joint angle: angle(body1) - angle(body2) */
                const tg_joint *jt = &p->joint[c->i];
                if (seg == jt->body2) { th[seg] = th[jt->body1] - q; w[seg] = w[jt->body1] - qd; }
                else { th[seg] = th[jt->body2] + q; w[seg] = w[jt->body2] + qd; }
            }
        } else if (from >= 0 && p->joint[L->via[k]].type == TG_FIXED) {
            th[seg] = th[from] + seg_angle(s, seg) - seg_angle(s, from);
            w[seg] = w[from];
        } else { /* held: a point, or the root when it is one */
            th[seg] = seg_angle(s, seg);
            w[seg] = seg_rate(s, seg);
        }
    }
    double root0[2]; /* the root point keeps its forward position */
    body_point(s, p->root.seg, p->root.frac, root0);
    /* rotations first (a merged body once, by the first of its segments) */
    int done[TG_MAX_SEG] = { 0 };
    for (int k = 0; k < L->nseg; k++) {
        int seg = L->order[k], prim = -1;
        for (int i = 0; i < p->nseg; i++)
            if (s->body[i] == s->body[seg] && s->primary[i]) prim = i;
        if (prim < 0 || done[prim]) continue;
        done[prim] = 1;
        double phi = p->angle0[seg] - th[seg]; /* the rotation since the start, counter-clockwise */
        double cs[2] = { cos(phi), sin(phi) };
        body_set_planar_rotation(s->body[prim], cs);
        s->proj_cs[prim][0] = cs[0];
        s->proj_cs[prim][1] = cs[1];
        dBodySetAngularVel(s->body[prim], 0, 0, -w[seg]);
        if (p->filter == FILTER_BODIES) /* the filter's memory is the bodies' rate */
            for (int i = 0; i < p->nseg; i++)
                if (s->body[i] == s->body[prim]) s->w_filt[i] = w[seg];
    }
    /* then positions and velocities from the root outwards */
    int seen[TG_MAX_SEG] = { 0 };
    for (int k = 0; k < L->nseg; k++) {
        int seg = L->order[k];
        int prim = -1;
        for (int i = 0; i < p->nseg && prim < 0; i++)
            if (s->body[i] == s->body[seg] && s->primary[i]) prim = i;
        if (prim < 0 || seen[prim]) continue;
        seen[prim] = 1;
        double P[2], V[2];
        if (k == 0) {
            P[0] = root0[0];
            P[1] = x[0];
            V[0] = x[L->npos];
            V[1] = x[L->npos + 1];
            place_at(s, seg, p->root.frac, P, V);
        } else {
            const tg_joint *jt = &p->joint[L->via[k]];
            int from = L->from[k];
            double ff = from == jt->body1 ? jt->p1.frac : jt->p2.frac;
            double ft = from == jt->body1 ? jt->p2.frac : jt->p1.frac;
            body_point(s, from, ff, P);
            body_point_vel(s, from, ff, V);
            place_at(s, seg, ft, P, V);
        }
    }
    for (int k = L->npos; k < L->n; k++) {
        const sec_comp *c = &L->c[k];
        switch (c->kind) {
        case SEC_U: s->u[c->i] = x[k]; s->y[c->i] = tg_f(x[k]); break;
        case SEC_V: s->v[c->i] = x[k]; break;
        case SEC_ANCHOR_X:
        case SEC_ANCHOR_Y:
            if (s->spring_active[c->i]) {
                double X[2];
                body_point_at(s, &p->contact[c->i].at, X);
                int a = c->kind == SEC_ANCHOR_Y;
                s->spring_anchor[c->i][a] = X[a] + x[k];
            }
            break;
        case SEC_FILTER:
            for (int i = 0; i < p->nseg; i++)
                if (s->body[i] == s->body[c->i]) s->w_filt[i] = x[k];
            break;
        case SEC_DPHI_FILTER: s->dphi_filt = x[k]; break;
        case SEC_PHI_PREV: s->phi_prev = x[k]; break;
        default: break;
        }
    }
    s->cpg_changed = 1; /* CVODE restarts from the neurons as set */
    return 0;
}

double poincare_distance(const sec_layout *L, const double *a, const double *b)
{
    if (L->n == 0) return NAN;
    double sum = 0;
    for (int k = 0; k < L->n; k++) {
        double d = (a[k] - b[k]) / L->c[k].scale;
        sum += d * d;
    }
    return sqrt(sum / L->n);
}

double poincare_height(const tg_sim *s, int *contact)
{
    const tg_params *p = s->p;
    double h = INFINITY;
    int best = -1;
    for (int c = 0; c < p->ncontact; c++) {
        if (p->contact[c].foot != 0) continue;
        double X[2];
        body_point_at(s, &p->contact[c].at, X);
        double hc = X[1] - (p->ground == GROUND_SPRING ? 0 : p->contact[c].radius);
        if (hc < h) { h = hc; best = c; }
    }
    if (contact) *contact = best;
    return h;
}

/* The crossing is found from the heights after two consecutive steps; the reduced state is
 * read only at the step before a likely crossing (the point would reach the ground within 4
 * steps at its vertical speed) and at the crossing, so that the steps in between cost two
 * points' heights. */
void poincare_track(tg_sim *s)
{
    tg_section_track *k = &s->cur_stride.track;
    const tg_params *p = s->p;
    int c;
    double h = poincare_height(s, &c);
    if (c < 0) return;
    if (k->have_h && k->h_prev > 0 && h <= 0) {
        sec_layout L;
        poincare_layout(p, &L);
        double now[TG_MAX_SEC];
        poincare_read(s, &L, now);
        double a = k->h_prev / (k->h_prev - h); /* where in the step it crossed */
        if (k->prev_ok) {
            for (int i = 0; i < L.n; i++) k->cand[i] = k->prev[i] + a * (now[i] - k->prev[i]);
            k->cand_t = s->t - (1 - a) * p->dt;
            k->cand_ok = 1;
        } else k->cand_ok = 0; /* not foreseen: it cannot be interpolated (too fast a fall) */
    }
    k->prev_ok = 0;
    if (h > 0) {
        double V[2];
        body_point_at_vel(s, &p->contact[c].at, V);
        if (V[1] < 0 && h <= -4 * p->dt * V[1]) {
            sec_layout L;
            poincare_layout(p, &L);
            poincare_read(s, &L, k->prev);
            k->prev_ok = 1;
        }
    }
    k->h_prev = h;
    k->have_h = 1;
}

int poincare_take(tg_sim *s, double *x, double *t)
{
    tg_section_track *k = &s->cur_stride.track;
    int ok = k->cand_ok;
    if (ok) {
        memcpy(x, k->cand, sizeof k->cand);
        *t = k->cand_t;
    }
    k->cand_ok = 0;
    return ok;
}

/* The reduced state at the end of stride i (the next stride's start), or NULL. */
static const double *end_state(const tg_sim *s, size_t i)
{
    if (i + 1 < s->nstride) return s->stride[i + 1].sec_ok ? s->stride[i + 1].sec : NULL;
    return i + 1 == s->nstride && s->cur_stride.sec_ok ? s->cur_stride.sec : NULL;
}

long poincare_converged(const tg_sim *s, double from, double tol, int k)
{
    if (k < 1 || s->nstride < (size_t)k) return -1;
    sec_layout L;
    poincare_layout(s->p, &L);
    int run = 0;
    for (size_t j = 0; j < s->nstride; j++) {
        const tg_stride *st = &s->stride[j];
        if (st->t0 >= from && st->sec_ok && isfinite(st->rm_dist) && st->rm_dist < tol) run++;
        else run = 0;
        if (run < k) continue;
        /* the window's k + 1 heel strikes, every pair within tol */
        const double *x[TG_MAX_LC_STRIDES + 1];
        int m = 0, ok = 1;
        for (size_t i = j + 1 - (size_t)k; i <= j; i++) x[m++] = s->stride[i].sec;
        if (!(x[m++] = end_state(s, j))) ok = 0;
        for (int a = 0; a < m && ok; a++)
            for (int b = a + 1; b < m && ok; b++)
                if (!(poincare_distance(&L, x[a], x[b]) < tol)) ok = 0;
        if (ok) return (long)j;
    }
    return -1;
}
