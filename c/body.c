/* body.c: the musculo-skeletal system in ODE (thesis 2.2, 3.4).
 *
 * Every segment is an ODE body whose origin is its centre of mass; its axis runs from its top
 * end to its bottom end. Bodies start with the identity rotation, so the axis in the body frame
 * is the initial world axis (cos th0, -sin th0). Joints are hinges about z, fixed joints (the
 * two-part feet) or torque-only channels. With numerics.fixed_joints = merge, segments glued
 * by fixed joints become one rigid ODE body (ODE's manual advises this over a fixed joint);
 * each keeps its own frame inside it. numerics.planar chooses how the sagittal plane is kept:
 * ODE hinges about z with a plane-2d joint on the root (hinge_plane2d), or ball joints with
 * every body projected back onto the plane after each step (ball_projection, see below). The root segment carries ODE's plane-2d joint, which
 * with the hinges keeps the whole walker in the sagittal plane.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "body.h"

static void axis_of(double th, double a[2])
{
    a[0] = cos(th);
    a[1] = -sin(th);
}

/* Offset of a point of a segment (a fraction along its axis, then along m further along it and
 * across m across it: along the axis turned a quarter turn counter-clockwise) in its ODE
 * body's frame. */
static void local_point(const tg_sim *s, int seg, double frac, double along, double across, double out[2])
{
    const tg_segment *sg = &s->p->seg[seg];
    double off = (frac - sg->com) * sg->length + along;
    out[0] = s->com_off[seg][0] + off * s->axis0[seg][0];
    out[1] = s->com_off[seg][1] + off * s->axis0[seg][1];
    if (across != 0) {
        out[0] -= across * s->axis0[seg][1];
        out[1] += across * s->axis0[seg][0];
    }
}

typedef void (*rel_point_fn)(dBodyID, dReal, dReal, dReal, dVector3);

static void world_of(const tg_sim *s, int seg, double frac, double along, double across, rel_point_fn fn,
                     double out[2])
{
    double l[2];
    dVector3 w;
    local_point(s, seg, frac, along, across, l);
    fn(s->body[seg], l[0], l[1], 0, w);
    out[0] = w[0];
    out[1] = w[1];
}

void body_point(const tg_sim *s, int seg, double frac, double out[2])
{
    world_of(s, seg, frac, 0, 0, dBodyGetRelPointPos, out);
}

void body_point_vel(const tg_sim *s, int seg, double frac, double out[2])
{
    world_of(s, seg, frac, 0, 0, dBodyGetRelPointVel, out);
}

void body_point_at(const tg_sim *s, const tg_point *pt, double out[2])
{
    world_of(s, pt->seg, pt->frac, pt->along, pt->across, dBodyGetRelPointPos, out);
}

void body_point_at_vel(const tg_sim *s, const tg_point *pt, double out[2])
{
    world_of(s, pt->seg, pt->frac, pt->along, pt->across, dBodyGetRelPointVel, out);
}

