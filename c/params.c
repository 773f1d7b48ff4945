/* params.c: bind the resolved YAML tree to tg_params, checking every key, type and range.
 *
 * Each block of the parameter files is a table of fields (pb_field, include/pbind.h): the key,
 * its kind, where the value goes (offsetof into the block's struct), its range or allowed
 * values. pb_walk() reads a mapping by its table, in the table's order; a
 * mapping of named entries (segments, joints, contacts, muscles) or a list of rows (feedback,
 * muscle terms, impedance, correcting forces, the schedule) by the table of one entry. What no
 * table says (an inertia from the shape, a joint's bodies by its type, which keys a scheduled
 * change takes, the checks across blocks) is a hook at its place in the table.
 *
 * Every error names the file and line, the parameter path, what was found and what is allowed;
 * the first one stops the binding. Unknown keys are errors. `source` keys (the provenance of
 * values) are allowed in every mapping and are checked to be text.
 */
#include "params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "groups.h"
#include "paramsdoc.h"
#include "pbind.h"

#define HOOK(fn) static void fn(pb_ctx *b, const ynode *m, __attribute__((unused)) const pb_field *f, \
                                __attribute__((unused)) char *base)
#define AT(t, m) .off = offsetof(t, m)
#define PT(t, m) .off = offsetof(t, m.seg), .off2 = offsetof(t, m.frac)
#define ARR(t, a, n, c, nn) .off = offsetof(t, a), .off2 = offsetof(t, n), .size = sizeof(((t *)0)->a[0]), .cap = c, \
                            .noun = nn

int params_segment(const tg_params *p, const char *name) { return pb_lookup(p, REF_SEG, name); }
int params_joint(const tg_params *p, const char *name) { return pb_lookup(p, REF_JOINT, name); }
int params_neuron(const tg_params *p, const char *name) { return pb_lookup(p, REF_NEURON, name); }

/* ---- hooks: what the tables do not say ---------------------------------------------------- */

HOOK(world_slope)
{
    if (fabs(b->p->slope) >= M_PI / 2) pb_fail(b, yt_get(m, "slope"), "slope", "a slope is between -pi/2 and pi/2 (radians)");
}

HOOK(numerics_dt)
{
    if (b->p->dt > 0.05) pb_fail(b, yt_get(m, "dt"), "dt", "%g s is out of range (allowed: > 0 and <= 0.05)", b->p->dt);
}

/* a number > 0, or the inertia of a cylinder or a rod from mass, length and radius */
HOOK(seg_inertia)
{
    tg_segment *sg = (tg_segment *)base;
    const ynode *in = pb_child(b, m, "inertia", YT_SCALAR, 1);
    if (!in) return;
    double v = 0;
    double r = sg->radius, len = sg->length;
    if (!strcmp(in->text, "cylinder")) sg->inertia = sg->mass * (3 * r * r + len * len) / 12.0;
    else if (!strcmp(in->text, "rod")) sg->inertia = sg->mass * len * len / 12.0;
    else {
        if (pb_parse_double(in, &v) || v <= 0)
            pb_fail(b, in, "inertia", "'%s' is not an inertia (allowed: a number > 0 in kg m^2, "
                    "cylinder = m(3r^2+L^2)/12, rod = mL^2/12)", in->text);
        sg->inertia = v;
        pb_reg(b, "inertia", &sg->inertia, 1, 1, 1);
    }
    /* ODE needs a positive-definite inertia: refuse what it would abort on */
    if (!b->failed && !(sg->inertia >= TG_MIN_INERTIA && sg->inertia <= TG_MAX_INERTIA))
        pb_fail(b, in, "inertia", "%s gives %g kg m^2 with mass %g kg, length %g m, radius %g m (allowed: %g to %g "
                "kg m^2; rod = mL^2/12 needs a length > 0)", in->text, sg->inertia, sg->mass, sg->length,
                sg->radius, TG_MIN_INERTIA, TG_MAX_INERTIA);
}

/* body1 and body2 (a torque joint may act against the ground), and the anchors of the others */
HOOK(joint_bodies)
{
    tg_joint *j = (tg_joint *)base;
    ref_kind rk = j->type == TG_TORQUE ? REF_SEG_OR_GROUND : REF_SEG;
    j->body1 = pb_ref(b, m, "body1", rk);
    j->body2 = pb_ref(b, m, "body2", rk);
    if (!b->failed && j->body1 == j->body2) pb_fail(b, m, "body2", "a joint joins two different bodies");
    if (j->type != TG_TORQUE) {
        j->p1.seg = j->body1;
        j->p1.frac = pb_point_frac(b, m, "at1", j->body1);
        j->p2.seg = j->body2;
        j->p2.frac = pb_point_frac(b, m, "at2", j->body2);
    } else if (yt_get(m, "at1") || yt_get(m, "at2")) {
        pb_fail(b, m, "at1", "a torque joint has no anchor points (remove at1/at2)");
    }
}

/* An optional number: read when the key is there (registered under it), else left as it is. */
static int opt_num(pb_ctx *b, const ynode *m, const char *key, int range, double *dst)
{
    if (!yt_get(m, key)) return 0;
    pb_num(b, m, key, range, dst);
    return !b->failed;
}

/* An optional choice: the index among choices, or dflt when the key is absent. */
static int opt_enum(pb_ctx *b, const ynode *m, const char *key, const char *choices, int dflt)
{
    return yt_get(m, key) ? pb_enum(b, m, key, choices) : dflt;
}

/* along, across: how far past the `at` point along the segment's axis and off it the point
 * sits (m), 0 when absent (a foot's heel and toe, Taga 1995's triangle) */
