#include "method_support.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

godot_variant kjg_fail(kjg_mechanism* self, godot_variant result, const char* format, ...) {
    va_list args;
    va_start(args, format);
    vsnprintf(self->last_error, sizeof self->last_error, format, args);
    va_end(args);
    return result;
}

godot_variant kjg_fail_status(kjg_mechanism* self, godot_variant result, const char* method, kj_status status) {
    const char* message = kj_last_error_message();
    return kjg_fail(self, result, "%s: %s", method, message && message[0] ? message : kj_status_string(status));
}

void kjg_succeed(kjg_mechanism* self) { self->last_error[0] = '\0'; }

int kjg_arguments_are(kjg_mechanism* self, const char* method, int argc, godot_variant** argv, const char* types, const char* usage) {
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
            case 'p':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_POOL_VECTOR3_ARRAY);
                break;
            case 'i':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_POOL_INT_ARRAY);
                break;
            case 'o':
                ok = kjg_is_type(a, GODOT_VARIANT_TYPE_OBJECT);
                break;
            default:
                ok = 0;
        }
    }
    if (!ok) kjg_fail(self, kjg_variant_nil(), "%s expects (%s)", method, usage);
    return ok;
}

int kjg_has_mechanism(kjg_mechanism* self, const char* method) {
    if (self->id != KJ_NULL_MECHANISM) return 1;
    kjg_fail(self, kjg_variant_nil(), "%s: no mechanism yet (load one or add a body first)", method);
    return 0;
}

int32_t kjg_int_argument(const godot_variant* v) {
    const int64_t value = kjg_api->godot_variant_as_int(v);
    return value < INT32_MIN ? INT32_MIN : value > INT32_MAX ? INT32_MAX : (int32_t)value;
}

int kjg_ensure_mechanism(kjg_mechanism* self, const char* method) {
    if (self->id != KJ_NULL_MECHANISM) return 1;
    const kj_status status = kj_mechanism_create(&self->id);
    if (status == KJ_OK) return 1;
    kjg_fail_status(self, kjg_variant_nil(), method, status);
    return 0;
}

/* The unit of a joint's value (and its drive and limits). */
int kjg_value_unit(kj_mechanism_id id, int32_t joint, int32_t* out_unit) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    kj_joint_type_info info;
    info.struct_size = sizeof info;
    if (kj_mechanism_get_joint_def(id, joint, &def) != KJ_OK || kj_joint_type_get_info(def.type, &info) != KJ_OK) return 0;
    *out_unit = info.value_unit;
    return 1;
}

void kjg_mechanism_release(kjg_mechanism* self) {
    if (self->id != KJ_NULL_MECHANISM) kj_mechanism_destroy(self->id);
    self->id = KJ_NULL_MECHANISM;
}

void kjg_mechanism_free_buffers(kjg_mechanism* self) {
    free(self->poses);
    self->poses = NULL;
    self->pose_capacity = 0;
}

kjg_mechanism* kjg_mechanism_of_object(godot_object* object) {
    kjg_mechanism* other = object ? (kjg_mechanism*)kjg_nativescript_api->godot_nativescript_get_userdata(object) : NULL;
    return other && other->magic == KJG_MECHANISM_MAGIC ? other : NULL;
}

/* load_text(text, format): format "json", "mjcf", "urdf" or "sdformat"; replaces the mechanism. */
