/* KinematicJointsNative: solving (one mechanism, or a batch), validation, inverse kinematics and targets. */
#include "method_support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Solving ----------------------------------------------------------------------------------- */

static godot_variant report_dictionary(const kj_solve_report* report) {
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    kjg_dictionary_set(&d, "converged", kjg_variant_from_bool(report->converged));
    kjg_dictionary_set(&d, "termination", kjg_variant_from_utf8(kj_termination_string(report->termination)));
    kjg_dictionary_set(&d, "iterations", kjg_variant_from_int(report->iterations));
    kjg_dictionary_set(&d, "substeps", kjg_variant_from_int(report->substeps));
    kjg_dictionary_set(&d, "residual_m", kjg_variant_from_real(kjg_m_from_mm(report->residual_mm)));
    kjg_dictionary_set(&d, "solve_time_ms", kjg_variant_from_real(report->solve_time_ms));
    kjg_dictionary_set(&d, "reachable", kjg_variant_from_bool(report->reachable));
    kjg_dictionary_set(&d, "target_distance_m", kjg_variant_from_real(kjg_m_from_mm(report->target_distance_mm)));
    kjg_dictionary_set(&d, "constraint_singularity", kjg_variant_from_real(report->constraint_singularity));
    return kjg_variant_from_dictionary(&d);
}

/* A call that fills a solve report, its report as a Dictionary (nil on failure). */
static godot_variant reported(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                              kj_status (*call)(kj_mechanism_id, kj_solve_report*)) {
    if (!kjg_arguments_are(self, method, argc, argv, "", "") || !kjg_has_mechanism(self, method)) return kjg_empty_dictionary();
    kj_solve_report report;
    report.struct_size = sizeof report;
    const kj_status status = call(self->id, &report);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_empty_dictionary(), method, status);
    kjg_succeed(self);
    return report_dictionary(&report);
}

/* solve() -> the report as a Dictionary (nil on failure). */
static godot_variant solve(kjg_mechanism* self, int argc, godot_variant** argv) {
    return reported(self, "solve", argc, argv, kj_mechanism_solve);
}

/* last_report() -> the last solve's report (a batch's too). */
static godot_variant last_report(kjg_mechanism* self, int argc, godot_variant** argv) {
    return reported(self, "last_report", argc, argv, kj_mechanism_get_solve_report);
}

/* solve_batch(mechanisms: Array of KinematicJointsNative, threads) -> Array of bool (converged),
   every mechanism solved in one call of the library (bit-identical for any thread count). */
static godot_variant solve_batch(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "solve_batch", argc, argv, "an", "mechanisms: Array, threads: int")) return kjg_variant_nil();
    godot_array array = kjg_api->godot_variant_as_array(argv[0]);
    const godot_int count = kjg_api->godot_array_size(&array);
    kj_mechanism_id* ids = (kj_mechanism_id*)calloc(count > 0 ? (size_t)count : 1, sizeof *ids);
    kj_solve_report* reports = (kj_solve_report*)calloc(count > 0 ? (size_t)count : 1, sizeof *reports);
    int ok = ids && reports;
    for (godot_int i = 0; ok && i < count; ++i) {
        godot_variant v = kjg_api->godot_array_get(&array, i);
        kjg_mechanism* other =
            kjg_is_type(&v, GODOT_VARIANT_TYPE_OBJECT) ? kjg_mechanism_of_object(kjg_api->godot_variant_as_object(&v)) : NULL;
        kjg_api->godot_variant_destroy(&v);
        ok = other && other->id != KJ_NULL_MECHANISM;
        if (ok) {
            ids[i] = other->id;
            reports[i].struct_size = sizeof reports[i];
        }
    }
    kjg_api->godot_array_destroy(&array);
    godot_variant out = kjg_variant_nil();
    if (!ok) {
        out = kjg_fail(self, out, "solve_batch: every element must be a KinematicJointsNative holding a mechanism");
    } else {
        const kj_status status = kj_solve_batch(ids, (int32_t)count, kjg_int_argument(argv[1]), reports);
        if (status != KJ_OK) {
            out = kjg_fail_status(self, out, "solve_batch", status);
        } else {
            godot_array converged;
            kjg_api->godot_array_new(&converged);
            for (godot_int i = 0; i < count; ++i) {
                kjg_array_append(&converged, kjg_variant_from_bool(reports[i].converged));
            }
            out = kjg_variant_from_array(&converged);
            kjg_succeed(self);
        }
    }
    free(ids);
    free(reports);
    return out;
}