HOOK(point_offset)
{
    tg_point *pt = (tg_point *)(base + f->off);
    if (opt_num(b, m, "along", R_ANY, &pt->along)) pb_bound(b, m, "along", pt->along, -TG_MAX_SIZE, TG_MAX_SIZE, "m");
    if (opt_num(b, m, "across", R_ANY, &pt->across)) pb_bound(b, m, "across", pt->across, -TG_MAX_SIZE, TG_MAX_SIZE, "m");
}

/* k_upper, b_upper: the upper limit's own spring and damper (else k and b act on both sides) */
HOOK(limit_upper)
{
    tg_limit *l = &((tg_joint *)base)->limit;
    l->has_k_upper = opt_num(b, m, "k_upper", R_NONNEG, &l->k_upper);
    l->has_b_upper = opt_num(b, m, "b_upper", R_NONNEG, &l->b_upper);
}

HOOK(joint_viscosity) { opt_num(b, m, "viscosity", R_NONNEG, &((tg_joint *)base)->viscosity); }

/* spring ground: the ramp depth and the vertical reference (Taga 1995 eq. 11), both optional */
HOOK(ground_taga)
{
    tg_params *p = b->p;
    if (opt_num(b, m, "ramp", R_NONNEG, &p->ground_ramp)) pb_bound(b, m, "ramp", p->ground_ramp, 0, TG_MAX_SIZE, "m");
    p->ground_vertical_zero = opt_enum(b, m, "vertical", "touchdown|ground", 0);
    if (!b->failed && p->ground != GROUND_SPRING && (p->ground_ramp != 0 || p->ground_vertical_zero))
        pb_fail(b, m, p->ground_ramp != 0 ? "ramp" : "vertical", "only the spring ground takes a ramp or "
                "vertical: ground (allowed here: ramp 0, vertical touchdown)");
}

HOOK(imp_one_sided)
{
    static const int side[] = { 0, 1, -1 };
    ((tg_impedance *)base)->one_sided = side[opt_enum(b, m, "one_sided", "no|positive|negative", 0)];
}

/* lower and upper: each a number or null (no limit on that side) */
HOOK(limit_range)
{
    tg_limit *l = &((tg_joint *)base)->limit;
    const ynode *lo = pb_child(b, m, "lower", YT_SCALAR, 1), *hi = pb_child(b, m, "upper", YT_SCALAR, 1);
    l->has_lower = lo && !yt_is_null(lo);
    l->has_upper = hi && !yt_is_null(hi);
    if (l->has_lower) { l->lower = pb_num_node(b, lo, "lower", R_ANY); pb_reg(b, "lower", &l->lower, 1, 1, 1); }
    if (l->has_upper) { l->upper = pb_num_node(b, hi, "upper", R_ANY); pb_reg(b, "upper", &l->upper, 1, 1, 1); }
    if (!b->failed && l->has_lower && l->has_upper && l->lower > l->upper)
        pb_fail(b, lo, "lower", "lower limit %g is above the upper limit %g", l->lower, l->upper);
}

HOOK(foot_contact)
{
    int k = !strcmp(f->key, "left"), has = 0;
    for (int c = 0; c < b->p->ncontact; c++) has |= b->p->contact[c].foot == k;
    if (!has) pb_fail(b, m, f->key, "this foot has no contact point in contacts");
}

HOOK(neuron_names)
{
    tg_params *p = b->p;
    const ynode *names = pb_child(b, m, "names", YT_SEQ, 1);
    if (names && (names->n == 0 || names->n > TG_MAX_NEURON))
        pb_fail(b, names, "names", "between 1 and %d neurons, found %zu", TG_MAX_NEURON, names->n);
    for (size_t i = 0; names && i < names->n && !b->failed; i++) {
        const ynode *x = names->items[i];
        if (x->kind != YT_SCALAR || strlen(x->text) >= TG_NAME)
            pb_fail(b, x, "names", "a neuron name is a short word");
        if (b->failed) break;
        snprintf(p->neuron[i], TG_NAME, "%s", x->text);
        for (size_t j = 0; j < i; j++)
            if (!strcmp(p->neuron[j], x->text)) pb_fail(b, x, "names", "neuron '%s' is named twice", x->text);
        p->nneuron++;
    }
}

/* what a feedback row senses: the feature, and the segment, joint and reference it takes */
HOOK(feature)
{
    tg_feature *ft = (tg_feature *)(base + f->off);
    ft->kind = (tg_feat_kind)pb_enum(b, m, "feature", "angle|angular_velocity|joint_angle|joint_velocity|phi|dphi|const");
    ft->seg = ft->joint = -1;
    ft->ref = 0;
    int seg = ft->kind == FEAT_ANGLE || ft->kind == FEAT_ANGVEL;
    int joint = ft->kind == FEAT_JOINT_ANGLE || ft->kind == FEAT_JOINT_VEL;
    if (seg) ft->seg = pb_ref(b, m, "segment", REF_SEG);
    else if (yt_get(m, "segment")) pb_fail(b, m, "segment", "this feature takes no segment");
    if (joint) ft->joint = pb_ref(b, m, "joint", REF_JOINT);
    else if (yt_get(m, "joint")) pb_fail(b, m, "joint", "this feature takes no joint");
    if (ft->kind == FEAT_ANGLE || ft->kind == FEAT_JOINT_ANGLE || ft->kind == FEAT_PHI)
        pb_num(b, m, "ref", R_ANY, &ft->ref);
    else if (yt_get(m, "ref")) pb_fail(b, m, "ref", "this feature takes no reference (only angle, joint_angle and phi do)");
    ft->rect = (tg_rectify)opt_enum(b, m, "rectify", "no|above|below", RECT_NONE);
    if (!b->failed && ft->kind == FEAT_CONST && ft->rect != RECT_NONE)
        pb_fail(b, m, "rectify", "a constant feature is not rectified");
}

