/* What the GDNative class needs of Godot: the API tables Godot hands over at initialization, and
 * conversions between Godot's variants and the C types of kj.h. Godot's units (metres, degrees) meet
 * the library's (millimetres, degrees) here and nowhere else. */
#ifndef KJ_GODOT_BRIDGE_H
#define KJ_GODOT_BRIDGE_H

#include <gdnative_api_struct.gen.h>

#include "kinematic_joints/kj.h"

extern const godot_gdnative_core_api_struct* kjg_api;
extern const godot_gdnative_ext_nativescript_api_struct* kjg_nativescript_api;
/* The core API's 1.1 and 1.2 parts (Godot 3.1 and 3.2; NULL on an older engine): object checks. */
extern const godot_gdnative_core_1_1_api_struct* kjg_api_1_1;
extern const godot_gdnative_core_1_2_api_struct* kjg_api_1_2;
/* Finds them along the core API's chain; called once at initialization. */
void kjg_find_core_extensions(void);

#define KJG_MM_PER_M 1000.0

/* Length in the library's millimetres from Godot's metres, and back. */
double kjg_mm_from_m(double metres);
double kjg_m_from_mm(double millimetres);
kj_vec3 kjg_mm_from_vector3(const godot_vector3* metres);
godot_vector3 kjg_vector3_from_mm(kj_vec3 millimetres);
/* A value in a joint coordinate's unit (KJ_UNIT_DEG or KJ_UNIT_MM) from Godot's (deg or m), and back. */
double kjg_library_value(double godot_value, int32_t unit);
double kjg_godot_value(double library_value, int32_t unit);
/* A pose (mm, quaternion) as a Godot Transform (m), and a Transform's pose; 0 if it is not a rotation. */
godot_transform kjg_transform_from_pose(const kj_pose* pose);
/* The same with the node's own axes scaled by `scale` (the rotation times the scale). */
godot_transform kjg_transform_from_pose_scaled(const kj_pose* pose, const double scale[3]);
int kjg_pose_from_transform(const godot_transform* transform, kj_pose* out_pose);
godot_variant kjg_variant_from_pose(const kj_pose* pose); /* a Transform variant */

/* Variants. A string argument comes back as UTF-8 that the caller frees with kjg_free_utf8. */
char* kjg_utf8_from_variant(const godot_variant* variant, size_t* out_length);
void kjg_free_utf8(char* text);
godot_variant kjg_variant_from_utf8(const char* text);
godot_variant kjg_variant_from_bool(int value);
godot_variant kjg_variant_from_int(int64_t value);
godot_variant kjg_variant_from_real(double value);
godot_variant kjg_variant_nil(void);
godot_variant kjg_empty_dictionary(void); /* what a method returning a Dictionary returns on failure */
godot_variant kjg_empty_array(void);
int kjg_is_type(const godot_variant* variant, godot_variant_type type);
/* Numbers: an int or a float variant (GDScript passes either for a number). */
int kjg_is_number(const godot_variant* variant);
/* Containers: a value set or appended is consumed (destroyed once copied in), and a container made
   into a variant is destroyed too, so a caller never destroys what it handed over. */
void kjg_dictionary_set(godot_dictionary* dictionary, const char* key, godot_variant value);
void kjg_array_append(godot_array* array, godot_variant value);
godot_variant kjg_variant_from_dictionary(godot_dictionary* dictionary);
godot_variant kjg_variant_from_array(godot_array* array);

#endif
