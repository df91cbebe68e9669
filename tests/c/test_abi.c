/* The C ABI from plain C99: struct layout, every reference mechanism, and bad input on every kind of call.
 * Built with -std=c99 -Wall -Wextra -pedantic -Werror, so it also proves kj.h is clean C99. */
#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

#define CHECK_CONTEXT() kj_last_error_message()
#include "check.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define STATIC_ASSERT(cond, name) typedef char static_assert_##name[(cond) ? 1 : -1]

/* Layout is part of the ABI: bindings mirror these numbers (LP64). */
STATIC_ASSERT(sizeof(kj_vec3) == 24, vec3_size);
STATIC_ASSERT(sizeof(kj_quat) == 32, quat_size);
STATIC_ASSERT(sizeof(kj_pose) == 56, pose_size);
STATIC_ASSERT(offsetof(kj_pose, rotation) == 24, pose_rotation);
STATIC_ASSERT(sizeof(void*) != 8 || sizeof(kj_body_def) == 80, body_def_size);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_body_def, pose) == 16, body_def_pose);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_body_def, fixed) == 72, body_def_fixed);
STATIC_ASSERT(sizeof(void*) != 8 || sizeof(kj_joint_def) == 168, joint_def_size); /* 152 in ABI 1 and 2 */
STATIC_ASSERT(sizeof(void*) != 8 || KJ_JOINT_DEF_SIZE_ABI_2 == 152, joint_def_size_abi_2);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_def, lead) == 152, joint_def_lead);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_def, distance) == 160, joint_def_distance);
STATIC_ASSERT(sizeof(void*) != 8 || sizeof(kj_coupling_def) == 56, coupling_def_size);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_coupling_def, coordinate_b) == 52, coupling_def_coordinate_b);
STATIC_ASSERT(sizeof(void*) != 8 || sizeof(kj_coordinate_state) == 64, coordinate_state_size);
STATIC_ASSERT(offsetof(kj_coordinate_state, value) == 24, coordinate_state_value);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_coupling_def, joint_a) == 20, coupling_def_joint_a);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_coupling_def, ratio) == 32, coupling_def_ratio);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_coupling_def, offset) == 40, coupling_def_offset);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_def, type) == 16, joint_def_type);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_def, anchor_a) == 32, joint_def_anchor_a);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_def, lower_limit) == 128, joint_def_lower);
STATIC_ASSERT(sizeof(kj_solver_settings) == 64, settings_size);
STATIC_ASSERT(offsetof(kj_solver_settings, damping) == 16, settings_damping);
STATIC_ASSERT(offsetof(kj_solver_settings, use_dense_backend) == 56, settings_dense);
STATIC_ASSERT(offsetof(kj_solver_settings, linear_backend) == 60, settings_backend);
/* The layouts of ABI 4. kj_solve_report was 96 bytes in ABI 1 (0.1.0) and grew by appended fields
   (the residuals by unit) in ABI 2 and (the constraint singularity) in ABI 4; kj_joint_def grew (lead,
   distance) and kj_coupling_def came in ABI 3; the singularity report, the joint readout and the draw
   structs came in ABI 4, kj_assembly_settings in ABI 5: any size or offset change here moves
   KJ_ABI_VERSION. */