/* joints: {joint name: sign} */
HOOK(muscle_joints)
{
    tg_muscle *mu = (tg_muscle *)base;
    const ynode *js = pb_child(b, m, "joints", YT_MAP, 1);
    pb_push(b, "joints");
    for (size_t k = 0; js && k < js->n && !b->failed; k++) {
        if (!strcmp(js->keys[k], "source")) continue;
        if (mu->njoint >= TG_MAX_MJOINT)
            pb_fail(b, js, js->keys[k], "a muscle crosses at most %d joints", TG_MAX_MJOINT);
        if (b->failed) break;
        mu->joint[mu->njoint] = pb_key_ref(b, js, k, REF_JOINT);
        mu->sign[mu->njoint++] = pb_num_node(b, js->items[k], js->keys[k], R_ANY);
    }
    pb_pop(b);
    if (!b->failed && mu->njoint == 0) pb_fail(b, m, "joints", "a muscle acts on at least one joint");
}

/* neuron: one output, or neurons: [a, b], their product */
HOOK(term_neurons)
{
    tg_term *tm = (tg_term *)base;
    tm->n2 = -1;
    if (yt_get(m, "neuron")) { tm->n1 = pb_ref(b, m, "neuron", REF_NEURON); return; }
    const ynode *ns = pb_child(b, m, "neurons", YT_SEQ, 1);
    if (ns && ns->n != 2) pb_fail(b, ns, "neurons", "a product term names exactly 2 neurons");
    else if (ns) {
        tm->n1 = pb_resolve_ref(b, ns->items[0], "neurons", REF_NEURON);
        tm->n2 = pb_resolve_ref(b, ns->items[1], "neurons", REF_NEURON);
    }
}

/* gain, or gain_per_state: six gains */
HOOK(term_gain)
{
    tg_term *tm = (tg_term *)base;
    tm->per_state = yt_get(m, "gain_per_state") != NULL;
    if (!tm->per_state) { pb_num(b, m, "gain", R_ANY, &tm->gain[0]); return; }
    if (yt_get(m, "gain")) pb_fail(b, m, "gain", "give gain or gain_per_state, not both");
    const ynode *g = pb_child(b, m, "gain_per_state", YT_SEQ, 1);
    if (g && g->n != TG_NSTATE) pb_fail(b, g, "gain_per_state", "expected 6 gains (one per global state), found %zu", g->n);
    for (int q = 0; g && q < TG_NSTATE && !b->failed; q++)
        tm->gain[q] = pb_num_node(b, g->items[q], "gain_per_state", R_ANY);
    pb_reg(b, "gain_per_state", tm->gain, 1, TG_NSTATE, TG_NSTATE);
}

/* Which side of joint j segment seg hangs on: +1 body1, -1 body2, 0 neither (through the
 * hinge and fixed joints other than j). */
static int joint_side(const tg_params *p, int j, int seg)
{
    const tg_joint *jt = &p->joint[j];
    if (seg == jt->body1) return 1;
    if (seg == jt->body2) return -1;
    int seen[TG_MAX_SEG] = { 0 }, stack[TG_MAX_SEG], n = 0;
    stack[n++] = seg;
    seen[seg] = 1;
    while (n > 0) {
        int s = stack[--n];
        for (int k = 0; k < p->njoint; k++) {
            const tg_joint *o = &p->joint[k];
            if (k == j || o->type == TG_TORQUE) continue;
            int other = o->body1 == s ? o->body2 : o->body2 == s ? o->body1 : -1;
            if (other < 0 || seen[other]) continue;
            if (other == jt->body1) return 1;
            if (other == jt->body2) return -1;
            seen[other] = 1;
            stack[n++] = other;
        }
    }
    return 0;
}

/* angle: segment takes the segment, and the side of the joint it is on */
HOOK(imp_segment)
{
    tg_impedance *im = (tg_impedance *)base;
    im->seg = -1;
    im->side = 1;
    if (im->angle != IMP_SEGMENT) {
        if (yt_get(m, "segment")) pb_fail(b, m, "segment", "only angle: segment takes a segment");
        return;
    }
    im->seg = pb_ref(b, m, "segment", REF_SEG);
    if (b->failed || im->joint < 0 || im->seg < 0) return;
    int side = joint_side(b->p, im->joint, im->seg);
    if (!side) pb_fail(b, m, "segment", "segment '%s' is on neither side of joint '%s'", b->p->seg[im->seg].name,
                       b->p->joint[im->joint].name);
    im->side = side;
}

/* phi and dphi: six each, read in turn */
HOOK(per_state)
{
    tg_params *p = b->p;
    const ynode *a = pb_child(b, m, "phi", YT_SEQ, 1), *d = pb_child(b, m, "dphi", YT_SEQ, 1);
    if (a && a->n != TG_NSTATE) pb_fail(b, a, "phi", "expected 6 values (one per global state), found %zu", a->n);
    if (d && d->n != TG_NSTATE) pb_fail(b, d, "dphi", "expected 6 values (one per global state), found %zu", d->n);
    for (int k = 0; k < TG_NSTATE && !b->failed; k++) {
        p->phi_const[k] = pb_num_node(b, a->items[k], "phi", R_ANY);
        p->dphi_const[k] = pb_num_node(b, d->items[k], "dphi", R_ANY);
    }
    pb_reg(b, "phi", p->phi_const, 1, TG_NSTATE, TG_NSTATE);
    pb_reg(b, "dphi", p->dphi_const, 1, TG_NSTATE, TG_NSTATE);
}

/* neurons.rhythmic_input.weights: each neuron's share of the drive, within -1..1 (after the
 * K_LIST field that read them, one number for all or one per neuron) */
