#include "mechanism_methods.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Failures --------------------------------------------------------------------------------- */

static godot_variant fail(kjg_mechanism* self, godot_variant result, const char* format, ...) {
    va_list args;
    va_start(args, format);
    vsnprintf(self->last_error, sizeof self->last_error, format, args);
    va_end(args);
    return result;
}

static godot_variant fail_status(kjg_mechanism* self, godot_variant result, const char* method, kj_status status) {
    const char* message = kj_last_error_message();
    return fail(self, result, "%s: %s", method, message && message[0] ? message : kj_status_string(status));
}

static void succeed(kjg_mechanism* self) { self->last_error[0] = '\0'; }

/* The argument checks every method starts with; `types` holds one letter per argument:
   s String, n number, b bool, v Vector3, t Transform, a Array, o Object. */
static int arguments_are(kjg_mechanism* self, const char* method, int argc, godot_variant** argv, const char* types, const char* usage) {
    const int wanted = (int)strlen(types);
    int ok = argc == wanted;
    for (int i = 0; ok && i < wanted; ++i) {
        const godot_variant* a = argv[i];
        switch (types[i]) {
            case 's':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_STRING);
                break;
            case 'n':
                ok = kjg_is_number(a) && isfinite(kjg_api->godot_variant_as_real(a));
                break;
            case 'b':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_BOOL) || kjg_is_type(a, GODOT_VARIANT_TYPE_INT);
                break;
            case 'v':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_VECTOR3);
                break;
            case 't':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_TRANSFORM);
                break;
            case 'a':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_ARRAY);
                break;
            case 'o':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_OBJECT);
                break;
            default:
                ok = 0;
        }
    }
    if (!ok) fail(self, kjg_variant_nil(), "%s expects (%s)", method, usage);
    return ok;
}

static int has_mechanism(kjg_mechanism* self, const char* method) {
    if (self->id != KJ_NULL_MECHANISM) return 1;
    fail(self, kjg_variant_nil(), "%s: no mechanism yet (load one or add a body first)", method);
    return 0;
}

static int32_t int_argument(const godot_variant* v) {
    const int64_t value = kjg_api->godot_variant_as_int(v);
    return value < INT32_MIN ? INT32_MIN : value > INT32_MAX ? INT32_MAX : (int32_t)value;
}

static int ensure_mechanism(kjg_mechanism* self, const char* method) {
    if (self->id != KJ_NULL_MECHANISM) return 1;
    const kj_status status = kj_mechanism_create(&self->id);
    if (status == KJ_OK) return 1;
    fail_status(self, kjg_variant_nil(), method, status);
    return 0;
}

/* The unit of a joint's value (and its drive and limits). */
static int value_unit(kj_mechanism_id id, int32_t joint, int32_t* out_unit) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    kj_joint_type_info info;
    info.struct_size = sizeof info;
    if (kj_mechanism_get_joint_def(id, joint, &def) != KJ_OK || kj_joint_type_get_info(def.type, &info) != KJ_OK) return 0;
    *out_unit = info.value_unit;
    return 1;
}

/* ---- Building and loading ---------------------------------------------------------------------- */

void kjg_mechanism_release(kjg_mechanism* self) {
    if (self->id != KJ_NULL_MECHANISM) kj_mechanism_destroy(self->id);
    self->id = KJ_NULL_MECHANISM;
}

kjg_mechanism* kjg_mechanism_of_object(godot_object* object) {
    kjg_mechanism* other = object ? (kjg_mechanism*)kjg_nativescript_api->godot_nativescript_get_userdata(object) : NULL;
    return other && other->magic == KJG_MECHANISM_MAGIC ? other : NULL;
}

/* load_text(text, format): format "json", "mjcf", "urdf" or "sdformat"; replaces the mechanism. */
static godot_variant load_text(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "load_text", argc, argv, "ss", "text: String, format: String")) return kjg_variant_from_bool(0);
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
    if (status != KJ_OK) return fail(self, kjg_variant_from_bool(0), "%s", message[0] ? message : kj_status_string(status));
    kjg_mechanism_release(self);
    self->id = loaded;
    succeed(self);
    return kjg_variant_from_bool(1);
}