STATIC_ASSERT(KJ_ABI_VERSION == 5, layouts_below_are_abi_5);
STATIC_ASSERT(sizeof(kj_solve_report) == 136, report_size); /* 128 in ABI 2 and 3 */
STATIC_ASSERT(offsetof(kj_solve_report, constraint_singularity) == 128, report_constraint_singularity);
STATIC_ASSERT(offsetof(kj_solve_report, target_distance_mm) == 88, report_target_distance);
STATIC_ASSERT(offsetof(kj_solve_report, structural_position_mm) == 96, report_structural_position);
STATIC_ASSERT(offsetof(kj_solve_report, drive_angle_deg) == 120, report_drive_angle);
STATIC_ASSERT(offsetof(kj_solve_report, residual_mm) == 40, report_residual);
STATIC_ASSERT(sizeof(kj_singularity_report) == 136, singularity_report_size);
STATIC_ASSERT(offsetof(kj_singularity_report, constraint_joints) == 40, singularity_report_joints);
STATIC_ASSERT(offsetof(kj_singularity_report, inverse_drives) == 104, singularity_report_drives);
STATIC_ASSERT(sizeof(kj_joint_readout) == 312, joint_readout_size);
STATIC_ASSERT(offsetof(kj_joint_readout, anchor_a) == 32, joint_readout_anchor);
STATIC_ASSERT(offsetof(kj_joint_readout, residual_mm) == 128, joint_readout_residual);
STATIC_ASSERT(offsetof(kj_joint_readout, to_upper) == 288, joint_readout_to_upper);
STATIC_ASSERT(sizeof(kj_draw_segment) == 64, draw_segment_size);
STATIC_ASSERT(sizeof(kj_draw_point) == 40, draw_point_size);
STATIC_ASSERT(sizeof(kj_draw_label) == 72, draw_label_size);
STATIC_ASSERT(offsetof(kj_draw_label, text) == 40, draw_label_text);
STATIC_ASSERT(sizeof(kj_assembly_report) == 40, assembly_report_size);
STATIC_ASSERT(sizeof(kj_assembly_settings) == 24, assembly_settings_size);
STATIC_ASSERT(offsetof(kj_assembly_settings, max_iterations) == 12, assembly_settings_iterations);
STATIC_ASSERT(offsetof(kj_assembly_settings, work_budget) == 16, assembly_settings_work);
STATIC_ASSERT(offsetof(kj_assembly_report, residual_mm) == 32, assembly_report_residual);
STATIC_ASSERT(sizeof(kj_joint_state) == 72, joint_state_size);
STATIC_ASSERT(offsetof(kj_joint_state, value) == 24, joint_state_value);
STATIC_ASSERT(sizeof(kj_validation_report) == 56, validation_size);
STATIC_ASSERT(sizeof(kj_message) == 280, message_size);
STATIC_ASSERT(offsetof(kj_message, text) == 24, message_text);
STATIC_ASSERT(sizeof(void*) != 8 || sizeof(kj_joint_type_info) == 120, joint_type_info_size);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_type_info, coordinate_names) == 56, joint_type_info_names);
STATIC_ASSERT(sizeof(void*) != 8 || offsetof(kj_joint_type_info, coordinate_units) == 96, joint_type_info_units);
STATIC_ASSERT(sizeof(kj_twist) == 48, twist_size);
STATIC_ASSERT(offsetof(kj_twist, angular) == 24, twist_angular);
STATIC_ASSERT(sizeof(kj_velocity_report) == 32, velocity_report_size);
STATIC_ASSERT(offsetof(kj_velocity_report, residual) == 24, velocity_report_residual);

/* A failed call returns `status`, leaves a message naming the call, and changes nothing. */
#define CHECK_FAILS(call, status)                                                 \
    do {                                                                          \
        kj_status got_ = (call);                                                  \
        CHECK(got_ == (status));                                                  \
        CHECK(strstr(kj_last_error_message(), "kj_") == kj_last_error_message()); \
    } while (0)

static int32_t counts(kj_mechanism_id m) {
    int32_t bodies = -1, joints = -1;
    kj_mechanism_body_count(m, &bodies);
    kj_mechanism_joint_count(m, &joints);
    return bodies * 1000 + joints;
}

static void test_versions(void) {
    CHECK(kj_version_number() == KJ_VERSION_NUMBER);
    CHECK(kj_check_abi(KJ_ABI_VERSION) == KJ_OK);
    CHECK_FAILS(kj_check_abi(KJ_ABI_VERSION + 1), KJ_ERROR_ABI_MISMATCH);
    CHECK(kj_check_abi(1) == KJ_OK); /* ABI 1 (0.1.0) callers: their reports are 96 bytes, served as such */
    CHECK_FAILS(kj_check_abi(KJ_ABI_OLDEST_SERVED - 1), KJ_ERROR_ABI_MISMATCH);
    CHECK(strcmp(kj_status_string(KJ_OK), "ok") == 0);
    CHECK(strlen(kj_status_string(KJ_ERROR_CAPACITY)) > 0);
    CHECK(strcmp(kj_status_string(12345), "unknown status") == 0);
    CHECK(strcmp(kj_termination_string(KJ_TERMINATION_CONVERGED), "converged") == 0);
    CHECK(strcmp(kj_termination_string(KJ_TERMINATION_UNREACHABLE), "unreachable") == 0);
    CHECK(strcmp(kj_termination_string(KJ_TERMINATION_SINGULAR), "singular") == 0);
    CHECK(strcmp(kj_termination_string(KJ_TERMINATION_FAILED), "failed") == 0);
    CHECK(strcmp(kj_termination_string(KJ_TERMINATION_NO_SOLVE), "no solve") == 0);
    CHECK(strcmp(kj_termination_string(-1), "unknown termination") == 0);
}