HOOK(rin_weights)
{
    const ynode *w = yt_get(m, "weights");
    for (int i = 0; w && i < b->p->nneuron && !b->failed; i++) {
        if (fabs(b->p->rin_weight[i]) <= TG_MAX_RIN_WEIGHT) continue;
        const ynode *at = w->kind == YT_SEQ ? w->items[i] : w;
        char idx[24];
        snprintf(idx, sizeof idx, "%d", i);
        pb_push(b, "weights");
        pb_fail(b, at, w->kind == YT_SEQ ? idx : NULL, "%s is out of range (allowed: %g to %g, the neuron's share "
                "of the amplitude)", at->kind == YT_SCALAR ? at->text : "the value", -TG_MAX_RIN_WEIGHT,
                TG_MAX_RIN_WEIGHT);
        pb_pop(b);
    }
}

HOOK(hold_feet)
{
    for (int k = 0; k < 2 && !b->failed; k++)
        if (b->p->contact[b->p->hold_contact[k]].foot != k)
            pb_fail(b, m, k ? "left" : "right", "the hold acts at a contact point of that foot");
}

/* angles, angular_velocities: {segment name: value}, one for every segment */
HOOK(seg_values)
{
    double *dst = (double *)(base + f->off);
    const ynode *a = pb_child(b, m, f->key, YT_MAP, 1);
    if (!a) return;
    pb_push(b, f->key);
    for (int s = 0; s < b->p->nseg && !b->failed; s++)
        if (!yt_get(a, b->p->seg[s].name)) pb_fail(b, a, b->p->seg[s].name, "missing: every segment needs one");
    for (size_t k = 0; k < a->n && !b->failed; k++) {
        if (!strcmp(a->keys[k], "source")) continue;
        int s = pb_key_ref(b, a, k, REF_SEG);
        if (s >= 0) pb_num(b, a, a->keys[k], R_ANY, &dst[s]);
        if (s >= 0 && f->unit) pb_bound(b, a, a->keys[k], dst[s], f->lo, f->hi, f->unit);
    }
    pb_pop(b);
}

/* one scheduled change: which keys it takes follows its action */
HOOK(change)
{
    tg_params *p = b->p;
    tg_sched *c = (tg_sched *)base;
    static const char *allowed[] = {
        "name at action path group value ramp", "name at action path group factor ramp",
        "name at action segment at_point force duration", "name at action segment mass ramp",
        "name at action value ramp", "name at action value ramp" };
    int act = pb_enum(b, m, "action", "set|scale|force|add_mass|slope|gravity");
    pb_allow(b, m, allowed[act]);
    c->action = act == 0 || act >= 4 ? SCH_SET : act == 1 ? SCH_SCALE : act == 2 ? SCH_FORCE : SCH_ADD_MASS;
    if (yt_get(m, "name")) pb_name(b, m, "name", c->name);
    else snprintf(c->name, TG_NAME, "change%d", (int)(c - p->sched));
    const ynode *at = pb_map(b, m, "at", "time x", 1);
    pb_push(b, "at");
    if (at && yt_get(at, "time") && yt_get(at, "x")) pb_fail(b, at, "time", "give a time or an x, not both");
    else if (at && yt_get(at, "x")) { c->at_x = 1; pb_num(b, at, "x", R_ANY, &c->at); }
    else if (at) pb_num(b, at, "time", R_NONNEG, &c->at);
    pb_pop(b);
    c->ramp = 0;
    if (yt_get(m, "ramp")) pb_num(b, m, "ramp", R_NONNEG, &c->ramp);
    if (act >= 4) snprintf(c->path, sizeof c->path, act == 4 ? "world.slope" : "world.g");
    const ynode *gp = yt_get(m, "group"), *pp = yt_get(m, "path");
    char names[600];
    groups_names(b->groups, names, sizeof names); /* the groups of the groups file (groups.h) */
    if (act <= 1 && !!gp == !!pp) pb_fail(b, m, "path", "give a path or a group (one of: %s)", names);
    else if (act <= 1 && pp) {
        if (pp->kind != YT_SCALAR || strlen(pp->text) >= sizeof c->path) pb_fail(b, pp, "path", "a dotted parameter path");
        else snprintf(c->path, sizeof c->path, "%s", pp->text);
    } else if (act <= 1) {
        int g = gp->kind == YT_SCALAR ? groups_find(b->groups, gp->text) : -1;
        if (g < 0) pb_fail(b, gp, "group", "'%s' is not a group (allowed: %s)", gp->text ? gp->text : "(null)", names);
        else c->group = 1u << g;
    }
    if (c->action == SCH_SET) pb_num(b, m, "value", act == 5 ? R_NONNEG : R_ANY, &c->value);
    if (act == 5) pb_bound(b, m, "value", c->value, 0, TG_MAX_G, "m/s^2");
    if (c->action == SCH_SCALE) pb_num(b, m, "factor", R_NONNEG, &c->value);
    if (c->action == SCH_FORCE || c->action == SCH_ADD_MASS) {
        c->point.seg = pb_ref(b, m, "segment", REF_SEG);
        c->point.frac = c->point.seg >= 0 ? p->seg[c->point.seg].com : 0.5;
    }
    if (c->action == SCH_FORCE) {
        if (yt_get(m, "at_point")) c->point.frac = pb_point_frac(b, m, "at_point", c->point.seg);
        pb_vec2(b, m, "force", c->force, 0, "");
        pb_num(b, m, "duration", R_POS, &c->duration);
    }
    if (c->action == SCH_ADD_MASS) pb_num(b, m, "mass", R_ANY, &c->value);
    const ynode *w = pp ? pp : gp ? gp : yt_get(m, "segment") ? yt_get(m, "segment") : m;
    int i = (int)(c - p->sched);
    if (b->reg && i >= 0 && i < TG_MAX_SCHED) {
        if (w->line > 0) snprintf(b->reg->sched_at[i], sizeof b->reg->sched_at[i], "%.120s:%d", w->file, w->line);
        else snprintf(b->reg->sched_at[i], sizeof b->reg->sched_at[i], "%.120s", w->file ? w->file : "");
    }
}