/* clear(): no mechanism. */
static godot_variant clear(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "clear", argc, argv, "", "")) return kjg_variant_nil();
    kjg_mechanism_release(self);
    succeed(self);
    return kjg_variant_nil();
}

/* add_body(name, global_transform, fixed) -> body index, or -1. */
static godot_variant add_body(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "add_body", argc, argv, "stb", "name: String, transform: Transform, fixed: bool"))
        return kjg_variant_from_int(-1);
    godot_transform transform = kjg_api->godot_variant_as_transform(argv[1]);
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    if (!kjg_pose_from_transform(&transform, &def.pose))
        return fail(self, kjg_variant_from_int(-1), "add_body: the transform is not a rotation and a position");
    if (!ensure_mechanism(self, "add_body")) return kjg_variant_from_int(-1);
    char* name = kjg_utf8_from_variant(argv[0], NULL);
    def.name = name;
    def.fixed = kjg_api->godot_variant_as_bool(argv[2]);
    int32_t body = -1;
    const kj_status status = kj_mechanism_add_body(self->id, &def, &body);
    kjg_free_utf8(name);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_int(-1), "add_body", status);
    succeed(self);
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
    if (!arguments_are(self, "add_joint", argc, argv, "ssnnvvvvnnn",
                       "name: String, type: String, body_a: int, body_b: int, anchor_a: Vector3, anchor_b: Vector3, axis_a: "
                       "Vector3, axis_b: Vector3, lead: float, distance: float, value_at_assembly: float"))
        return kjg_variant_from_int(-1);
    if (!has_mechanism(self, "add_joint")) return kjg_variant_from_int(-1);
    char* type_name = kjg_utf8_from_variant(argv[1], NULL);
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    const int known = type_name && joint_type_from_name(type_name, &def.type);
    if (!known) {
        godot_variant out = fail(self, kjg_variant_from_int(-1), "add_joint: unknown joint type \"%s\"", type_name ? type_name : "");
        kjg_free_utf8(type_name);
        return out;
    }
    kjg_free_utf8(type_name);
    godot_vector3 vectors[4];
    for (int i = 0; i < 4; ++i) vectors[i] = kjg_api->godot_variant_as_vector3(argv[4 + i]);
    def.body_a = int_argument(argv[2]);
    def.body_b = int_argument(argv[3]);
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
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_int(-1), "add_joint", status);
    succeed(self);
    return kjg_variant_from_int(joint);
}

/* set_limits(joint, use_limits, lower, upper): degrees or metres, as the joint's value. */
static godot_variant set_limits(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "set_limits", argc, argv, "nbnn", "joint: int, use_limits: bool, lower: float, upper: float") ||
        !has_mechanism(self, "set_limits"))
        return kjg_variant_from_bool(0);
    const int32_t joint = int_argument(argv[0]);
    int32_t unit = KJ_UNIT_DEG;
    if (!value_unit(self->id, joint, &unit)) return fail_status(self, kjg_variant_from_bool(0), "set_limits", KJ_ERROR_INVALID_ARGUMENT);
    const kj_status status = kj_joint_set_limits(self->id, joint, kjg_api->godot_variant_as_bool(argv[1]),
                                                 kjg_library_value(kjg_api->godot_variant_as_real(argv[2]), unit),
                                                 kjg_library_value(kjg_api->godot_variant_as_real(argv[3]), unit));
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "set_limits", status);
    succeed(self);
    return kjg_variant_from_bool(1);
}

/* set_drive(joint, value): degrees or metres. */
static godot_variant set_drive(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "set_drive", argc, argv, "nn", "joint: int, value: float") || !has_mechanism(self, "set_drive"))
        return kjg_variant_from_bool(0);
    const int32_t joint = int_argument(argv[0]);
    int32_t unit = KJ_UNIT_DEG;
    if (!value_unit(self->id, joint, &unit)) return fail_status(self, kjg_variant_from_bool(0), "set_drive", KJ_ERROR_INVALID_ARGUMENT);
    const kj_status status = kj_joint_set_drive(self->id, joint, kjg_library_value(kjg_api->godot_variant_as_real(argv[1]), unit));
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "set_drive", status);
    succeed(self);
    return kjg_variant_from_bool(1);
}