/* Place every segment from the root through the joints (breadth first). */
static int place(tg_sim *s, double pos[][2], double vel[][2], yt_error *err)
{
    const tg_params *p = s->p;
    int placed[TG_MAX_SEG] = { 0 };
    double a[TG_MAX_SEG][2];
    for (int i = 0; i < p->nseg; i++) axis_of(p->angle0[i], a[i]);

    /* point P of segment i at frac f: COM + (f - com) L a_i; velocity adds w x r with
     * w_z = -dth/dt (Taga's angles turn clockwise) */
    int r = p->root.seg;
    const tg_segment *rs = &p->seg[r];
    double off = (p->root.frac - rs->com) * rs->length;
    double wz = -p->angvel0[r];
    pos[r][0] = p->root_pos[0] - off * a[r][0];
    pos[r][1] = p->root_pos[1] - off * a[r][1];
    vel[r][0] = p->root_vel[0] - wz * -(off * a[r][1]);
    vel[r][1] = p->root_vel[1] - wz * (off * a[r][0]);
    placed[r] = 1;
    for (int pass = 0; pass < p->nseg; pass++) {
        for (int j = 0; j < p->njoint; j++) {
            const tg_joint *jt = &p->joint[j];
            if (jt->type == TG_TORQUE) continue;
            int from, to;
            double ff, ft;
            if (placed[jt->body1] && !placed[jt->body2]) {
                from = jt->body1; ff = jt->p1.frac; to = jt->body2; ft = jt->p2.frac;
            } else if (placed[jt->body2] && !placed[jt->body1]) {
                from = jt->body2; ff = jt->p2.frac; to = jt->body1; ft = jt->p1.frac;
            } else continue;
            const tg_segment *sf = &p->seg[from], *st = &p->seg[to];
            double of = (ff - sf->com) * sf->length, ot = (ft - st->com) * st->length;
            double P[2] = { pos[from][0] + of * a[from][0], pos[from][1] + of * a[from][1] };
            double wf = -p->angvel0[from], wt = -p->angvel0[to];
            double VP[2] = { vel[from][0] - wf * of * a[from][1], vel[from][1] + wf * of * a[from][0] };
            pos[to][0] = P[0] - ot * a[to][0];
            pos[to][1] = P[1] - ot * a[to][1];
            /* v_COM = v_P - w x (P - COM), P - COM = ot a */
            vel[to][0] = VP[0] + wt * ot * a[to][1];
            vel[to][1] = VP[1] - wt * ot * a[to][0];
            placed[to] = 1;
        }
    }
    for (int i = 0; i < p->nseg; i++)
        if (!placed[i]) {
            yt_fail(err, "segment '%s' is not connected to the root segment '%s' by hinge or fixed "
                    "joints (joints)", p->seg[i].name, p->seg[r].name);
            return -1;
        }
    return 0;
}

/* Segments glued by fixed joints, when merged, form one ODE body: group[i] is the first
 * segment of i's group. */
static void fixed_groups(const tg_params *p, int group[])
{
    for (int i = 0; i < p->nseg; i++) group[i] = i;
    if (p->fixed_joints != FIXED_MERGE) return;
    for (int changed = 1; changed;) {
        changed = 0;
        for (int j = 0; j < p->njoint; j++) {
            const tg_joint *jt = &p->joint[j];
            if (jt->type != TG_FIXED) continue;
            int a = group[jt->body1], b = group[jt->body2];
            if (a == b) continue;
            int lo = a < b ? a : b, hi = a < b ? b : a;
            for (int i = 0; i < p->nseg; i++)
                if (group[i] == hi) group[i] = lo;
            changed = 1;
        }
    }
}