HOOK(schedule)
{
    tg_params *p = b->p;
    const ynode *s = yt_get(m, "schedule");
    if (!s || yt_is_null(s)) return;
    if (s->kind != YT_SEQ) { pb_fail(b, s, "schedule", "expected a list of changes"); return; }
    pb_push(b, "schedule");
    pb_rows(b, s, f, base);
    /* A body's mass must stay positive (ODE aborts otherwise) through every ramp of every
     * change, in whatever order they fire: its mass plus all removals on it, plus all additions. */
    for (int i = 0; i < p->nsched && !b->failed; i++) {
        const tg_sched *c = &p->sched[i];
        if (c->action != SCH_ADD_MASS || c->point.seg < 0) continue;
        const tg_segment *sg = &p->seg[c->point.seg];
        double lo = sg->mass, hi = sg->mass;
        for (int k = 0; k < p->nsched; k++)
            if (p->sched[k].action == SCH_ADD_MASS && p->sched[k].point.seg == c->point.seg)
                *(p->sched[k].value < 0 ? &lo : &hi) += p->sched[k].value;
        if (lo < TG_MIN_MASS || hi > TG_MAX_MASS) {
            char idx[24];
            snprintf(idx, sizeof idx, "%d", i);
            pb_push(b, idx);
            const ynode *mass = yt_get(s->items[i], "mass");
            pb_fail(b, mass, "mass", "%s on %s (%g kg) would make its mass %g kg in the course of the schedule (allowed: "
                    "a mass stays within %g to %g kg at every scheduled change)", mass->text, sg->name, sg->mass,
                    lo < TG_MIN_MASS ? lo : hi, TG_MIN_MASS, TG_MAX_MASS);
            pb_pop(b);
        }
    }
    pb_pop(b);
}

/* the step loop counts whole steps: at least one, at most TG_MAX_STEPS; a trace row at most
 * every step and at least once in the run */
HOOK(run_steps)
{
    const tg_params *p = b->p;
    double steps = p->duration / p->dt;
    if (!(p->dt > 0)) return;
    if (!(steps >= 1 - 1e-9 && steps <= TG_MAX_STEPS))
        pb_fail(b, yt_get(m, "duration"), "duration", "%g s at numerics.dt = %g s is %.3g steps (allowed: from one step "
                "to %g steps; run.duration / numerics.dt)", p->duration, p->dt, steps, TG_MAX_STEPS);
    else if (!(p->trace_every >= p->dt * (1 - 1e-9) && p->trace_every <= p->duration * (1 + 1e-9)))
        pb_fail(b, yt_get(m, "trace_every"), "trace_every", "%g s is out of range (allowed: from numerics.dt = %g s to "
                "run.duration = %g s)", p->trace_every, p->dt, p->duration);
}

#define P(m) AT(tg_params, m)
static const pb_field MODEL[] = { { "name", K_NAME, P(model_name) }, { 0 } };
static const pb_field GROUND[] = {
    { "model", K_ENUM, P(ground), .opts = "ode_contact|spring" },
    { "k", K_NUM, P(ground_k), .range = R_POS },
    { "b", K_NUM, P(ground_b), .range = R_NONNEG },
    { "mu", K_NUM, P(ground_mu), .range = R_NONNEG },
    { "ramp", K_HOOK, .hook = ground_taga }, { 0 } };
static const pb_field WORLD[] = {
    { "g", K_NUM, P(g), .range = R_NONNEG, .lo = 0, .hi = TG_MAX_G, .unit = "m/s^2" },
    { "slope", K_NUM, P(slope) },
    { "slope", K_HOOK, .hook = world_slope },
    { "gravity", K_ENUM, P(grav_mode), .opts = "world|per_body" },
    { "ground", K_MAP, .opts = "model k b mu ramp vertical", .sub = GROUND }, { 0 } };
static const pb_field CVODE[] = {
    { "rtol", K_NUM, P(cvode_rtol), .range = R_POS },
    { "atol", K_NUM, P(cvode_atol), .range = R_POS },
    { "linear_solver", K_ENUM, P(cvode_diagonal), .opts = "dense|diagonal" }, { 0 } };
static const pb_field FILTER[] = {
    { "mode", K_ENUM, P(filter), .opts = "off|bodies|sensed" },
    { "alpha", K_NUM, P(filter_alpha), .range = R_OPEN_UNIT }, { 0 } };
static const pb_field NUMERICS[] = {
    { "dt", K_NUM, P(dt), .range = R_POS },
    { "dt", K_HOOK, .hook = numerics_dt },
    { "stepper", K_ENUM, P(stepper), .opts = "world_step|quick_step" },
    { "fixed_joints", K_ENUM, P(fixed_joints), .opts = "merge|joint" },
    { "planar", K_ENUM, P(planar), .opts = "ball_projection|hinge_plane2d" },
    { "quickstep_iterations", K_INT, P(quick_iterations), .lo = 1, .hi = 10000 },
    { "cpg_integrator", K_ENUM, P(cpg_integrator), .opts = "euler|cvode" },
    { "cpg_substeps", K_INT, P(cpg_substeps), .lo = 1, .hi = TG_MAX_CPG_SUBSTEPS },
    { "cpg_shadow", K_ENUM, P(cpg_shadow), .opts = "off|cvode" },
    { "cvode", K_MAP, .opts = "rtol atol linear_solver", .sub = CVODE },
    { "v_update", K_ENUM, P(v_update), .opts = "tau_prime|tau" },
    { "angular_velocity_filter", K_MAP, .opts = "mode alpha", .sub = FILTER }, { 0 } };
