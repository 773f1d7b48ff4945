/* ground.c: foot-ground interaction (thesis 2.2, 3.4.2, 3.5).
 *
 * ode_contact: the ground is an ODE plane. Each step the collision report between the plane
 * and the walker's geoms creates temporary contact joints, which act for that step only and
 * are emptied after it (thesis 3.4.2). Their softness comes from a spring k and damper b:
 * ERP = h k / (h k + b), CFM = 1 / (h k + b); friction is Coulomb with mu. Only the contact
 * points (heel, toe) touch the ground until the walker has fallen; afterwards every segment
 * does. A segment marked fall_contact that touches the ground is reported to the outcome.
 *
 * spring: Taga's ground, a spring and damper anchored at the touchdown point and applied as
 * forces: Fx = -k (x - x0) - b vx, Fy = -k (y - y0) + b max(0, -vy) (Taga 1991). With
 * world.ground.vertical = ground the vertical spring acts from y = 0 instead of y0, and with
 * ramp = d both forces are scaled by the penetration over d while it is below d (Taga 1995
 * eq. 11: G(d) = 100 d over the first 1 cm).
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "ground.h"

#include "body.h"
#include "run.h"

void contact_erp_cfm(double h, double k, double b, double *erp, double *cfm)
{
    double d = h * k + b;
    *erp = h * k / d;
    *cfm = 1.0 / d;
}

static void add_contact(tg_sim *s, dContactGeom *cg, dBodyID body, int tag)
{
    if (s->nrec >= TG_MAX_GROUND_REC) { /* cannot happen: 4 per geom at most (run.h) */
        s->failure = "more ground contacts than TG_MAX_GROUND_REC";
        return;
    }
    const tg_params *p = s->p;
    dContact c;
    memset(&c, 0, sizeof c);
    c.geom = *cg;
    double erp, cfm;
    contact_erp_cfm(p->dt, p->ground_k, p->ground_b, &erp, &cfm);
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1 | dContactFDir1 | dContactMu2;
    c.surface.mu2 = 0; /* no friction row along z: the walker is held in the sagittal plane */
    c.surface.mu = p->ground_mu;
    c.surface.soft_erp = erp;
    c.surface.soft_cfm = cfm;
    c.fdir1[0] = 1;
    c.fdir1[1] = 0;
    c.fdir1[2] = 0;
    dJointID j = dJointCreateContact(s->world, s->contact_group, &c);
    dJointAttach(j, body, 0);
    int r = s->nrec++;
    dJointSetFeedback(j, &s->fb[r]);
    s->rec[r].pos[0] = cg->pos[0];
    s->rec[r].pos[1] = cg->pos[1];
    s->rec[r].contact = tag;
}

/* One walker geom against the ground plane: contact joints for the contact points, and for any
 * segment once the walker has fallen; a segment marked fall_contact that touches is reported. */
static void collide_geom(tg_sim *s, dGeomID g)
{
    int tag = (int)(intptr_t)dGeomGetData(g);
    dContactGeom cg[4];
    int n = dCollide(g, s->plane, 4, cg, sizeof cg[0]);
    if (n <= 0) return;
    if (tag < 0) {
        int seg = -1 - tag;
        if (s->p->seg[seg].fall_contact) s->segment_touch[seg] = 1;
        if (!s->fallen) return;
    }
    for (int i = 0; i < n; i++) add_contact(s, &cg[i], dGeomGetBody(g), tag);
}

static void near_cb(void *data, dGeomID o1, dGeomID o2)
{
    tg_sim *s = data;
    if ((o1 == s->plane) == (o2 == s->plane)) return; /* only walker against ground */
    collide_geom(s, o1 == s->plane ? o2 : o1);
}

/* A segment's capsule (or sphere) touches the plane y = 0 when its lowest capping sphere's
 * centre is no higher than its radius: ODE's capsule-plane and sphere-plane test, here from
 * the segment's own end points, so that no collision is computed for a segment that cannot
 * make a contact (before a fall only the contact points do). */
static int segment_touches(const tg_sim *s, int seg)
{
    const tg_segment *sg = &s->p->seg[seg];
    double cap = sg->length - 2 * sg->radius > 0 ? sg->radius / sg->length : 0.5;
    double a[2], b[2];
    body_point(s, seg, cap, a);
    if (a[1] <= sg->radius) return 1;
    body_point(s, seg, 1 - cap, b);
    return b[1] <= sg->radius;
}