int body_build(tg_sim *s, yt_error *err)
{
    const tg_params *p = s->p;
    double pos[TG_MAX_SEG][2], vel[TG_MAX_SEG][2];
    if (place(s, pos, vel, err)) return -1;
    int group[TG_MAX_SEG];
    fixed_groups(p, group);
    s->mass_total = 0;
    for (int i = 0; i < p->nseg; i++) {
        axis_of(p->angle0[i], s->axis0[i]);
        s->mass_total += p->seg[i].mass;
        s->primary[i] = group[i] == i;
    }
    for (int g = 0; g < p->nseg; g++) {
        if (group[g] != g) continue;
        /* one rigid body: total mass, centre of mass, inertia about it (parallel axes) */
        double m = 0, cx = 0, cy = 0;
        for (int i = 0; i < p->nseg; i++)
            if (group[i] == g) {
                m += p->seg[i].mass;
                cx += p->seg[i].mass * pos[i][0];
                cy += p->seg[i].mass * pos[i][1];
            }
        cx /= m;
        cy /= m;
        double I = 0;
        for (int i = 0; i < p->nseg; i++)
            if (group[i] == g) {
                double dx = pos[i][0] - cx, dy = pos[i][1] - cy;
                I += p->seg[i].inertia + p->seg[i].mass * (dx * dx + dy * dy);
                s->com_off[i][0] = dx;
                s->com_off[i][1] = dy;
            }
        dBodyID b = dBodyCreate(s->world);
        dMass dm;
        dMassSetZero(&dm);
        dMassSetParameters(&dm, m, 0, 0, 0, I, I, I, 0, 0, 0);
        dBodySetMass(b, &dm);
        dBodySetPosition(b, cx, cy, 0);
        /* the group moves as the first segment does: v_COM = v_g + w x (COM - x_g) */
        double wz = -p->angvel0[g];
        dBodySetLinearVel(b, vel[g][0] - wz * (cy - pos[g][1]), vel[g][1] + wz * (cx - pos[g][0]), 0);
        dBodySetAngularVel(b, 0, 0, wz);
        dBodySetAutoDisableFlag(b, 0);
        s->proj_cs[g][0] = 1;
        s->proj_cs[g][1] = 0;
        dBodySetGyroscopicMode(b, 0);
        for (int i = 0; i < p->nseg; i++)
            if (group[i] == g) s->body[i] = b;
    }
    for (int i = 0; i < p->nseg; i++) {
        const tg_segment *sg = &p->seg[i];
        /* collision shape: a capsule spanning the segment (sphere for a point segment) */
        double len = sg->length - 2 * sg->radius;
        dGeomID g = len > 0 ? dCreateCapsule(s->space, sg->radius, len) : dCreateSphere(s->space, sg->radius);
        dGeomSetBody(g, s->body[i]);
        double c[2];
        local_point(s, i, 0.5, 0, 0, c);
        dGeomSetOffsetPosition(g, c[0], c[1], 0);
        if (len > 0) {
            dMatrix3 R;
            dRFromZAxis(R, s->axis0[i][0], s->axis0[i][1], 0);
            dGeomSetOffsetRotation(g, R);
        }
        s->seg_geom[i] = g;
        dGeomSetData(g, (void *)(intptr_t)(-1 - i));
    }
    for (int c = 0; c < p->ncontact; c++) {
        const tg_contact *ct = &p->contact[c];
        dGeomID g = dCreateSphere(s->space, ct->radius);
        dGeomSetBody(g, s->body[ct->at.seg]);
        double l[2];
        local_point(s, ct->at.seg, ct->at.frac, ct->at.along, ct->at.across, l);
        dGeomSetOffsetPosition(g, l[0], l[1], 0);
        dGeomSetData(g, (void *)(intptr_t)c);
        s->contact_geom[c] = g;
    }
    for (int j = 0; j < p->njoint; j++) {
        const tg_joint *jt = &p->joint[j];
        s->joint[j] = NULL;
        if (jt->type == TG_TORQUE) continue;
        dBodyID b1 = s->body[jt->body1], b2 = s->body[jt->body2];
        if (b1 == b2) continue; /* merged into one body */
        double P[2];
        body_point(s, jt->body1, jt->p1.frac, P);
        if (jt->type == TG_HINGE && p->planar == PLANAR_BALL_PROJECTION) {
            dJointID h = dJointCreateBall(s->world, 0);
            dJointAttach(h, b1, b2);
            dJointSetBallAnchor(h, P[0], P[1], 0);
            s->joint[j] = h;
        } else if (jt->type == TG_HINGE) {
            dJointID h = dJointCreateHinge(s->world, 0);
            dJointAttach(h, b1, b2);
            dJointSetHingeAnchor(h, P[0], P[1], 0);
            dJointSetHingeAxis(h, 0, 0, 1);
            s->joint[j] = h;
        } else {
            dJointID f = dJointCreateFixed(s->world, 0);
            dJointAttach(f, b1, b2);
            dJointSetFixed(f);
            s->joint[j] = f;
        }
    }
    if (p->planar == PLANAR_HINGE_PLANE2D) {
        s->plane2d = dJointCreatePlane2D(s->world, 0);
        dJointAttach(s->plane2d, s->body[p->plane_root], 0);
    }
    return 0;
}

/* The rotation by the angle whose cosine and sine are cs, about z. */
void body_set_planar_rotation(dBodyID b, const double cs[2])
{
    dMatrix3 Rz = { cs[0], -cs[1], 0, 0, cs[1], cs[0], 0, 0, 0, 0, 1, 0 };
    dBodySetRotation(b, Rz);
}

