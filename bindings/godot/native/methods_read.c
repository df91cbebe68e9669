/* KinematicJointsNative: reading back bodies, joints, debug-draw lines and the JSON text. */
#include "method_support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Reading back ------------------------------------------------------------------------------ */

static godot_variant counts(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                            kj_status (*count)(kj_mechanism_id, int32_t*)) {
    if (!kjg_arguments_are(self, method, argc, argv, "", "") || !kjg_has_mechanism(self, method)) return kjg_variant_from_int(0);
    int32_t n = 0;
    const kj_status status = count(self->id, &n);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_int(0), method, status);
    kjg_succeed(self);
    return kjg_variant_from_int(n);
}

static godot_variant body_count(kjg_mechanism* self, int argc, godot_variant** argv) {
    return counts(self, "body_count", argc, argv, kj_mechanism_body_count);
}

static godot_variant joint_count(kjg_mechanism* self, int argc, godot_variant** argv) {
    return counts(self, "joint_count", argc, argv, kj_mechanism_joint_count);
}

static godot_variant named(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                           kj_status (*get)(kj_mechanism_id, int32_t, char*, size_t, size_t*)) {
    if (!kjg_arguments_are(self, method, argc, argv, "n", "index: int") || !kjg_has_mechanism(self, method))
        return kjg_variant_from_utf8("");
    char name[512];
    size_t needed = 0;
    const kj_status status = get(self->id, kjg_int_argument(argv[0]), name, sizeof name, &needed);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_utf8(""), method, status);
    kjg_succeed(self);
    return kjg_variant_from_utf8(name);
}

static godot_variant body_name(kjg_mechanism* self, int argc, godot_variant** argv) {
    return named(self, "body_name", argc, argv, kj_body_get_name);
}

static godot_variant joint_name(kjg_mechanism* self, int argc, godot_variant** argv) {
    return named(self, "joint_name", argc, argv, kj_joint_get_name);
}

/* body_is_fixed(body) -> bool. */
static godot_variant body_is_fixed(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "body_is_fixed", argc, argv, "n", "body: int") || !kjg_has_mechanism(self, "body_is_fixed"))
        return kjg_variant_from_bool(0);
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    const kj_status status = kj_mechanism_get_body_def(self->id, kjg_int_argument(argv[0]), &def);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "body_is_fixed", status);
    kjg_succeed(self);
    return kjg_variant_from_bool(def.fixed);
}

/* body_transform(body) -> its pose as a Transform in metres (identity on failure). */
static godot_variant body_transform(kjg_mechanism* self, int argc, godot_variant** argv) {
    kj_pose pose = {{0, 0, 0}, {0, 0, 0, 1}};
    if (kjg_arguments_are(self, "body_transform", argc, argv, "n", "body: int") && kjg_has_mechanism(self, "body_transform")) {
        const kj_status status = kj_body_get_pose(self->id, kjg_int_argument(argv[0]), &pose);
        if (status != KJ_OK)
            kjg_fail_status(self, kjg_variant_nil(), "body_transform", status);
        else
            kjg_succeed(self);
    }
    return kjg_variant_from_pose(&pose);
}

/* body_transforms() -> an Array of every body's Transform (metres), by body index: one call a frame
   instead of one per body. Empty on failure. */
static godot_variant body_transforms(kjg_mechanism* self, int argc, godot_variant** argv) {
    godot_array array;
    kjg_api->godot_array_new(&array);
    int32_t count = 0;
    kj_pose* poses = NULL;
    if (kjg_arguments_are(self, "body_transforms", argc, argv, "", "") && kjg_has_mechanism(self, "body_transforms")) {
        kj_status status = kj_mechanism_body_count(self->id, &count);
        poses = status == KJ_OK ? (kj_pose*)malloc((size_t)(count > 0 ? count : 1) * sizeof *poses) : NULL;
        if (status == KJ_OK) status = poses ? kj_mechanism_get_body_poses(self->id, poses, count, &count) : KJ_ERROR_INVALID_STATE;
        if (status != KJ_OK) {
            kjg_fail_status(self, kjg_variant_nil(), "body_transforms", status);
            count = 0;
        } else {
            kjg_succeed(self);
        }
    }
    for (int32_t i = 0; i < count; ++i) {
        kjg_array_append(&array, kjg_variant_from_pose(&poses[i]));
    }
    free(poses);
    return kjg_variant_from_array(&array);
}

/* find_body(name) / find_joint(name) -> index, or -1. */
static godot_variant find(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                          kj_status (*lookup)(kj_mechanism_id, const char*, int32_t*)) {
    if (!kjg_arguments_are(self, method, argc, argv, "s", "name: String") || !kjg_has_mechanism(self, method))
        return kjg_variant_from_int(-1);
    char* name = kjg_utf8_from_variant(argv[0], NULL);
    int32_t index = -1;
    const kj_status status = name ? lookup(self->id, name, &index) : KJ_ERROR_INVALID_ARGUMENT;
    kjg_free_utf8(name);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_int(-1), method, status);
    kjg_succeed(self);
    return kjg_variant_from_int(index);
}

static godot_variant find_body(kjg_mechanism* self, int argc, godot_variant** argv) {
    return find(self, "find_body", argc, argv, kj_mechanism_find_body);
}

static godot_variant find_joint(kjg_mechanism* self, int argc, godot_variant** argv) {
    return find(self, "find_joint", argc, argv, kj_mechanism_find_joint);
}