/* set_drives(values): one per active joint, in active_joints() order; all or none are set. */
static godot_variant set_drives(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "set_drives", argc, argv, "a", "values: Array of float") || !has_mechanism(self, "set_drives"))
        return kjg_variant_from_bool(0);
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    double values[kMaxDrives];
    int32_t count = 0;
    kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "set_drives", status);
    godot_array array = kjg_api->godot_variant_as_array(argv[0]);
    const godot_int given = kjg_api->godot_array_size(&array);
    int ok = given == count;
    for (int32_t i = 0; ok && i < count; ++i) {
        godot_variant v = kjg_api->godot_array_get(&array, i);
        int32_t unit = KJ_UNIT_DEG;
        ok = kjg_is_number(&v) && value_unit(self->id, joints[i], &unit);
        if (ok) values[i] = kjg_library_value(kjg_api->godot_variant_as_real(&v), unit);
        kjg_api->godot_variant_destroy(&v);
    }
    kjg_api->godot_array_destroy(&array);
    if (!ok) return fail(self, kjg_variant_from_bool(0), "set_drives: %d numbers wanted, one per active joint", (int)count);
    status = kj_mechanism_set_drive_values(self->id, joints, values, count);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "set_drives", status);
    succeed(self);
    return kjg_variant_from_bool(1);
}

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
    godot_variant out;
    kjg_api->godot_variant_new_dictionary(&out, &d);
    kjg_api->godot_dictionary_destroy(&d);
    return out;
}

/* solve() -> the report as a Dictionary (empty on failure). */
static godot_variant solve(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "solve", argc, argv, "", "") || !has_mechanism(self, "solve")) return kjg_variant_nil();
    kj_solve_report report;
    report.struct_size = sizeof report;
    const kj_status status = kj_mechanism_solve(self->id, &report);
    if (status != KJ_OK) return fail_status(self, kjg_variant_nil(), "solve", status);
    succeed(self);
    return report_dictionary(&report);
}

/* last_report() -> the last solve's report (a batch's too). */
static godot_variant last_report(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "last_report", argc, argv, "", "") || !has_mechanism(self, "last_report")) return kjg_variant_nil();
    kj_solve_report report;
    report.struct_size = sizeof report;
    const kj_status status = kj_mechanism_get_solve_report(self->id, &report);
    if (status != KJ_OK) return fail_status(self, kjg_variant_nil(), "last_report", status);
    succeed(self);
    return report_dictionary(&report);
}

/* solve_batch(mechanisms: Array of KinematicJointsNative, threads) -> Array of bool (converged),
   every mechanism solved in one call of the library (bit-identical for any thread count). */
static godot_variant solve_batch(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "solve_batch", argc, argv, "an", "mechanisms: Array, threads: int")) return kjg_variant_nil();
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
        out = fail(self, out, "solve_batch: every element must be a KinematicJointsNative holding a mechanism");
    } else {
        const kj_status status = kj_solve_batch(ids, (int32_t)count, int_argument(argv[1]), reports);
        if (status != KJ_OK) {
            out = fail_status(self, out, "solve_batch", status);
        } else {
            godot_array converged;
            kjg_api->godot_array_new(&converged);
            for (godot_int i = 0; i < count; ++i) {
                godot_variant flag = kjg_variant_from_bool(reports[i].converged);
                kjg_api->godot_array_append(&converged, &flag);
                kjg_api->godot_variant_destroy(&flag);
            }
            kjg_api->godot_variant_new_array(&out, &converged);
            kjg_api->godot_array_destroy(&converged);
            succeed(self);
        }
    }
    free(ids);
    free(reports);
    return out;
}