static const pb_field SEGMENT[] = {
    { "mass", K_NUM, AT(tg_segment, mass), .range = R_POS, .lo = TG_MIN_MASS, .hi = TG_MAX_MASS, .unit = "kg" },
    { "length", K_NUM, AT(tg_segment, length), .range = R_NONNEG, .lo = 0, .hi = TG_MAX_SIZE, .unit = "m" },
    { "radius", K_NUM, AT(tg_segment, radius), .range = R_POS, .lo = TG_MIN_SIZE, .hi = TG_MAX_SIZE, .unit = "m" },
    { "com", K_NUM, AT(tg_segment, com), .range = R_UNIT },
    { "inertia", K_HOOK, .hook = seg_inertia },
    { "fall_contact", K_BOOL, AT(tg_segment, fall_contact) }, { 0 } };
static const pb_field LIMIT[] = {
    { "lower", K_HOOK, .hook = limit_range },
    { "k", K_NUM, AT(tg_joint, limit.k), .range = R_NONNEG },
    { "b", K_NUM, AT(tg_joint, limit.b), .range = R_NONNEG },
    { "damping", K_ENUM, AT(tg_joint, limit.damping_proportional), .opts = "constant|proportional" },
    { "spring", K_ENUM, AT(tg_joint, limit.spring_step), .opts = "linear|step" },
    { "k_upper", K_HOOK, .hook = limit_upper }, { 0 } };
static const pb_field JOINT[] = {
    { "type", K_ENUM, AT(tg_joint, type), .opts = "hinge|fixed|torque" },
    { "body1", K_HOOK, .hook = joint_bodies },
    { "reaction", K_BOOL, AT(tg_joint, reaction) },
    { "viscosity", K_HOOK, .hook = joint_viscosity },
    { "limit", K_MAP, AT(tg_joint, limit.enabled), .flags = F_OPT, .opts = "lower upper k b k_upper b_upper damping spring",
      .sub = LIMIT }, { 0 } };
static const pb_field CONTACT[] = {
    { "segment", K_POINT, PT(tg_contact, at) },
    { "along", K_HOOK, AT(tg_contact, at), .hook = point_offset },
    { "radius", K_NUM, AT(tg_contact, radius), .range = R_POS, .lo = TG_MIN_SIZE, .hi = TG_MAX_SIZE, .unit = "m" },
    { "foot", K_ENUM, AT(tg_contact, foot), .opts = "right|left" }, { 0 } };
static const pb_field FOOT_R[] = { { "segment", K_POINT, PT(tg_params, foot_ref[0]) },
                                   { "along", K_HOOK, P(foot_ref[0]), .hook = point_offset }, { 0 } };
static const pb_field FOOT_L[] = { { "segment", K_POINT, PT(tg_params, foot_ref[1]) },
                                   { "along", K_HOOK, P(foot_ref[1]), .hook = point_offset }, { 0 } };
static const pb_field FEET[] = {
    { "right", K_MAP, .opts = "segment at along across", .sub = FOOT_R }, { "right", K_HOOK, .hook = foot_contact },
    { "left", K_MAP, .opts = "segment at along across", .sub = FOOT_L }, { "left", K_HOOK, .hook = foot_contact }, { 0 } };
static const pb_field NEURON_INITIAL[] = { { "u", K_LIST, P(u_init) }, { "v", K_LIST, P(v_init) }, { 0 } };
static const pb_field WK[] = {
    { "sg1", K_MATRIX, P(wk[0]), .flags = F_OPT }, { "sg2", K_MATRIX, P(wk[1]), .flags = F_OPT },
    { "sg3", K_MATRIX, P(wk[2]), .flags = F_OPT }, { "sg4", K_MATRIX, P(wk[3]), .flags = F_OPT },
    { "sg5", K_MATRIX, P(wk[4]), .flags = F_OPT }, { "sg6", K_MATRIX, P(wk[5]), .flags = F_OPT }, { 0 } };
static const pb_field RHYTHMIC_INPUT[] = {
    { "amplitude", K_NUM, P(rin_amplitude), .lo = 0, .hi = TG_MAX_U0, .unit = "" },
    { "period", K_NUM, P(rin_period), .lo = TG_MIN_RIN_PERIOD, .hi = TG_MAX_RIN_PERIOD, .unit = "s" },
    { "phase", K_NUM, P(rin_phase), .lo = -2 * M_PI, .hi = 2 * M_PI, .unit = "rad" },
    { "weights", K_LIST, P(rin_weight) },
    { "weights", K_HOOK, .hook = rin_weights }, { 0 } };
static const pb_field NEURONS[] = {
    { "names", K_HOOK, .hook = neuron_names },
    { "tau", K_LIST, P(tau), .range = R_POS },
    { "tau_prime", K_LIST, P(tau_prime), .range = R_POS },
    { "beta", K_NUM, P(beta), .range = R_NONNEG },
    { "u0", K_NUM, P(u0), .lo = -TG_MAX_U0, .hi = TG_MAX_U0, .unit = "" },
    { "feedback_scale", K_NUM, P(feedback_scale), .range = R_NONNEG },
    { "w0", K_MATRIX, P(w0) },
    { "wk", K_MAP, .opts = "sg1 sg2 sg3 sg4 sg5 sg6", .sub = WK },
    { "initial", K_MAP, .opts = "u v", .sub = NEURON_INITIAL },
    { "rhythmic_input", K_MAP, P(rin_enabled), .flags = F_OPT, .opts = "amplitude period phase weights",
      .sub = RHYTHMIC_INPUT }, { 0 } };
