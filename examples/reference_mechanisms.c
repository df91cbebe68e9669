#include "reference_mechanisms.h"

#include <math.h>
#include <stdio.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

static kj_vec3 v3(double x, double y, double z) {
    kj_vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
static kj_vec3 add(kj_vec3 a, kj_vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static kj_vec3 sub(kj_vec3 a, kj_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static kj_vec3 scale(kj_vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static kj_vec3 cross(kj_vec3 a, kj_vec3 b) { return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static kj_vec3 normalize(kj_vec3 a) { return scale(a, 1.0 / sqrt(a.x * a.x + a.y * a.y + a.z * a.z)); }

#define TRY(call)                             \
    do {                                      \
        kj_status status_ = (call);           \
        if (status_ != KJ_OK) return status_; \
    } while (0)

/* A body at `origin` with the identity orientation. */
static kj_status body(kj_mechanism_id m, const char* name, kj_vec3 origin, int32_t fixed, int32_t* out) {
    kj_body_def def;
    TRY(kj_body_def_init(&def, sizeof def));
    def.name = name;
    def.pose.position = origin;
    def.fixed = fixed;
    return kj_mechanism_add_body(m, &def, out);
}

typedef struct joint_args {
    const char* name;
    int32_t type, a, b;
    kj_vec3 anchor_a, anchor_b, axis_a, axis_b;
    double value_at_assembly;
    int32_t use_limits;
    double lower, upper;
} joint_args;

static kj_status joint(kj_mechanism_id m, const joint_args* j, int32_t* out) {
    kj_joint_def def;
    TRY(kj_joint_def_init(&def, sizeof def));
    def.name = j->name;
    def.type = j->type;
    def.body_a = j->a;
    def.body_b = j->b;
    def.anchor_a = j->anchor_a;
    def.anchor_b = j->anchor_b;
    def.axis_a = j->axis_a;
    def.axis_b = j->axis_b;
    def.value_at_assembly = j->value_at_assembly;
    def.use_limits = j->use_limits;
    def.lower_limit = j->lower;
    def.upper_limit = j->upper;
    return kj_mechanism_add_joint(m, &def, out);
}

/* A revolute or prismatic joint whose anchors are given as one world point at the assembled pose. */
static kj_status joint_at(kj_mechanism_id m, const char* name, int32_t type, int32_t a, kj_vec3 origin_a, int32_t b, kj_vec3 origin_b,
                          kj_vec3 world_anchor, kj_vec3 axis, double value_at_assembly, int32_t* out) {
    joint_args j = {0};
    j.name = name;
    j.type = type;
    j.a = a;
    j.b = b;
    j.anchor_a = sub(world_anchor, origin_a);
    j.anchor_b = sub(world_anchor, origin_b);
    j.axis_a = axis;
    j.value_at_assembly = value_at_assembly;
    return joint(m, &j, out);
}

kj_status kjref_build_delta19(kj_mechanism_id m, kjref_delta19* out) {
    const double Rb = KJREF_DELTA_BASE_RADIUS, La = KJREF_DELTA_ARM_LENGTH, alpha = KJREF_DELTA_ARM_ANGLE_DEG * DEG;
    const double Lr = KJREF_DELTA_ROD_LENGTH, h = KJREF_DELTA_HALF_ROD_SPACING, rp = KJREF_DELTA_PLATFORM_RADIUS;
    const kj_vec3 zero = v3(0, 0, 0), z = v3(0, 0, 1);
    /* |E_i - P_i| = Lr with E_i - P_i = (Rb + La cos(alpha) - rp) u_i + (-La sin(alpha) - zp) z. */
    const double radial = Rb + La * cos(alpha) - rp;
    const double zp = -La * sin(alpha) - sqrt(Lr * Lr - radial * radial);
    const kj_vec3 C = v3(0, 0, zp);
    char name[32];
    int i, s;
    out->platform_z = zp;

    TRY(body(m, "base", zero, 1, &out->base));
    TRY(body(m, "platform", C, 0, &out->platform));
    TRY(body(m, "tele_outer", zero, 0, &out->tele_outer));
    TRY(body(m, "tele_inner", C, 0, &out->tele_inner));
    TRY(body(m, "tcp", C, 0, &out->tcp));
    for (i = 0; i < 3; ++i) {
        const double phi = 2.0 * M_PI * i / 3.0;
        const kj_vec3 u = v3(cos(phi), sin(phi), 0), t = v3(-sin(phi), cos(phi), 0);
        const kj_vec3 M = scale(u, Rb);
        const kj_vec3 E = add(M, add(scale(u, La * cos(alpha)), scale(z, -La * sin(alpha))));
        const kj_vec3 P = add(C, scale(u, rp));
        joint_args j = {0};
        snprintf(name, sizeof name, "arm_%d", i);
        TRY(body(m, name, M, 0, &out->arm[i]));
        snprintf(name, sizeof name, "motor_%d", i);
        j.name = name;
        j.type = KJ_JOINT_REVOLUTE;
        j.a = out->base;
        j.b = out->arm[i];
        j.anchor_a = M;
        j.anchor_b = zero;
        j.axis_a = t;
        j.use_limits = 1;
        j.lower = -45.0;
        j.upper = 75.0;
        TRY(joint(m, &j, &out->motor[i]));
        for (s = 0; s < 2; ++s) {
            const double side = s == 0 ? 1.0 : -1.0;
            const char tag = s == 0 ? 'a' : 'b';
            const kj_vec3 top = add(E, scale(t, side * h));
            const kj_vec3 bottom = add(P, scale(t, side * h));
            joint_args u_joint = {0}, s_joint = {0};
            snprintf(name, sizeof name, "rod_%d_%c", i, tag);
            TRY(body(m, name, top, 0, &out->rod[i][s]));
            snprintf(name, sizeof name, "upper_%d_%c", i, tag);
            u_joint.name = name;
            u_joint.type = KJ_JOINT_UNIVERSAL;
            u_joint.a = out->arm[i];
            u_joint.b = out->rod[i][s];
            u_joint.anchor_a = sub(top, M);
            u_joint.anchor_b = zero;
            u_joint.axis_a = t;
            u_joint.axis_b = normalize(cross(t, sub(P, E)));
            TRY(joint(m, &u_joint, &out->upper[i][s]));
            snprintf(name, sizeof name, "lower_%d_%c", i, tag);
            s_joint.name = name;
            s_joint.type = KJ_JOINT_SPHERICAL;
            s_joint.a = out->rod[i][s];
            s_joint.b = out->platform;
            s_joint.anchor_a = sub(bottom, top);
            s_joint.anchor_b = sub(bottom, C);
            TRY(joint(m, &s_joint, &out->lower[i][s]));
        }
    }
    {
        joint_args top = {0}, bottom = {0};
        top.name = "tele_top";
        top.type = KJ_JOINT_UNIVERSAL;
        top.a = out->base;
        top.b = out->tele_outer;
        top.axis_a = v3(1, 0, 0);
        top.axis_b = v3(0, 1, 0);
        TRY(joint(m, &top, &out->tele_top));
        /* A's anchor at tele_outer's origin (the base centre), B's at tele_inner's (the platform centre). */
        TRY(joint_at(m, "tele_slide", KJ_JOINT_PRISMATIC, out->tele_outer, zero, out->tele_inner, zero, zero, v3(0, 0, -1), 0.0,
                     &out->tele_slide));
        bottom.name = "tele_bottom";
        bottom.type = KJ_JOINT_SPHERICAL;
        bottom.a = out->tele_inner;
        bottom.b = out->platform;
        TRY(joint(m, &bottom, &out->tele_bottom));
        TRY(joint_at(m, "tcp_rot", KJ_JOINT_REVOLUTE, out->platform, C, out->tcp, C, C, z, 0.0, &out->tcp_rot));
    }
    TRY(kj_joint_set_limits(m, out->tele_slide, 1, -400.0, 400.0));
    for (i = 0; i < 3; ++i) TRY(kj_joint_set_drive(m, out->motor[i], 0.0));
    return kj_joint_set_drive(m, out->tcp_rot, 0.0);
}

void kjref_delta19_forward_step(int32_t k, double phase, double motors_deg[3], double* tcp_deg) {
    int i;
    for (i = 0; i < 3; ++i) motors_deg[i] = 20.0 * sin(2.0 * M_PI * k / 200.0 + 2.0 * M_PI * i / 3.0 + phase);
    *tcp_deg = 90.0 * sin(2.0 * M_PI * k / 400.0 + phase);
}

kj_status kjref_delta19_drive_step(kj_mechanism_id m, const kjref_delta19* d, int32_t k, double phase, double motors_deg[3]) {
    double q[3], tcp;
    int i;
    kj_status s = KJ_OK;
    kjref_delta19_forward_step(k, phase, q, &tcp);
    for (i = 0; i < 3 && s == KJ_OK; ++i) s = kj_joint_set_drive(m, d->motor[i], q[i]);
    if (s == KJ_OK) s = kj_joint_set_drive(m, d->tcp_rot, tcp);
    for (i = 0; i < 3 && motors_deg != NULL; ++i) motors_deg[i] = q[i];
    return s;
}

kj_status kjref_build_fourbar(kj_mechanism_id m, int32_t open_branch, kjref_fourbar* out) {
    const double d = KJREF_FOURBAR_GROUND, a = KJREF_FOURBAR_CRANK, b = KJREF_FOURBAR_COUPLER, c = KJREF_FOURBAR_ROCKER;
    const kj_vec3 zero = v3(0, 0, 0), z = v3(0, 0, 1), O4 = v3(d, 0, 0);
    const kj_vec3 A = v3(a * cos(60.0 * DEG), a * sin(60.0 * DEG), 0);
    /* B: |B - A| = b, |B - O4| = c; the two circle intersections, on either side of the line A-O4. */
    const kj_vec3 AO = sub(O4, A);
    const double dist = sqrt(AO.x * AO.x + AO.y * AO.y);
    const double along = (b * b - c * c + dist * dist) / (2.0 * dist);
    const double across = sqrt(b * b - along * along);
    const kj_vec3 ex = scale(AO, 1.0 / dist), ey = v3(-ex.y, ex.x, 0);
    const kj_vec3 B = add(A, add(scale(ex, along), scale(ey, open_branch ? across : -across)));
    const double rocker_deg = atan2(B.y, B.x - d) / DEG;
    out->rocker_angle_deg = rocker_deg;

    TRY(body(m, "frame", zero, 1, &out->frame));
    TRY(body(m, "crank", zero, 0, &out->crank));
    TRY(body(m, "coupler", A, 0, &out->coupler));
    TRY(body(m, "rocker", O4, 0, &out->rocker));
    TRY(joint_at(m, "ground_crank", KJ_JOINT_REVOLUTE, out->frame, zero, out->crank, zero, zero, z, 60.0, &out->ground_crank));
    TRY(joint_at(m, "crank_coupler", KJ_JOINT_REVOLUTE, out->crank, zero, out->coupler, A, A, z, 0.0, &out->crank_coupler));
    TRY(joint_at(m, "coupler_rocker", KJ_JOINT_REVOLUTE, out->coupler, A, out->rocker, O4, B, z, 0.0, &out->coupler_rocker));
    TRY(joint_at(m, "rocker_ground", KJ_JOINT_REVOLUTE, out->frame, zero, out->rocker, O4, O4, z, rocker_deg, &out->rocker_ground));
    return kj_joint_set_drive(m, out->ground_crank, 60.0);
}

kj_status kjref_build_slidercrank(kj_mechanism_id m, kjref_slidercrank* out) {
    const double r = KJREF_SLIDER_CRANK, l = KJREF_SLIDER_ROD;
    const kj_vec3 zero = v3(0, 0, 0), z = v3(0, 0, 1);
    const kj_vec3 tip = v3(0, r, 0), pin = v3(sqrt(l * l - r * r), 0, 0);
    TRY(body(m, "frame", zero, 1, &out->frame));
    TRY(body(m, "crank", zero, 0, &out->crank));
    TRY(body(m, "rod", tip, 0, &out->rod));
    TRY(body(m, "slider", pin, 0, &out->slider));
    TRY(joint_at(m, "ground_crank", KJ_JOINT_REVOLUTE, out->frame, zero, out->crank, zero, zero, z, 90.0, &out->ground_crank));
    TRY(joint_at(m, "crank_rod", KJ_JOINT_REVOLUTE, out->crank, zero, out->rod, tip, tip, z, 0.0, &out->crank_rod));
    TRY(joint_at(m, "rod_slider", KJ_JOINT_REVOLUTE, out->rod, tip, out->slider, pin, pin, z, 0.0, &out->rod_slider));
    TRY(joint_at(m, "slider_track", KJ_JOINT_PRISMATIC, out->frame, pin, out->slider, pin, pin, v3(1, 0, 0), pin.x, &out->slider_track));
    return kj_joint_set_drive(m, out->ground_crank, 90.0);
}

kj_status kjref_build_gripper(kj_mechanism_id m, kjref_gripper* out) {
    const kj_vec3 zero = v3(0, 0, 0), y = v3(0, 1, 0), x = v3(1, 0, 0), z = v3(0, 0, 1);
    const kj_vec3 top = v3(0, 0, 30), left = v3(-40, 0, 0), right = v3(40, 0, 0);
    TRY(body(m, "base", zero, 1, &out->base));
    TRY(body(m, "plunger", top, 0, &out->plunger));
    TRY(body(m, "link_left", top, 0, &out->link_left));
    TRY(body(m, "link_right", top, 0, &out->link_right));
    TRY(body(m, "jaw_left", left, 0, &out->jaw_left));
    TRY(body(m, "jaw_right", right, 0, &out->jaw_right));
    TRY(joint_at(m, "plunger_slide", KJ_JOINT_PRISMATIC, out->base, top, out->plunger, top, top, z, 30.0, &out->plunger_slide));
    TRY(joint_at(m, "plunger_left", KJ_JOINT_REVOLUTE, out->plunger, top, out->link_left, top, top, y, 0.0, NULL));
    TRY(joint_at(m, "plunger_right", KJ_JOINT_REVOLUTE, out->plunger, top, out->link_right, top, top, y, 0.0, NULL));
    TRY(joint_at(m, "link_jaw_left", KJ_JOINT_REVOLUTE, out->link_left, top, out->jaw_left, left, left, y, 0.0, NULL));
    TRY(joint_at(m, "link_jaw_right", KJ_JOINT_REVOLUTE, out->link_right, top, out->jaw_right, right, right, y, 0.0, NULL));
    TRY(joint_at(m, "jaw_left_slide", KJ_JOINT_PRISMATIC, out->base, left, out->jaw_left, left, left, x, -40.0, &out->jaw_left_slide));
    TRY(joint_at(m, "jaw_right_slide", KJ_JOINT_PRISMATIC, out->base, right, out->jaw_right, right, right, x, 40.0, &out->jaw_right_slide));
    return kj_joint_set_drive(m, out->plunger_slide, 30.0);
}

kj_status kjref_build_scissor(kj_mechanism_id m, int32_t stages, kjref_scissor* out) {
    const double L = KJREF_SCISSOR_BAR, theta = KJREF_SCISSOR_ANGLE_DEG * DEG;
    const double s = L * cos(theta), h = L * sin(theta), H = stages * h;
    const kj_vec3 zero = v3(0, 0, 0), y = v3(0, 1, 0), x = v3(1, 0, 0);
    int32_t prev_a = -1, prev_b = -1, bar_a = -1, bar_b = -1;
    char name[48];
    int k;
    joint_args j = {0};
    if (stages < 1) return KJ_ERROR_INVALID_ARGUMENT;
    out->stages = stages;
    TRY(body(m, "frame", zero, 1, &out->frame));
    TRY(body(m, "bottom_slider", v3(s, 0, 0), 0, &out->bottom_slider));
    TRY(body(m, "platform", v3(0, 0, H), 0, &out->platform));
    TRY(body(m, "top_slider", v3(s, 0, H), 0, &out->top_slider));
    j.type = KJ_JOINT_REVOLUTE;
    j.axis_a = y;
    for (k = 0; k < stages; ++k) {
        const kj_vec3 centre = v3(s / 2, 0, k * h + h / 2);
        snprintf(name, sizeof name, "bar_%d_a", k);
        TRY(body(m, name, centre, 0, &bar_a));
        snprintf(name, sizeof name, "bar_%d_b", k);
        TRY(body(m, name, centre, 0, &bar_b));
        snprintf(name, sizeof name, "cross_%d", k);
        j.name = name;
        j.a = bar_a;
        j.b = bar_b;
        j.anchor_a = zero;
        j.anchor_b = zero;
        TRY(joint(m, &j, NULL));
        if (k > 0) {
            /* previous a's top-right end meets this b's bottom-right end; previous b's top-left meets this a's bottom-left. */
            snprintf(name, sizeof name, "link_%d_right", k);
            j.name = name;
            j.a = prev_a;
            j.b = bar_b;
            j.anchor_a = v3(s / 2, 0, h / 2);
            j.anchor_b = v3(s / 2, 0, -h / 2);
            TRY(joint(m, &j, NULL));
            snprintf(name, sizeof name, "link_%d_left", k);
            j.name = name;
            j.a = prev_b;
            j.b = bar_a;
            j.anchor_a = v3(-s / 2, 0, h / 2);
            j.anchor_b = v3(-s / 2, 0, -h / 2);
            TRY(joint(m, &j, NULL));
        } else {
            j.name = "bottom_pin";
            j.a = out->frame;
            j.b = bar_a;
            j.anchor_a = zero;
            j.anchor_b = v3(-s / 2, 0, -h / 2);
            TRY(joint(m, &j, NULL));
            j.name = "bottom_slider_pin";
            j.a = out->bottom_slider;
            j.b = bar_b;
            j.anchor_a = zero;
            j.anchor_b = v3(s / 2, 0, -h / 2);
            TRY(joint(m, &j, NULL));
        }
        prev_a = bar_a;
        prev_b = bar_b;
    }
    j.name = "top_pin";
    j.a = out->platform;
    j.b = bar_b;
    j.anchor_a = zero;
    j.anchor_b = v3(-s / 2, 0, h / 2);
    TRY(joint(m, &j, NULL));
    j.name = "top_slider_pin";
    j.a = out->top_slider;
    j.b = bar_a;
    j.anchor_a = zero;
    j.anchor_b = v3(s / 2, 0, h / 2);
    TRY(joint(m, &j, NULL));
    TRY(joint_at(m, "bottom_slide", KJ_JOINT_PRISMATIC, out->frame, zero, out->bottom_slider, v3(s, 0, 0), zero, x, s, &out->span_drive));
    TRY(joint_at(m, "top_slide", KJ_JOINT_PRISMATIC, out->platform, v3(0, 0, H), out->top_slider, v3(s, 0, H), v3(0, 0, H), x, 0.0, NULL));
    return kj_joint_set_drive(m, out->span_drive, s);
}
