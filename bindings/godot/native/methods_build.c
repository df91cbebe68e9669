/* KinematicJointsNative: loading a file, building from nodes, drives and limits. */
#include "method_support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static godot_variant load_text(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "load_text", argc, argv, "ss", "text: String, format: String")) return kjg_variant_from_bool(0);
    size_t length = 0;
    char* text = kjg_utf8_from_variant(argv[0], &length);
    char* format = kjg_utf8_from_variant(argv[1], NULL);
    char message[1024] = "";
    kj_mechanism_id loaded = KJ_NULL_MECHANISM;
    kj_status status = KJ_ERROR_INVALID_ARGUMENT;
    if (!text || !format) {
        snprintf(message, sizeof message, "out of memory");
    } else if (strcmp(format, "json") == 0) {
        status = kj_mechanism_load_json(text, length, &loaded, message, sizeof message);
    } else if (strcmp(format, "mjcf") == 0) {
        status = kj_mechanism_import_mjcf(text, length, NULL, &loaded, message, sizeof message);
    } else if (strcmp(format, "urdf") == 0) {
        status = kj_mechanism_import_urdf(text, length, &loaded, message, sizeof message);
    } else if (strcmp(format, "sdformat") == 0) {
        status = kj_mechanism_import_sdformat(text, length, &loaded, message, sizeof message);
    } else {
        snprintf(message, sizeof message, "unknown format \"%s\" (json, mjcf, urdf or sdformat)", format);
    }
    kjg_free_utf8(text);
    kjg_free_utf8(format);
    if (status != KJ_OK) return kjg_fail(self, kjg_variant_from_bool(0), "%s", message[0] ? message : kj_status_string(status));
    kjg_mechanism_release(self);
    self->id = loaded;
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

/* clear(): no mechanism. */
static godot_variant clear(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "clear", argc, argv, "", "")) return kjg_variant_nil();
    kjg_mechanism_release(self);
    kjg_succeed(self);
    return kjg_variant_nil();
}

/* add_body(name, global_transform, fixed) -> body index, or -1. */
static godot_variant add_body(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "add_body", argc, argv, "stb", "name: String, transform: Transform, fixed: bool"))
        return kjg_variant_from_int(-1);
    godot_transform transform = kjg_api->godot_variant_as_transform(argv[1]);
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    if (!kjg_pose_from_transform(&transform, &def.pose))
        return kjg_fail(self, kjg_variant_from_int(-1), "add_body: the transform is not a rotation and a position");
    if (!kjg_ensure_mechanism(self, "add_body")) return kjg_variant_from_int(-1);
    char* name = kjg_utf8_from_variant(argv[0], NULL);
    def.name = name;
    def.fixed = kjg_api->godot_variant_as_bool(argv[2]);
    int32_t body = -1;
    const kj_status status = kj_mechanism_add_body(self->id, &def, &body);
    kjg_free_utf8(name);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_int(-1), "add_body", status);
    kjg_succeed(self);
    return kjg_variant_from_int(body);
}

static int joint_type_from_name(const char* name, int32_t* out_type) {
    for (int32_t type = 0;; ++type) {
        const char* type_name = NULL;
        if (kj_joint_type_name(type, &type_name) != KJ_OK) return 0;
        if (strcmp(type_name, name) == 0) {
            *out_type = type;
            return 1;
        }
    }
}

/* add_joint(name, type, body_a, body_b, anchor_a, anchor_b, axis_a, axis_b, lead, distance,
   value_at_assembly) -> joint index, or -1. Bodies by index (-1: the world); anchors in metres in each
   body's frame; type as the file formats name it ("revolute", "universal", ...); lead in metres per
   turn; distance in metres; the value the assembled pose stands for in degrees or metres. */
static godot_variant add_joint(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "add_joint", argc, argv, "ssnnvvvvnnn",
                           "name: String, type: String, body_a: int, body_b: int, anchor_a: Vector3, anchor_b: Vector3, axis_a: "
                           "Vector3, axis_b: Vector3, lead: float, distance: float, value_at_assembly: float"))
        return kjg_variant_from_int(-1);
    if (!kjg_has_mechanism(self, "add_joint")) return kjg_variant_from_int(-1);
    char* type_name = kjg_utf8_from_variant(argv[1], NULL);
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    const int known = type_name && joint_type_from_name(type_name, &def.type);
    if (!known) {
        godot_variant out = kjg_fail(self, kjg_variant_from_int(-1), "add_joint: unknown joint type \"%s\"", type_name ? type_name : "");
        kjg_free_utf8(type_name);
        return out;
    }
    kjg_free_utf8(type_name);
    godot_vector3 vectors[4];
    for (int i = 0; i < 4; ++i) vectors[i] = kjg_api->godot_variant_as_vector3(argv[4 + i]);
    def.body_a = kjg_int_argument(argv[2]);
    def.body_b = kjg_int_argument(argv[3]);
    def.anchor_a = kjg_mm_from_vector3(&vectors[0]);
    def.anchor_b = kjg_mm_from_vector3(&vectors[1]);
    def.axis_a = kjg_mm_from_vector3(&vectors[2]); /* a direction: its length does not matter */
    def.axis_b = kjg_mm_from_vector3(&vectors[3]);
    def.lead = kjg_mm_from_m(kjg_api->godot_variant_as_real(argv[8]));
    def.distance = kjg_mm_from_m(kjg_api->godot_variant_as_real(argv[9]));
    kj_joint_type_info info;
    info.struct_size = sizeof info;
    kj_joint_type_get_info(def.type, &info);
    def.value_at_assembly = kjg_library_value(kjg_api->godot_variant_as_real(argv[10]), info.value_unit);
    char* name = kjg_utf8_from_variant(argv[0], NULL);
    def.name = name;
    int32_t joint = -1;
    const kj_status status = kj_mechanism_add_joint(self->id, &def, &joint);
    kjg_free_utf8(name);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_int(-1), "add_joint", status);
    kjg_succeed(self);
    return kjg_variant_from_int(joint);
}