/* validate() -> {mobility, undriven_dof, redundant_constraints, error_count, warning_count, messages}. */
static godot_variant validate(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "validate", argc, argv, "", "") || !has_mechanism(self, "validate")) return kjg_variant_nil();
    kj_validation_report report;
    report.struct_size = sizeof report;
    const kj_status status = kj_mechanism_validate(self->id, &report);
    if (status != KJ_OK) return fail_status(self, kjg_variant_nil(), "validate", status);
    godot_array messages;
    kjg_api->godot_array_new(&messages);
    for (int32_t i = 0; i < report.message_count; ++i) {
        kj_message message;
        message.struct_size = sizeof message;
        if (kj_mechanism_get_message(self->id, i, &message) != KJ_OK) continue;
        godot_variant text = kjg_variant_from_utf8(message.text);
        kjg_api->godot_array_append(&messages, &text);
        kjg_api->godot_variant_destroy(&text);
    }
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    kjg_dictionary_set(&d, "mobility", kjg_variant_from_int(report.mobility));
    kjg_dictionary_set(&d, "undriven_dof", kjg_variant_from_int(report.undriven_dof));
    kjg_dictionary_set(&d, "redundant_constraints", kjg_variant_from_int(report.redundant_constraints));
    kjg_dictionary_set(&d, "error_count", kjg_variant_from_int(report.error_count));
    kjg_dictionary_set(&d, "warning_count", kjg_variant_from_int(report.warning_count));
    godot_variant messages_variant;
    kjg_api->godot_variant_new_array(&messages_variant, &messages);
    kjg_api->godot_array_destroy(&messages);
    kjg_dictionary_set(&d, "messages", messages_variant);
    godot_variant out;
    kjg_api->godot_variant_new_dictionary(&out, &d);
    kjg_api->godot_dictionary_destroy(&d);
    succeed(self);
    return out;
}

/* ---- Reading back ------------------------------------------------------------------------------ */

static godot_variant counts(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                            kj_status (*count)(kj_mechanism_id, int32_t*)) {
    if (!arguments_are(self, method, argc, argv, "", "") || !has_mechanism(self, method)) return kjg_variant_from_int(0);
    int32_t n = 0;
    const kj_status status = count(self->id, &n);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_int(0), method, status);
    succeed(self);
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
    if (!arguments_are(self, method, argc, argv, "n", "index: int") || !has_mechanism(self, method)) return kjg_variant_from_utf8("");
    char name[512];
    size_t needed = 0;
    const kj_status status = get(self->id, int_argument(argv[0]), name, sizeof name, &needed);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_utf8(""), method, status);
    succeed(self);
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
    if (!arguments_are(self, "body_is_fixed", argc, argv, "n", "body: int") || !has_mechanism(self, "body_is_fixed"))
        return kjg_variant_from_bool(0);
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    const kj_status status = kj_mechanism_get_body_def(self->id, int_argument(argv[0]), &def);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "body_is_fixed", status);
    succeed(self);
    return kjg_variant_from_bool(def.fixed);
}

/* body_transform(body) -> its pose as a Transform in metres (identity on failure). */
static godot_variant body_transform(kjg_mechanism* self, int argc, godot_variant** argv) {
    kj_pose pose = {{0, 0, 0}, {0, 0, 0, 1}};
    godot_variant out;
    if (arguments_are(self, "body_transform", argc, argv, "n", "body: int") && has_mechanism(self, "body_transform")) {
        const kj_status status = kj_body_get_pose(self->id, int_argument(argv[0]), &pose);
        if (status != KJ_OK)
            fail_status(self, kjg_variant_nil(), "body_transform", status);
        else
            succeed(self);
    }
    godot_transform transform = kjg_transform_from_pose(&pose);
    kjg_api->godot_variant_new_transform(&out, &transform);
    return out;
}