/* planar = ball_projection: put every body back onto the sagittal plane after a step (z,
 * its velocity, and the rotations about x and y set to zero). Each hinge is then a ball joint
 * with the same planar dynamics: 3 constraint rows instead of 5, and no plane-2d joint. */
void body_project(tg_sim *s)
{
    const tg_params *p = s->p;
    if (p->planar != PLANAR_BALL_PROJECTION) return;
    for (int i = 0; i < p->nseg; i++) {
        if (!s->primary[i]) continue;
        dBodyID b = s->body[i];
        const dReal *x = dBodyGetPosition(b), *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b);
        const dReal *R = dBodyGetRotation(b);
        double c = R[0], sn = R[4], r = sqrt(c * c + sn * sn);
        s->proj_cs[i][0] = c / r;
        s->proj_cs[i][1] = sn / r;
        body_set_planar_rotation(b, s->proj_cs[i]);
        dBodySetPosition(b, x[0], x[1], 0);
        dBodySetLinearVel(b, v[0], v[1], 0);
        dBodySetAngularVel(b, 0, 0, w[2]);
    }
}

/* Angles in Taga's convention from the body rotations, kept continuous. */
void body_read(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int i = 0; i < p->nseg; i++) {
        const dReal *R = dBodyGetRotation(s->body[i]);
        const dReal *w = dBodyGetAngularVel(s->body[i]);
        double phi = atan2(R[4], R[0]); /* counter-clockwise rotation since the start */
        double th = p->angle0[i] - phi;
        if (s->step > 0) {
            double prev = s->th_raw[i];
            while (th - prev > M_PI) th -= 2 * M_PI;
            while (th - prev < -M_PI) th += 2 * M_PI;
        }
        s->th_raw[i] = th;
        s->w_raw[i] = -w[2];
    }
}

void body_gravity(tg_sim *s)
{
    const tg_params *p = s->p;
    double gx = -p->g * sin(p->slope), gy = -p->g * cos(p->slope);
    if (p->grav_mode == GRAV_WORLD) {
        dWorldSetGravity(s->world, gx, gy, 0);
        return;
    }
    dWorldSetGravity(s->world, 0, 0, 0);
    for (int i = 0; i < p->nseg; i++) {
        if (!s->primary[i]) continue;
        dMass m;
        dBodyGetMass(s->body[i], &m);
        dBodyAddForce(s->body[i], m.mass * gx, m.mass * gy, 0);
    }
}

/* Joint torque T: +T on body1 (Taga's clockwise sense), -T on body2 if it reacts. */
void body_apply_joint_torques(tg_sim *s)
{
    const tg_params *p = s->p;
    for (int j = 0; j < p->njoint; j++) {
        const tg_joint *jt = &p->joint[j];
        double T = s->Tj[j];
        if (T == 0) continue;
        if (jt->body1 != TG_GROUND) dBodyAddTorque(s->body[jt->body1], 0, 0, -T);
        if (jt->body2 != TG_GROUND && (jt->reaction || jt->body1 == TG_GROUND))
            dBodyAddTorque(s->body[jt->body2], 0, 0, T);
    }
}

void body_cog(const tg_sim *s, double cog[2], double cogv[2])
{
    const tg_params *p = s->p;
    double mx = 0, my = 0, mvx = 0, mvy = 0, M = 0;
    for (int i = 0; i < p->nseg; i++) {
        if (!s->primary[i]) continue;
        dMass m;
        dBodyGetMass(s->body[i], &m);
        const dReal *x = dBodyGetPosition(s->body[i]);
        const dReal *v = dBodyGetLinearVel(s->body[i]);
        mx += m.mass * x[0];
        my += m.mass * x[1];
        mvx += m.mass * v[0];
        mvy += m.mass * v[1];
        M += m.mass;
    }
    cog[0] = mx / M;
    cog[1] = my / M;
    cogv[0] = mvx / M;
    cogv[1] = mvy / M;
}