/* joint_value(joint) -> degrees or metres. */
static godot_variant joint_value(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "joint_value", argc, argv, "n", "joint: int") || !kjg_has_mechanism(self, "joint_value"))
        return kjg_variant_from_real(0);
    const int32_t joint = kjg_int_argument(argv[0]);
    double value = 0;
    int32_t unit = KJ_UNIT_DEG;
    const kj_status status = kj_joint_get_value(self->id, joint, &value);
    if (status != KJ_OK || !kjg_value_unit(self->id, joint, &unit))
        return kjg_fail_status(self, kjg_variant_from_real(0), "joint_value", status);
    kjg_succeed(self);
    return kjg_variant_from_real(kjg_godot_value(value, unit));
}

/* active_joints() -> Array of joint indices, the order set_drives and solve_inverse use. */
static godot_variant active_joints(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "active_joints", argc, argv, "", "") || !kjg_has_mechanism(self, "active_joints"))
        return kjg_empty_array();
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    int32_t count = 0;
    const kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_empty_array(), "active_joints", status);
    godot_array array;
    kjg_api->godot_array_new(&array);
    for (int32_t i = 0; i < count; ++i) {
        kjg_array_append(&array, kjg_variant_from_int(joints[i]));
    }
    godot_variant out = kjg_variant_from_array(&array);
    kjg_succeed(self);
    return out;
}

/* ---- Debug drawing, files, messages ------------------------------------------------------------ */

/* debug_draw(flags, symbol_m) -> {lines: PoolVector3Array (pairs of ends, m), kinds: PoolIntArray
   (KJ_DRAW_* per line)}; flags as kj_mechanism_debug_draw's, symbol size 0 for the default. */
static godot_variant debug_draw(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "debug_draw", argc, argv, "nn", "flags: int, symbol_m: float") || !kjg_has_mechanism(self, "debug_draw"))
        return kjg_empty_dictionary();
    const int32_t flags = kjg_int_argument(argv[0]);
    const double symbol_mm = kjg_mm_from_m(kjg_api->godot_variant_as_real(argv[1]));
    int32_t segment_count = 0, point_count = 0, label_count = 0;
    kj_status status =
        kj_mechanism_debug_draw(self->id, flags, symbol_mm, NULL, 0, &segment_count, NULL, 0, &point_count, NULL, 0, &label_count);
    kj_draw_segment* segments = NULL;
    if (status == KJ_OK) {
        segments = (kj_draw_segment*)malloc((size_t)(segment_count > 0 ? segment_count : 1) * sizeof *segments);
        status = segments ? kj_mechanism_debug_draw(self->id, flags, symbol_mm, segments, segment_count, &segment_count, NULL, 0,
                                                    &point_count, NULL, 0, &label_count)
                          : KJ_ERROR_INVALID_STATE;
    }
    if (status != KJ_OK) {
        free(segments);
        return kjg_fail_status(self, kjg_empty_dictionary(), "debug_draw", status);
    }
    godot_pool_vector3_array lines;
    godot_pool_int_array kinds;
    kjg_api->godot_pool_vector3_array_new(&lines);
    kjg_api->godot_pool_int_array_new(&kinds);
    for (int32_t i = 0; i < segment_count; ++i) {
        godot_vector3 from = kjg_vector3_from_mm(segments[i].from), to = kjg_vector3_from_mm(segments[i].to);
        kjg_api->godot_pool_vector3_array_append(&lines, &from);
        kjg_api->godot_pool_vector3_array_append(&lines, &to);
        kjg_api->godot_pool_int_array_append(&kinds, segments[i].kind);
    }
    free(segments);
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    godot_variant lines_variant, kinds_variant;
    kjg_api->godot_variant_new_pool_vector3_array(&lines_variant, &lines);
    kjg_api->godot_variant_new_pool_int_array(&kinds_variant, &kinds);
    kjg_api->godot_pool_vector3_array_destroy(&lines);
    kjg_api->godot_pool_int_array_destroy(&kinds);
    kjg_dictionary_set(&d, "lines", lines_variant);
    kjg_dictionary_set(&d, "kinds", kinds_variant);
    kjg_succeed(self);
    return kjg_variant_from_dictionary(&d);
}

/* save_json() -> the mechanism in the library's JSON format ("" on failure). */
static godot_variant save_json(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "save_json", argc, argv, "", "") || !kjg_has_mechanism(self, "save_json"))
        return kjg_variant_from_utf8("");
    size_t needed = 0;
    kj_status status = kj_mechanism_save_json(self->id, NULL, 0, &needed);
    char* text = status == KJ_ERROR_CAPACITY || status == KJ_OK ? (char*)malloc(needed) : NULL;
    status = text ? kj_mechanism_save_json(self->id, text, needed, &needed) : status;
    godot_variant out =
        status == KJ_OK ? kjg_variant_from_utf8(text) : kjg_fail_status(self, kjg_variant_from_utf8(""), "save_json", status);
    if (status == KJ_OK) kjg_succeed(self);
    free(text);
    return out;
}

static godot_variant last_error(kjg_mechanism* self, int argc, godot_variant** argv) {
    (void)argc;
    (void)argv;
    return kjg_variant_from_utf8(self->last_error);
}

static godot_variant version(kjg_mechanism* self, int argc, godot_variant** argv) {
    (void)self;
    (void)argc;
    (void)argv;
    return kjg_variant_from_utf8(kj_version_string());
}

const kjg_method_entry kjg_read_methods[] = {
    {"body_count", body_count},
    {"joint_count", joint_count},
    {"body_name", body_name},
    {"joint_name", joint_name},
    {"body_is_fixed", body_is_fixed},
    {"body_transform", body_transform},
    {"body_transforms", body_transforms},
    {"find_body", find_body},
    {"find_joint", find_joint},
    {"joint_value", joint_value},
    {"active_joints", active_joints},
    {"debug_draw", debug_draw},
    {"save_json", save_json},
    {"last_error", last_error},
    {"version", version},
    {NULL, NULL},
};
