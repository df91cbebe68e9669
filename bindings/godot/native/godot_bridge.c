#include "godot_bridge.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const godot_gdnative_core_api_struct* kjg_api = NULL;
const godot_gdnative_ext_nativescript_api_struct* kjg_nativescript_api = NULL;
const godot_gdnative_core_1_1_api_struct* kjg_api_1_1 = NULL;
const godot_gdnative_core_1_2_api_struct* kjg_api_1_2 = NULL;

void kjg_find_core_extensions(void) {
    for (const godot_gdnative_api_struct* part = kjg_api->next; part; part = part->next) {
        if (part->version.major == 1 && part->version.minor == 1) kjg_api_1_1 = (const godot_gdnative_core_1_1_api_struct*)part;
        if (part->version.major == 1 && part->version.minor == 2) kjg_api_1_2 = (const godot_gdnative_core_1_2_api_struct*)part;
    }
}

double kjg_mm_from_m(double metres) { return metres * KJG_MM_PER_M; }
double kjg_m_from_mm(double millimetres) { return millimetres / KJG_MM_PER_M; }

kj_vec3 kjg_mm_from_vector3(const godot_vector3* metres) {
    kj_vec3 out;
    out.x = kjg_mm_from_m(kjg_api->godot_vector3_get_axis(metres, GODOT_VECTOR3_AXIS_X));
    out.y = kjg_mm_from_m(kjg_api->godot_vector3_get_axis(metres, GODOT_VECTOR3_AXIS_Y));
    out.z = kjg_mm_from_m(kjg_api->godot_vector3_get_axis(metres, GODOT_VECTOR3_AXIS_Z));
    return out;
}

godot_vector3 kjg_vector3_from_mm(kj_vec3 millimetres) {
    godot_vector3 out;
    kjg_api->godot_vector3_new(&out, (godot_real)kjg_m_from_mm(millimetres.x), (godot_real)kjg_m_from_mm(millimetres.y),
                               (godot_real)kjg_m_from_mm(millimetres.z));
    return out;
}

double kjg_library_value(double godot_value, int32_t unit) { return unit == KJ_UNIT_MM ? kjg_mm_from_m(godot_value) : godot_value; }
double kjg_godot_value(double library_value, int32_t unit) { return unit == KJ_UNIT_MM ? kjg_m_from_mm(library_value) : library_value; }

godot_transform kjg_transform_from_pose(const kj_pose* pose) {
    const double unit[3] = {1, 1, 1};
    return kjg_transform_from_pose_scaled(pose, unit);
}

godot_transform kjg_transform_from_pose_scaled(const kj_pose* pose, const double scale[3]) {
    /* The rotation matrix in double, its columns scaled, rounded to Godot's 32-bit floats once. */
    const double x = pose->rotation.x, y = pose->rotation.y, z = pose->rotation.z, w = pose->rotation.w;
    const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    godot_vector3 rows[3];
    for (int r = 0; r < 3; ++r)
        kjg_api->godot_vector3_new(&rows[r], (godot_real)(m[r][0] * scale[0]), (godot_real)(m[r][1] * scale[1]),
                                   (godot_real)(m[r][2] * scale[2]));
    godot_basis basis;
    kjg_api->godot_basis_new_with_rows(&basis, &rows[0], &rows[1], &rows[2]);
    godot_vector3 origin = kjg_vector3_from_mm(pose->position);
    godot_transform out;
    kjg_api->godot_transform_new(&out, &basis, &origin);
    return out;
}

godot_variant kjg_variant_from_pose(const kj_pose* pose) {
    godot_transform transform = kjg_transform_from_pose(pose);
    godot_variant out;
    kjg_api->godot_variant_new_transform(&out, &transform);
    return out;
}

/* Shepperd's method: the largest of the four squared components first, so no division is small. */
static kj_quat quaternion_from_matrix(double m[3][3]) {
    kj_quat q;
    const double trace = m[0][0] + m[1][1] + m[2][2];
    if (trace > 0) {
        const double s = 2 * sqrt(1 + trace);
        q.w = s / 4;
        q.x = (m[2][1] - m[1][2]) / s;
        q.y = (m[0][2] - m[2][0]) / s;
        q.z = (m[1][0] - m[0][1]) / s;
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const double s = 2 * sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
        q.w = (m[2][1] - m[1][2]) / s;
        q.x = s / 4;
        q.y = (m[0][1] + m[1][0]) / s;
        q.z = (m[0][2] + m[2][0]) / s;
    } else if (m[1][1] > m[2][2]) {
        const double s = 2 * sqrt(1 + m[1][1] - m[0][0] - m[2][2]);
        q.w = (m[0][2] - m[2][0]) / s;
        q.x = (m[0][1] + m[1][0]) / s;
        q.y = s / 4;
        q.z = (m[1][2] + m[2][1]) / s;
    } else {
        const double s = 2 * sqrt(1 + m[2][2] - m[0][0] - m[1][1]);
        q.w = (m[1][0] - m[0][1]) / s;
        q.x = (m[0][2] + m[2][0]) / s;
        q.y = (m[1][2] + m[2][1]) / s;
        q.z = s / 4;
    }
    return q;
}