/* validate() -> {mobility, undriven_dof, redundant_constraints, error_count, warning_count, messages}. */
static godot_variant validate(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "validate", argc, argv, "", "") || !kjg_has_mechanism(self, "validate")) return kjg_empty_dictionary();
    kj_validation_report report;
    report.struct_size = sizeof report;
    const kj_status status = kj_mechanism_validate(self->id, &report);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_empty_dictionary(), "validate", status);
    godot_array messages;
    kjg_api->godot_array_new(&messages);
    for (int32_t i = 0; i < report.message_count; ++i) {
        kj_message message;
        message.struct_size = sizeof message;
        if (kj_mechanism_get_message(self->id, i, &message) != KJ_OK) continue;
        kjg_array_append(&messages, kjg_variant_from_utf8(message.text));
    }
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    kjg_dictionary_set(&d, "mobility", kjg_variant_from_int(report.mobility));
    kjg_dictionary_set(&d, "undriven_dof", kjg_variant_from_int(report.undriven_dof));
    kjg_dictionary_set(&d, "redundant_constraints", kjg_variant_from_int(report.redundant_constraints));
    kjg_dictionary_set(&d, "error_count", kjg_variant_from_int(report.error_count));
    kjg_dictionary_set(&d, "warning_count", kjg_variant_from_int(report.warning_count));
    godot_variant messages_variant = kjg_variant_from_array(&messages);
    kjg_dictionary_set(&d, "messages", messages_variant);
    kjg_succeed(self);
    return kjg_variant_from_dictionary(&d);
}

/* ---- Inverse kinematics and targets ------------------------------------------------------------ */

static int point_arguments(kjg_mechanism* self, const char* method, int argc, godot_variant** argv, int32_t* body, kj_vec3* local,
                           kj_vec3* target) {
    if (!kjg_arguments_are(self, method, argc, argv, "nvv", "body: int, local_point: Vector3, world_target: Vector3") ||
        !kjg_has_mechanism(self, method))
        return 0;
    godot_vector3 a = kjg_api->godot_variant_as_vector3(argv[1]);
    godot_vector3 b = kjg_api->godot_variant_as_vector3(argv[2]);
    *body = kjg_int_argument(argv[0]);
    *local = kjg_mm_from_vector3(&a);
    *target = kjg_mm_from_vector3(&b);
    return 1;
}

/* solve_inverse(body, local_point, world_target) -> {values: Array (deg or m per active joint),
   reachable}; the mechanism is left as it was. */
static godot_variant solve_inverse(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "solve_inverse", argc, argv, &body, &local, &target)) return kjg_empty_dictionary();
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    double values[kMaxDrives];
    int32_t count = 0, reachable = 0;
    kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status == KJ_OK) status = kj_mechanism_solve_inverse(self->id, body, local, target, values, kMaxDrives, &reachable);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_empty_dictionary(), "solve_inverse", status);
    godot_array array;
    kjg_api->godot_array_new(&array);
    for (int32_t i = 0; i < count; ++i) {
        int32_t unit = KJ_UNIT_DEG;
        kjg_value_unit(self->id, joints[i], &unit);
        kjg_array_append(&array, kjg_variant_from_real(kjg_godot_value(values[i], unit)));
    }
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    godot_variant values_variant = kjg_variant_from_array(&array);
    kjg_dictionary_set(&d, "values", values_variant);
    kjg_dictionary_set(&d, "reachable", kjg_variant_from_bool(reachable));
    kjg_succeed(self);
    return kjg_variant_from_dictionary(&d);
}

/* drive_to_position(body, local_point, world_target) -> reachable (false also on failure). */
static godot_variant drive_to_position(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0, reachable = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "drive_to_position", argc, argv, &body, &local, &target)) return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_drive_to_position(self->id, body, local, target, &reachable);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "drive_to_position", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(reachable);
}

/* set_target(body, local_point, world_target) -> bool: every solve then follows it. */
static godot_variant set_target(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "set_target", argc, argv, &body, &local, &target)) return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_set_target(self->id, body, local, target);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_target", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

static godot_variant clear_target(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "clear_target", argc, argv, "n", "body: int") || !kjg_has_mechanism(self, "clear_target"))
        return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_clear_target(self->id, kjg_int_argument(argv[0]));
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "clear_target", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

const kjg_method_entry kjg_solve_methods[] = {
    {"solve", solve},           {"last_report", last_report},     {"solve_batch", solve_batch},
    {"validate", validate},     {"solve_inverse", solve_inverse}, {"drive_to_position", drive_to_position},
    {"set_target", set_target}, {"clear_target", clear_target},   {NULL, NULL},
};