/* find_body(name) / find_joint(name) -> index, or -1. */
static godot_variant find(kjg_mechanism* self, const char* method, int argc, godot_variant** argv,
                          kj_status (*lookup)(kj_mechanism_id, const char*, int32_t*)) {
    if (!arguments_are(self, method, argc, argv, "s", "name: String") || !has_mechanism(self, method)) return kjg_variant_from_int(-1);
    char* name = kjg_utf8_from_variant(argv[0], NULL);
    int32_t index = -1;
    const kj_status status = name ? lookup(self->id, name, &index) : KJ_ERROR_INVALID_ARGUMENT;
    kjg_free_utf8(name);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_int(-1), method, status);
    succeed(self);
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
    if (!arguments_are(self, "joint_value", argc, argv, "n", "joint: int") || !has_mechanism(self, "joint_value"))
        return kjg_variant_from_real(0);
    const int32_t joint = int_argument(argv[0]);
    double value = 0;
    int32_t unit = KJ_UNIT_DEG;
    const kj_status status = kj_joint_get_value(self->id, joint, &value);
    if (status != KJ_OK || !value_unit(self->id, joint, &unit)) return fail_status(self, kjg_variant_from_real(0), "joint_value", status);
    succeed(self);
    return kjg_variant_from_real(kjg_godot_value(value, unit));
}

/* active_joints() -> Array of joint indices, the order set_drives and solve_inverse use. */
static godot_variant active_joints(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "active_joints", argc, argv, "", "") || !has_mechanism(self, "active_joints")) return kjg_variant_nil();
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    int32_t count = 0;
    const kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status != KJ_OK) return fail_status(self, kjg_variant_nil(), "active_joints", status);
    godot_array array;
    kjg_api->godot_array_new(&array);
    for (int32_t i = 0; i < count; ++i) {
        godot_variant v = kjg_variant_from_int(joints[i]);
        kjg_api->godot_array_append(&array, &v);
        kjg_api->godot_variant_destroy(&v);
    }
    godot_variant out;
    kjg_api->godot_variant_new_array(&out, &array);
    kjg_api->godot_array_destroy(&array);
    succeed(self);
    return out;
}

/* ---- Inverse kinematics and targets ------------------------------------------------------------ */

static int point_arguments(kjg_mechanism* self, const char* method, int argc, godot_variant** argv, int32_t* body, kj_vec3* local,
                           kj_vec3* target) {
    if (!arguments_are(self, method, argc, argv, "nvv", "body: int, local_point: Vector3, world_target: Vector3") ||
        !has_mechanism(self, method))
        return 0;
    godot_vector3 a = kjg_api->godot_variant_as_vector3(argv[1]);
    godot_vector3 b = kjg_api->godot_variant_as_vector3(argv[2]);
    *body = int_argument(argv[0]);
    *local = kjg_mm_from_vector3(&a);
    *target = kjg_mm_from_vector3(&b);
    return 1;
}

/* solve_inverse(body, local_point, world_target) -> {values: Array (deg or m per active joint),
   reachable}; the mechanism is left as it was. */
static godot_variant solve_inverse(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "solve_inverse", argc, argv, &body, &local, &target)) return kjg_variant_nil();
    enum { kMaxDrives = 64 };
    int32_t joints[kMaxDrives];
    double values[kMaxDrives];
    int32_t count = 0, reachable = 0;
    kj_status status = kj_mechanism_get_active_joints(self->id, joints, kMaxDrives, &count);
    if (status == KJ_OK) status = kj_mechanism_solve_inverse(self->id, body, local, target, values, kMaxDrives, &reachable);
    if (status != KJ_OK) return fail_status(self, kjg_variant_nil(), "solve_inverse", status);
    godot_array array;
    kjg_api->godot_array_new(&array);
    for (int32_t i = 0; i < count; ++i) {
        int32_t unit = KJ_UNIT_DEG;
        value_unit(self->id, joints[i], &unit);
        godot_variant v = kjg_variant_from_real(kjg_godot_value(values[i], unit));
        kjg_api->godot_array_append(&array, &v);
        kjg_api->godot_variant_destroy(&v);
    }
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    godot_variant values_variant;
    kjg_api->godot_variant_new_array(&values_variant, &array);
    kjg_api->godot_array_destroy(&array);
    kjg_dictionary_set(&d, "values", values_variant);
    kjg_dictionary_set(&d, "reachable", kjg_variant_from_bool(reachable));
    godot_variant out;
    kjg_api->godot_variant_new_dictionary(&out, &d);
    kjg_api->godot_dictionary_destroy(&d);
    succeed(self);
    return out;
}