/* set_limits(joint, use_limits, lower, upper): degrees or metres, as the joint's value. */
static godot_variant set_limits(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "set_limits", argc, argv, "nbnn", "joint: int, use_limits: bool, lower: float, upper: float") ||
        !kjg_has_mechanism(self, "set_limits"))
        return kjg_variant_from_bool(0);
    const int32_t joint = kjg_int_argument(argv[0]);
    int32_t unit = KJ_UNIT_DEG;
    if (!kjg_value_unit(self->id, joint, &unit))
        return kjg_fail_status(self, kjg_variant_from_bool(0), "set_limits", KJ_ERROR_INVALID_ARGUMENT);
    const kj_status status = kj_joint_set_limits(self->id, joint, kjg_api->godot_variant_as_bool(argv[1]),
                                                 kjg_library_value(kjg_api->godot_variant_as_real(argv[2]), unit),
                                                 kjg_library_value(kjg_api->godot_variant_as_real(argv[3]), unit));
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_limits", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

/* set_drive(joint, value): degrees or metres. */
static godot_variant set_drive(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "set_drive", argc, argv, "nn", "joint: int, value: float") || !kjg_has_mechanism(self, "set_drive"))
        return kjg_variant_from_bool(0);
    const int32_t joint = kjg_int_argument(argv[0]);
    int32_t unit = KJ_UNIT_DEG;
    if (!kjg_value_unit(self->id, joint, &unit))
        return kjg_fail_status(self, kjg_variant_from_bool(0), "set_drive", KJ_ERROR_INVALID_ARGUMENT);
    const kj_status status = kj_joint_set_drive(self->id, joint, kjg_library_value(kjg_api->godot_variant_as_real(argv[1]), unit));
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_drive", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

/* set_drives(values): one per active joint, in active_joints() order; all or none are set. */
static godot_variant set_drives(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "set_drives", argc, argv, "a", "values: Array of float") || !kjg_has_mechanism(self, "set_drives"))
        return kjg_variant_from_bool(0);
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    double values[kMaxDrives];
    int32_t count = 0;
    kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_drives", status);
    godot_array array = kjg_api->godot_variant_as_array(argv[0]);
    const godot_int given = kjg_api->godot_array_size(&array);
    int ok = given == count;
    for (int32_t i = 0; ok && i < count; ++i) {
        godot_variant v = kjg_api->godot_array_get(&array, i);
        int32_t unit = KJ_UNIT_DEG;
        ok = kjg_is_number(&v) && kjg_value_unit(self->id, joints[i], &unit);
        if (ok) values[i] = kjg_library_value(kjg_api->godot_variant_as_real(&v), unit);
        kjg_api->godot_variant_destroy(&v);
    }
    kjg_api->godot_array_destroy(&array);
    if (!ok) return kjg_fail(self, kjg_variant_from_bool(0), "set_drives: %d numbers wanted, one per active joint", (int)count);
    status = kj_mechanism_set_drive_values(self->id, joints, values, count);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_drives", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

/* assemble() -> {closed, residual_m, group_count, open_group_count}: closes the loops from the poses
   as they are, on the branch the limits allow (an imported URDF or MJCF model's loops are open). */
static godot_variant assemble(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "assemble", argc, argv, "", "") || !kjg_has_mechanism(self, "assemble")) return kjg_empty_dictionary();
    kj_assembly_report report;
    report.struct_size = sizeof report;
    const kj_status status = kj_mechanism_assemble(self->id, &report);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_empty_dictionary(), "assemble", status);
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    kjg_dictionary_set(&d, "closed", kjg_variant_from_bool(report.closed));
    kjg_dictionary_set(&d, "residual_m", kjg_variant_from_real(kjg_m_from_mm(report.residual_mm)));
    kjg_dictionary_set(&d, "group_count", kjg_variant_from_int(report.group_count));
    kjg_dictionary_set(&d, "open_group_count", kjg_variant_from_int(report.open_group_count));
    kjg_succeed(self);
    return kjg_variant_from_dictionary(&d);
}

/* set_tolerance(metres) -> bool: the largest constraint error a solve accepts. */
static godot_variant set_tolerance(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "set_tolerance", argc, argv, "n", "tolerance_m: float") || !kjg_has_mechanism(self, "set_tolerance"))
        return kjg_variant_from_bool(0);
    kj_solver_settings settings;
    kj_solver_settings_init(&settings, sizeof settings);
    kj_status status = kj_mechanism_get_solver_settings(self->id, &settings);
    settings.tolerance_mm = kjg_mm_from_m(kjg_api->godot_variant_as_real(argv[0]));
    if (status == KJ_OK) status = kj_mechanism_set_solver_settings(self->id, &settings);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "set_tolerance", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(1);
}

const kjg_method_entry kjg_build_methods[] = {
    {"load_text", load_text},         {"clear", clear},
    {"add_body", add_body},           {"add_joint", add_joint},
    {"set_limits", set_limits},       {"set_drive", set_drive},
    {"set_drives", set_drives},       {"assemble", assemble},
    {"set_tolerance", set_tolerance}, {NULL, NULL},
};