static const pb_field FEED[] = {
    { "neuron", K_REF, AT(tg_feed, neuron), .range = REF_NEURON },
    { "gain", K_NUM, AT(tg_feed, gain) },
    { "feature", K_HOOK, AT(tg_feed, feat), .hook = feature },
    { "gate", K_GATE, AT(tg_feed, gate) }, { 0 } };
static const pb_field TERM[] = {
    { "neuron", K_HOOK, .hook = term_neurons },
    { "gain", K_HOOK, .hook = term_gain },
    { "gate", K_GATE, AT(tg_term, gate) }, { 0 } };
static const pb_field MUSCLE[] = {
    { "joints", K_HOOK, .hook = muscle_joints },
    { "terms", K_ROWS, ARR(tg_muscle, term, nterm, TG_MAX_TERM, "terms"), .msg = "a term is a mapping",
      .opts = "neuron neurons gain gain_per_state gate", .sub = TERM }, { 0 } };
static const pb_field IMPEDANCE[] = {
    { "joint", K_REF, AT(tg_impedance, joint), .range = REF_JOINT },
    { "k", K_NUM, AT(tg_impedance, k) },
    { "b", K_NUM, AT(tg_impedance, b) },
    { "set", K_NUM, AT(tg_impedance, set) },
    { "angle", K_ENUM, AT(tg_impedance, angle), .opts = "joint|segment" },
    { "segment", K_HOOK, .hook = imp_segment },
    { "damping", K_ENUM, AT(tg_impedance, damping_abs_dev), .opts = "constant|abs_deviation" },
    { "one_sided", K_HOOK, .hook = imp_one_sided },
    { "gate", K_GATE, AT(tg_impedance, gate) }, { 0 } };
static const pb_field PER_STATE[] = { { "phi", K_HOOK, .hook = per_state }, { 0 } };
static const pb_field GLOBAL_ANGLE[] = {
    { "rate", K_ENUM, P(dphi_kind), .opts = "cog_velocity|difference" },
    { "rate_filter_tau", K_NUM, P(dphi_filter_tau), .range = R_NONNEG },
    { "sensed", K_ENUM, P(phi_source), .opts = "measured|per_state" },
    { "per_state_from", K_NUM, P(per_state_from), .range = R_NONNEG },
    { "per_state", K_MAP, .opts = "phi dphi", .sub = PER_STATE }, { 0 } };
static const pb_field GLOBAL_STATES[] = {
    { "definition", K_ENUM, P(states_def), .opts = "eq4.3|eq4.4" },
    { "phi_threshold", K_NUM, P(phi_threshold) }, { 0 } };
static const pb_field FORCE[] = {
    { "segment", K_POINT, .off = offsetof(tg_force, seg), .off2 = offsetof(tg_force, frac) },
    { "force", K_VEC2, AT(tg_force, f), .flags = F_REG },
    { "start", K_NUM, AT(tg_force, start), .range = R_NONNEG },
    { "duration", K_NUM, AT(tg_force, duration), .range = R_NONNEG }, { 0 } };
static const pb_field HOLD_AT[] = {
    { "right", K_REF, P(hold_contact[0]), .range = REF_CONTACT },
    { "left", K_REF, P(hold_contact[1]), .range = REF_CONTACT },
    { "right", K_HOOK, .hook = hold_feet }, { 0 } };
static const pb_field HOLD[] = {
    { "enabled", K_BOOL, P(hold_enabled) },
    { "force", K_VEC2, P(hold_force), .flags = F_REG },
    { "until", K_NUM, P(hold_until), .range = R_NONNEG },
    { "at", K_MAP, .opts = "right left", .sub = HOLD_AT }, { 0 } };
static const pb_field CORRECTIONS[] = {
    { "forces", K_ROWS, ARR(tg_params, force, nforce, TG_MAX_FORCE, "correcting forces"),
      .msg = "a correcting force is a mapping", .opts = "segment at force start duration", .sub = FORCE },
    { "stance_hold", K_MAP, .opts = "enabled force until at", .sub = HOLD }, { 0 } };
static const pb_field ROOT_POINT[] = {
    { "segment", K_POINT, PT(tg_params, root) },
    { "position", K_VEC2, P(root_pos), .hi = TG_MAX_POSITION, .unit = "m" },
    { "velocity", K_VEC2, P(root_vel), .hi = TG_MAX_VELOCITY, .unit = "m/s" }, { 0 } };
static const pb_field INITIAL[] = {
    { "root", K_MAP, .opts = "segment at position velocity", .sub = ROOT_POINT },
    { "angles", K_HOOK, P(angle0), .hook = seg_values },
    { "angular_velocities", K_HOOK, P(angvel0), .hook = seg_values, .lo = -TG_MAX_ANGVEL, .hi = TG_MAX_ANGVEL,
      .unit = "rad/s" }, { 0 } };
static const pb_field FALL[] = {
    { "height_segment", K_REF, P(fall_height_seg), .range = REF_SEG },
    { "height_fraction", K_NUM, P(fall_height_fraction), .range = R_UNIT },
    { "tilt_segment", K_REF, P(fall_tilt_seg), .range = REF_SEG },
    { "tilt_max", K_NUM, P(fall_tilt_max), .range = R_NONNEG }, { 0 } };
static const pb_field EXPLODE[] = {
    { "max_velocity", K_NUM, P(explode_v), .range = R_POS },
    { "max_angular_velocity", K_NUM, P(explode_w), .range = R_POS }, { 0 } };