int kjg_pose_from_transform(const godot_transform* transform, kj_pose* out_pose) {
    godot_vector3 origin = kjg_api->godot_transform_get_origin(transform);
    godot_basis basis = kjg_api->godot_transform_get_basis(transform);
    /* A scaled node (a mesh drawn larger) still has a rigid pose: its basis without the scale. */
    godot_basis rotation = kjg_api->godot_basis_orthonormalized(&basis);
    if (kjg_api->godot_basis_determinant(&rotation) <= 0.5) return 0;
    double m[3][3];
    for (int r = 0; r < 3; ++r) {
        godot_vector3 row = kjg_api->godot_basis_get_row(&rotation, r);
        for (int c = 0; c < 3; ++c) m[r][c] = kjg_api->godot_vector3_get_axis(&row, (godot_vector3_axis)c);
    }
    kj_pose pose;
    pose.position = kjg_mm_from_vector3(&origin);
    pose.rotation = quaternion_from_matrix(m);
    const double norm = sqrt(pose.rotation.x * pose.rotation.x + pose.rotation.y * pose.rotation.y + pose.rotation.z * pose.rotation.z +
                             pose.rotation.w * pose.rotation.w);
    if (!(norm > 0.5) || !isfinite(norm)) return 0;
    pose.rotation.x /= norm;
    pose.rotation.y /= norm;
    pose.rotation.z /= norm;
    pose.rotation.w /= norm;
    *out_pose = pose;
    return 1;
}

char* kjg_utf8_from_variant(const godot_variant* variant, size_t* out_length) {
    godot_string string = kjg_api->godot_variant_as_string(variant);
    godot_char_string utf8 = kjg_api->godot_string_utf8(&string);
    const char* data = kjg_api->godot_char_string_get_data(&utf8);
    const size_t length = (size_t)kjg_api->godot_char_string_length(&utf8);
    char* copy = (char*)malloc(length + 1);
    if (copy) {
        memcpy(copy, data, length);
        copy[length] = '\0';
    }
    if (out_length) *out_length = copy ? length : 0;
    kjg_api->godot_char_string_destroy(&utf8);
    kjg_api->godot_string_destroy(&string);
    return copy;
}

void kjg_free_utf8(char* text) { free(text); }

godot_variant kjg_variant_from_utf8(const char* text) {
    godot_string string = kjg_api->godot_string_chars_to_utf8(text ? text : "");
    godot_variant out;
    kjg_api->godot_variant_new_string(&out, &string);
    kjg_api->godot_string_destroy(&string);
    return out;
}

godot_variant kjg_variant_from_bool(int value) {
    godot_variant out;
    kjg_api->godot_variant_new_bool(&out, value ? 1 : 0);
    return out;
}

godot_variant kjg_variant_from_int(int64_t value) {
    godot_variant out;
    kjg_api->godot_variant_new_int(&out, value);
    return out;
}

godot_variant kjg_variant_from_real(double value) {
    godot_variant out;
    kjg_api->godot_variant_new_real(&out, value);
    return out;
}

godot_variant kjg_variant_nil(void) {
    godot_variant out;
    kjg_api->godot_variant_new_nil(&out);
    return out;
}

godot_variant kjg_empty_dictionary(void) {
    godot_dictionary d;
    kjg_api->godot_dictionary_new(&d);
    return kjg_variant_from_dictionary(&d);
}

godot_variant kjg_empty_array(void) {
    godot_array a;
    kjg_api->godot_array_new(&a);
    return kjg_variant_from_array(&a);
}

int kjg_is_type(const godot_variant* variant, godot_variant_type type) { return kjg_api->godot_variant_get_type(variant) == type; }

int kjg_is_number(const godot_variant* variant) {
    return kjg_is_type(variant, GODOT_VARIANT_TYPE_INT) || kjg_is_type(variant, GODOT_VARIANT_TYPE_REAL);
}

void kjg_dictionary_set(godot_dictionary* dictionary, const char* key, godot_variant value) {
    godot_variant key_variant = kjg_variant_from_utf8(key);
    kjg_api->godot_dictionary_set(dictionary, &key_variant, &value);
    kjg_api->godot_variant_destroy(&key_variant);
    kjg_api->godot_variant_destroy(&value);
}

void kjg_array_append(godot_array* array, godot_variant value) {
    kjg_api->godot_array_append(array, &value);
    kjg_api->godot_variant_destroy(&value);
}

godot_variant kjg_variant_from_dictionary(godot_dictionary* dictionary) {
    godot_variant out;
    kjg_api->godot_variant_new_dictionary(&out, dictionary);
    kjg_api->godot_dictionary_destroy(dictionary);
    return out;
}

godot_variant kjg_variant_from_array(godot_array* array) {
    godot_variant out;
    kjg_api->godot_variant_new_array(&out, array);
    kjg_api->godot_array_destroy(array);
    return out;
}