static void spring_forces(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int c = 0; c < p->ncontact; c++) {
        const tg_contact *ct = &p->contact[c];
        double x[2], v[2];
        body_point_at(s, &ct->at, x);
        if (x[1] >= 0) { s->spring_active[c] = 0; continue; }
        body_point_at_vel(s, &ct->at, v);
        if (!s->spring_active[c]) {
            s->spring_active[c] = 1;
            s->spring_anchor[c][0] = x[0];
            s->spring_anchor[c][1] = x[1];
        }
        double y0 = p->ground_vertical_zero ? 0 : s->spring_anchor[c][1];
        double fx = -p->ground_k * (x[0] - s->spring_anchor[c][0]) - p->ground_b * v[0];
        double fy = -p->ground_k * (x[1] - y0) + p->ground_b * (v[1] < 0 ? -v[1] : 0);
        if (p->ground_ramp > 0 && -x[1] < p->ground_ramp) {
            /* Taga 1995 eq. 11: the force ramps in over the first ground_ramp of penetration */
            double gate = -x[1] / p->ground_ramp;
            fx *= gate;
            fy *= gate;
        }
        dBodyAddForceAtPos(s->body[ct->at.seg], fx, fy, 0, x[0], x[1], 0);
        if (s->nrec >= TG_MAX_GROUND_REC) s->failure = "more ground contacts than TG_MAX_GROUND_REC";
        else {
            tg_ground_rec *r = &s->rec[s->nrec++];
            r->pos[0] = x[0];
            r->pos[1] = x[1];
            r->f[0] = fx;
            r->f[1] = fy;
            r->contact = c;
        }
    }
    /* segments other than the contact points: detected for the fall rule, and (once
     * fallen) pushed out by the same spring form without an anchor */
    for (int i = 0; i < p->nseg; i++) {
        dContactGeom cg[4];
        int n = dCollide(s->seg_geom[i], s->plane, 4, cg, sizeof cg[0]);
        if (n <= 0) continue;
        if (p->seg[i].fall_contact) s->segment_touch[i] = 1;
        if (!s->fallen) continue;
        for (int k = 0; k < n; k++) {
            dVector3 v;
            dBodyGetPointVel(s->body[i], cg[k].pos[0], cg[k].pos[1], 0, v);
            double fy = p->ground_k * cg[k].depth + p->ground_b * (v[1] < 0 ? -v[1] : 0);
            double fx = -p->ground_b * v[0];
            dBodyAddForceAtPos(s->body[i], fx, fy, 0, cg[k].pos[0], cg[k].pos[1], 0);
        }
    }
}

void ground_before_step(tg_sim *s)
{
    s->nrec = 0;
    memset(s->segment_touch, 0, sizeof s->segment_touch);
    if (s->p->ground == GROUND_SPRING) spring_forces(s);
    else if (s->step == 0) dSpaceCollide2(s->plane, (dGeomID)s->space, s, near_cb);
    else {
        /* The walker's geoms in the order ODE's simple space keeps them, which is the order of
         * its collision pass: the first pass (step 0) cleaned every geom, the step after it
         * moved them to the front in a fixed order, and with no pass since (a pass only
         * computes bounding boxes here: the plane's is infinite) they keep that order, the
         * order every later pass would have found. */
        if (!s->ngeom_order) {
            s->ngeom_order = dSpaceGetNumGeoms(s->space);
            for (int i = 0; i < s->ngeom_order; i++) {
                s->geom_order[i] = dSpaceGetGeom(s->space, i);
                s->geom_tag[i] = (int)(intptr_t)dGeomGetData(s->geom_order[i]);
            }
        }
        for (int i = 0; i < s->ngeom_order; i++) {
            int tag = s->geom_tag[i];
            if (tag >= 0 || s->fallen) collide_geom(s, s->geom_order[i]);
            else if (s->p->seg[-1 - tag].fall_contact && segment_touches(s, -1 - tag)) s->segment_touch[-1 - tag] = 1;
        }
    }
}

void ground_after_step(tg_sim *s)
{
    if (s->p->ground == GROUND_ODE) {
        for (int r = 0; r < s->nrec; r++) {
            s->rec[r].f[0] = s->fb[r].f1[0];
            s->rec[r].f[1] = s->fb[r].f1[1];
        }
        dJointGroupEmpty(s->contact_group);
    }
}

void ground_foot_load(const tg_sim *s, double load[2])
{
    load[0] = load[1] = 0;
    for (int r = 0; r < s->nrec; r++)
        if (s->rec[r].contact >= 0 && s->rec[r].f[1] > 0) load[s->p->contact[s->rec[r].contact].foot] += s->rec[r].f[1];
}