/* drive_to_position(body, local_point, world_target) -> reachable (false also on failure). */
static godot_variant drive_to_position(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0, reachable = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "drive_to_position", argc, argv, &body, &local, &target)) return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_drive_to_position(self->id, body, local, target, &reachable);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "drive_to_position", status);
    succeed(self);
    return kjg_variant_from_bool(reachable);
}

/* set_target(body, local_point, world_target) -> bool: every solve then follows it. */
static godot_variant set_target(kjg_mechanism* self, int argc, godot_variant** argv) {
    int32_t body = 0;
    kj_vec3 local, target;
    if (!point_arguments(self, "set_target", argc, argv, &body, &local, &target)) return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_set_target(self->id, body, local, target);
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "set_target", status);
    succeed(self);
    return kjg_variant_from_bool(1);
}

static godot_variant clear_target(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "clear_target", argc, argv, "n", "body: int") || !has_mechanism(self, "clear_target"))
        return kjg_variant_from_bool(0);
    const kj_status status = kj_mechanism_clear_target(self->id, int_argument(argv[0]));
    if (status != KJ_OK) return fail_status(self, kjg_variant_from_bool(0), "clear_target", status);
    succeed(self);
    return kjg_variant_from_bool(1);
}

/* ---- Debug drawing, files, messages ------------------------------------------------------------ */

/* debug_draw(flags, symbol_m) -> {lines: PoolVector3Array (pairs of ends, m), kinds: PoolIntArray
   (KJ_DRAW_* per line)}; flags as kj_mechanism_debug_draw's, symbol size 0 for the default. */
static godot_variant debug_draw(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "debug_draw", argc, argv, "nn", "flags: int, symbol_m: float") || !has_mechanism(self, "debug_draw"))
        return kjg_variant_nil();
    const int32_t flags = int_argument(argv[0]);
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
        return fail_status(self, kjg_variant_nil(), "debug_draw", status);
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
    godot_variant out;
    kjg_api->godot_variant_new_dictionary(&out, &d);
    kjg_api->godot_dictionary_destroy(&d);
    succeed(self);
    return out;
}

/* save_json() -> the mechanism in the library's JSON format ("" on failure). */
static godot_variant save_json(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!arguments_are(self, "save_json", argc, argv, "", "") || !has_mechanism(self, "save_json")) return kjg_variant_from_utf8("");
    size_t needed = 0;
    kj_status status = kj_mechanism_save_json(self->id, NULL, 0, &needed);
    char* text = status == KJ_ERROR_CAPACITY || status == KJ_OK ? (char*)malloc(needed) : NULL;
    status = text ? kj_mechanism_save_json(self->id, text, needed, &needed) : status;
    godot_variant out = status == KJ_OK ? kjg_variant_from_utf8(text) : fail_status(self, kjg_variant_from_utf8(""), "save_json", status);
    if (status == KJ_OK) succeed(self);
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

const kjg_method_entry kjg_mechanism_methods[] = {
    {"load_text", load_text},
    {"clear", clear},
    {"add_body", add_body},
    {"add_joint", add_joint},
    {"set_limits", set_limits},
    {"set_drive", set_drive},
    {"set_drives", set_drives},
    {"solve", solve},
    {"last_report", last_report},
    {"solve_batch", solve_batch},
    {"validate", validate},
    {"body_count", body_count},
    {"joint_count", joint_count},
    {"body_name", body_name},
    {"joint_name", joint_name},
    {"body_is_fixed", body_is_fixed},
    {"body_transform", body_transform},
    {"find_body", find_body},
    {"find_joint", find_joint},
    {"joint_value", joint_value},
    {"active_joints", active_joints},
    {"solve_inverse", solve_inverse},
    {"drive_to_position", drive_to_position},
    {"set_target", set_target},
    {"clear_target", clear_target},
    {"debug_draw", debug_draw},
    {"save_json", save_json},
    {"last_error", last_error},
    {"version", version},
    {NULL, NULL},
};