static void test_reference_mechanisms_build_and_solve(void) {
    kj_mechanism_id m;
    kjref_delta19 delta;
    kjref_fourbar fourbar;
    kjref_slidercrank slider;
    kjref_gripper gripper;
    kjref_scissor scissor;
    kj_solve_report report;
    int32_t which;
    for (which = 0; which < 5; ++which) {
        CHECK(kj_mechanism_create(&m) == KJ_OK);
        switch (which) {
            case 0:
                CHECK(kjref_build_delta19(m, &delta) == KJ_OK);
                break;
            case 1:
                CHECK(kjref_build_fourbar(m, 1, &fourbar) == KJ_OK);
                break;
            case 2:
                CHECK(kjref_build_slidercrank(m, &slider) == KJ_OK);
                break;
            case 3:
                CHECK(kjref_build_gripper(m, &gripper) == KJ_OK);
                break;
            default:
                CHECK(kjref_build_scissor(m, 10, &scissor) == KJ_OK);
                break;
        }
        report.struct_size = sizeof report;
        CHECK(kj_mechanism_solve(m, &report) == KJ_OK);
        CHECK(report.converged == 1);
        CHECK(report.struct_size == sizeof report);
        CHECK(report.structural_position_mm < 1e-9 && report.structural_angle_deg < 1e-9);
        CHECK(report.residual_mm < 1e-9);
        {
            /* Assembling an assembled mechanism keeps it where it is: one start, closed. */
            kj_assembly_report assembly;
            CHECK(kj_mechanism_assemble(m, &assembly) == KJ_OK);
            CHECK(assembly.struct_size == sizeof assembly);
            CHECK(assembly.closed == 1);
            CHECK(assembly.starts == assembly.group_count);
        }
        CHECK(kj_mechanism_destroy(m) == KJ_OK);
    }
}