static const pb_field MEASURE[] = {
    { "settle_time", K_NUM, P(settle_time), .range = R_NONNEG },
    { "debounce", K_NUM, P(debounce), .range = R_NONNEG },
    { "last_cycles", K_INT, P(last_cycles), .lo = 1, .hi = 1000 },
    { "min_speed", K_NUM, P(min_speed), .range = R_NONNEG },
    { "after_settle", K_NUM, P(after_settle), .range = R_NONNEG },
    { "hold_time", K_NUM, P(hold_time), .range = R_POS },
    { "stable_rule", K_ENUM, P(stable_rule), .opts = "hold|horizon" },
    { "horizon", K_NUM, P(horizon), .lo = TG_MIN_HORIZON, .hi = TG_MAX_HORIZON, .unit = "s" }, { 0 } };
static const pb_field LIMIT_CYCLE[] = {
    { "tol", K_NUM, P(lc_tol), .lo = TG_MIN_LC_TOL, .hi = TG_MAX_LC_TOL, .unit = "" },
    { "strides", K_INT, P(lc_strides), .lo = 1, .hi = TG_MAX_LC_STRIDES }, { 0 } };
static const pb_field OUTCOME[] = {
    { "fall", K_MAP, .opts = "height_segment height_fraction tilt_segment tilt_max", .sub = FALL },
    { "explode", K_MAP, .opts = "max_velocity max_angular_velocity", .sub = EXPLODE },
    { "stop_after_fall", K_NUM, P(stop_after_fall), .range = R_NONNEG },
    { "stop_when_converged", K_BOOL, P(stop_when_converged) },
    { "limit_cycle", K_MAP, .opts = "tol strides", .sub = LIMIT_CYCLE },
    { "measure", K_MAP, .opts = "settle_time debounce last_cycles min_speed after_settle hold_time stable_rule horizon",
      .sub = MEASURE }, { 0 } };
static const pb_field CHANGE[] = { { "action", K_HOOK, .hook = change }, { 0 } };
static const pb_field RUN[] = {
    { "duration", K_NUM, P(duration), .range = R_POS },
    { "trace_every", K_NUM, P(trace_every), .range = R_POS },
    { "duration", K_HOOK, .hook = run_steps }, { 0 } };
static const pb_field ROOT[] = {
    { "model", K_MAP, .opts = "name description", .sub = MODEL },
    { "world", K_MAP, .opts = "g slope gravity ground", .sub = WORLD },
    { "numerics", K_MAP, .sub = NUMERICS, .opts = "dt stepper fixed_joints planar quickstep_iterations cpg_integrator "
      "cpg_substeps cpg_shadow cvode v_update angular_velocity_filter" },
    { "segments", K_NAMED, ARR(tg_params, seg, nseg, TG_MAX_SEG, "segments"), .flags = F_COUNT | F_NOGROUND,
      .msg = "not a usable segment name", .opts = "mass length radius com inertia fall_contact", .sub = SEGMENT },
    { "joints", K_NAMED, ARR(tg_params, joint, njoint, TG_MAX_JOINT, "joints"), .msg = "name too long",
      .opts = "type body1 at1 body2 at2 reaction viscosity limit", .sub = JOINT },
    { "contacts", K_NAMED, ARR(tg_params, contact, ncontact, TG_MAX_CONTACT, "contact points"),
      .opts = "segment at along across radius foot", .sub = CONTACT },
    { "feet", K_MAP, .opts = "right left", .sub = FEET },
    { "neurons", K_MAP, .opts = "names tau tau_prime beta u0 w0 wk initial feedback_scale rhythmic_input", .sub = NEURONS },
    { "feedback", K_ROWS, ARR(tg_params, feed, nfeed, TG_MAX_FEED, "feedback rows"),
      .msg = "a feedback row is a mapping", .opts = "neuron gain feature segment joint ref rectify gate", .sub = FEED },
    { "muscles", K_NAMED, ARR(tg_params, muscle, nmuscle, TG_MAX_MUSCLE, "muscles"), .opts = "joints terms",
      .sub = MUSCLE },
    { "impedance", K_ROWS, ARR(tg_params, imp, nimp, TG_MAX_IMP, "impedance rows"),
      .msg = "an impedance row is a mapping", .opts = "joint k b set angle segment damping one_sided gate", .sub = IMPEDANCE },
    { "global_angle", K_MAP, .opts = "rate rate_filter_tau sensed per_state_from per_state", .sub = GLOBAL_ANGLE },
    { "global_states", K_MAP, .opts = "definition phi_threshold", .sub = GLOBAL_STATES },
    { "corrections", K_MAP, .opts = "forces stance_hold", .sub = CORRECTIONS },
    { "initial", K_MAP, .opts = "root angles angular_velocities", .sub = INITIAL },
    { "outcome", K_MAP, .opts = "fall explode stop_after_fall stop_when_converged limit_cycle measure", .sub = OUTCOME },
    { "schedule", K_HOOK, ARR(tg_params, sched, nsched, TG_MAX_SCHED, "scheduled changes"), .hook = schedule,
      .msg = "a scheduled change is a mapping", .sub = CHANGE },
    { "run", K_MAP, .opts = "duration trace_every", .sub = RUN }, { 0 } };

const pb_field *params_table(void) { return ROOT; }

int params_bind(const ynode *root, const tg_groups *groups, tg_params *p, tg_registry *reg, yt_error *err)
{
    memset(p, 0, sizeof *p);
    if (reg) reg->n = 0;
    pb_ctx b = { .err = err, .reg = reg, .groups = groups, .p = p };
    if (root->kind != YT_MAP) {
        pb_fail(&b, root, NULL, "a parameter file is a mapping of blocks");
        return -1;
    }
    pb_allow(&b, root, "model world numerics segments joints contacts feet neurons feedback muscles "
             "impedance global_angle global_states corrections initial outcome run schedule");
    pb_walk(&b, root, ROOT, (char *)p);
    p->plane_root = p->root.seg; /* the segment ODE's plane-2d joint holds */
    return b.failed ? -1 : 0;
}