static void test_bad_input(void) {
    kj_mechanism_id m, stale;
    kjref_fourbar fb;
    kj_body_def body;
    kj_joint_def joint;
    kj_solver_settings settings;
    kj_pose poses[8], pose;
    double values[8], value;
    int32_t index = -1, count = 0, before;
    int32_t joints[2];
    kj_message message;

    CHECK_FAILS(kj_mechanism_create(NULL), KJ_ERROR_NULL_POINTER);
    CHECK(kj_mechanism_create(&m) == KJ_OK);
    CHECK(kjref_build_fourbar(m, 1, &fb) == KJ_OK);
    before = counts(m);

    /* Handles: null, never created, stale. */
    CHECK_FAILS(kj_mechanism_solve(KJ_NULL_MECHANISM, NULL), KJ_ERROR_INVALID_HANDLE);
    CHECK_FAILS(kj_mechanism_solve((kj_mechanism_id)0x0000000700000999ull, NULL), KJ_ERROR_INVALID_HANDLE);
    CHECK(kj_mechanism_create(&stale) == KJ_OK);
    CHECK(kj_mechanism_destroy(stale) == KJ_OK);
    CHECK_FAILS(kj_mechanism_destroy(stale), KJ_ERROR_INVALID_HANDLE);
    CHECK_FAILS(kj_mechanism_body_count(stale, &count), KJ_ERROR_INVALID_HANDLE);

    /* Defs: wrong size at init, never initialised. */
    CHECK_FAILS(kj_body_def_init(&body, sizeof body - 8), KJ_ERROR_STRUCT_SIZE);
    CHECK_FAILS(kj_body_def_init(NULL, sizeof body), KJ_ERROR_NULL_POINTER);
    memset(&body, 0, sizeof body);
    CHECK_FAILS(kj_mechanism_add_body(m, &body, &index), KJ_ERROR_STRUCT_SIZE);
    memset(&joint, 0, sizeof joint);
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_STRUCT_SIZE);
    CHECK_FAILS(kj_mechanism_add_joint(m, NULL, &index), KJ_ERROR_NULL_POINTER);

    /* Bodies: NaN pose, zero quaternion, duplicate name. */
    CHECK(kj_body_def_init(&body, sizeof body) == KJ_OK);
    body.pose.position.x = NAN;
    CHECK_FAILS(kj_mechanism_add_body(m, &body, &index), KJ_ERROR_INVALID_ARGUMENT);
    body.pose.position.x = 0;
    body.pose.rotation.w = 0;
    CHECK_FAILS(kj_mechanism_add_body(m, &body, &index), KJ_ERROR_INVALID_ARGUMENT);
    CHECK(kj_body_def_init(&body, sizeof body) == KJ_OK);
    body.name = "crank";
    CHECK_FAILS(kj_mechanism_add_body(m, &body, &index), KJ_ERROR_DUPLICATE_NAME);

    /* Joints: unknown body, joint to itself, zero axis, NaN anchor, unknown type, bad limits,
       universal without its secondary axis, duplicate name. */
    CHECK(kj_joint_def_init(&joint, sizeof joint) == KJ_OK);
    joint.body_a = fb.crank;
    joint.body_b = 99;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_OUT_OF_RANGE);
    joint.body_b = fb.crank;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.body_b = fb.coupler;
    joint.axis_a.z = 0;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.axis_a.z = 1;
    joint.anchor_b.y = INFINITY;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.anchor_b.y = 0;
    joint.type = 42;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.type = KJ_JOINT_REVOLUTE;
    joint.use_limits = 1;
    joint.lower_limit = 10;
    joint.upper_limit = -10;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.use_limits = 0; /* limits are checked even when not in use */
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.lower_limit = joint.upper_limit = 0;
    joint.type = KJ_JOINT_UNIVERSAL;
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_INVALID_ARGUMENT);
    joint.type = KJ_JOINT_REVOLUTE;
    joint.name = "crank_coupler";
    CHECK_FAILS(kj_mechanism_add_joint(m, &joint, &index), KJ_ERROR_DUPLICATE_NAME);
    CHECK(counts(m) == before);

    /* Names. */
    CHECK_FAILS(kj_mechanism_find_body(m, "nothing", &index), KJ_ERROR_NOT_FOUND);
    CHECK_FAILS(kj_mechanism_find_joint(m, NULL, &index), KJ_ERROR_NULL_POINTER);
    CHECK(kj_mechanism_find_joint(m, "coupler_rocker", &index) == KJ_OK && index == fb.coupler_rocker);
    CHECK(kj_mechanism_find_body(m, "rocker", &index) == KJ_OK && index == fb.rocker);

    /* Drives: NaN, unknown joint, bulk with one bad entry changes none. */
    CHECK_FAILS(kj_joint_set_drive(m, fb.ground_crank, NAN), KJ_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(kj_joint_set_drive(m, 77, 1.0), KJ_ERROR_OUT_OF_RANGE);
    CHECK_FAILS(kj_joint_clear_drive(m, -3), KJ_ERROR_OUT_OF_RANGE);
    joints[0] = fb.ground_crank;
    joints[1] = 77;
    values[0] = 123.0;
    values[1] = 0.0;
    CHECK_FAILS(kj_mechanism_set_drive_values(m, joints, values, 2), KJ_ERROR_OUT_OF_RANGE);
    {
        kj_joint_state state;
        CHECK(kj_joint_get_state(m, fb.ground_crank, &state) == KJ_OK);
        CHECK(fabs(state.drive_request - 60.0) < 1e-12);
    }
    CHECK_FAILS(kj_mechanism_set_drive_values(m, joints, NULL, 2), KJ_ERROR_NULL_POINTER);
    CHECK_FAILS(kj_mechanism_set_drive_values(m, joints, values, -1), KJ_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(kj_joint_set_limits(m, fb.rocker_ground, 1, NAN, 3.0), KJ_ERROR_INVALID_ARGUMENT);

    /* Settings. */
    memset(&settings, 0, sizeof settings);
    CHECK_FAILS(kj_mechanism_set_solver_settings(m, &settings), KJ_ERROR_STRUCT_SIZE);
    CHECK(kj_solver_settings_init(&settings, sizeof settings) == KJ_OK);
    settings.tolerance_mm = -1;
    CHECK_FAILS(kj_mechanism_set_solver_settings(m, &settings), KJ_ERROR_INVALID_ARGUMENT);
    settings.tolerance_mm = 1e-10;
    settings.max_iterations = 0;
    CHECK_FAILS(kj_mechanism_set_solver_settings(m, &settings), KJ_ERROR_INVALID_ARGUMENT);
    CHECK(kj_mechanism_get_solver_settings(m, &settings) == KJ_OK && settings.max_iterations == 50);

    /* Reads: capacity, NULL arrays for the count, wrong indices. */
    CHECK_FAILS(kj_mechanism_get_body_poses(m, poses, 2, &count), KJ_ERROR_CAPACITY);
    CHECK(count == 4);
    CHECK(kj_mechanism_get_body_poses(m, NULL, 0, &count) == KJ_OK && count == 4);
    CHECK_FAILS(kj_mechanism_get_body_poses(m, NULL, 0, NULL), KJ_ERROR_NULL_POINTER);
    CHECK(kj_mechanism_get_body_poses(m, poses, 8, &count) == KJ_OK);
    CHECK_FAILS(kj_mechanism_get_joint_values(m, values, 3, &count), KJ_ERROR_CAPACITY);
    CHECK_FAILS(kj_body_get_pose(m, 4, &pose), KJ_ERROR_OUT_OF_RANGE);
    CHECK_FAILS(kj_body_get_pose(m, 0, NULL), KJ_ERROR_NULL_POINTER);
    CHECK_FAILS(kj_joint_get_value(m, -1, &value), KJ_ERROR_OUT_OF_RANGE);
    CHECK_FAILS(kj_joint_get_coordinates(m, 0, values, 0, &count), KJ_ERROR_CAPACITY);
    pose = poses[fb.coupler];
    pose.rotation.x = NAN;
    CHECK_FAILS(kj_body_set_pose(m, fb.coupler, &pose), KJ_ERROR_INVALID_ARGUMENT);
    CHECK_FAILS(kj_mechanism_get_message(m, 0, &message), KJ_ERROR_OUT_OF_RANGE);

    /* Still usable after all of it. */
    CHECK(counts(m) == before);
    CHECK(kj_joint_set_drive(m, fb.ground_crank, 75.0) == KJ_OK);
    {
        kj_solve_report report;
        CHECK(kj_mechanism_solve(m, &report) == KJ_OK && report.converged == 1);
        CHECK(kj_joint_get_value(m, fb.ground_crank, &value) == KJ_OK && fabs(value - 75.0) < 1e-9);
    }
    CHECK(kj_mechanism_destroy(m) == KJ_OK);
}

static void test_drive_on_spherical_is_refused(void) {
    kj_mechanism_id m;
    kj_body_def body;
    kj_joint_def joint;
    int32_t b = -1, j = -1;
    CHECK(kj_mechanism_create(&m) == KJ_OK);
    CHECK(kj_body_def_init(&body, sizeof body) == KJ_OK);
    CHECK(kj_mechanism_add_body(m, &body, &b) == KJ_OK);
    CHECK(kj_joint_def_init(&joint, sizeof joint) == KJ_OK);
    joint.type = KJ_JOINT_SPHERICAL;
    joint.body_b = b;
    CHECK(kj_mechanism_add_joint(m, &joint, &j) == KJ_OK);
    CHECK_FAILS(kj_joint_set_drive(m, j, 1.0), KJ_ERROR_INVALID_STATE);
    CHECK_FAILS(kj_joint_set_limits(m, j, 1, -1.0, 1.0), KJ_ERROR_INVALID_STATE);
    CHECK(kj_mechanism_destroy(m) == KJ_OK);
}

/* Ids stay valid and stale ones stay refused across many slots and reuse (thousands, past one
 * storage block of the registry). */
static void test_many_mechanisms_and_slot_reuse(void) {
    enum { COUNT = 3000 };
    static kj_mechanism_id ids[COUNT], again[COUNT];
    int i, ok = 1, stale_refused = 1, distinct = 1;
    int32_t count;
    for (i = 0; i < COUNT; ++i) ok &= kj_mechanism_create(&ids[i]) == KJ_OK;
    for (i = 0; i < COUNT; i += 2) ok &= kj_mechanism_destroy(ids[i]) == KJ_OK;
    for (i = 0; i < COUNT; ++i) ok &= kj_mechanism_create(&again[i]) == KJ_OK;
    for (i = 0; i < COUNT; i += 2) stale_refused &= kj_mechanism_body_count(ids[i], &count) == KJ_ERROR_INVALID_HANDLE;
    for (i = 1; i < COUNT; i += 2) ok &= kj_mechanism_body_count(ids[i], &count) == KJ_OK && count == 0;
    for (i = 0; i < COUNT; ++i) {
        distinct &= again[i] != ids[i];
        ok &= kj_mechanism_body_count(again[i], &count) == KJ_OK;
    }
    CHECK(ok);
    CHECK(stale_refused);
    CHECK(distinct);
    for (i = 1; i < COUNT; i += 2) kj_mechanism_destroy(ids[i]);
    for (i = 0; i < COUNT; ++i) kj_mechanism_destroy(again[i]);
}

int main(void) {
    test_versions();
    test_many_mechanisms_and_slot_reuse();
    test_reference_mechanisms_build_and_solve();
    test_bad_input();
    test_drive_on_spherical_is_refused();
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
