/* KinematicJointsNative: the solved poses written into the links' nodes from C, one call a frame
 * (a GDScript loop over the links cost about 1.7 us a link). */
#include "method_support.h"

#include <stdlib.h>

static godot_method_bind* spatial_method(const char* name) {
    static godot_method_bind* set_transform = NULL;
    static godot_method_bind* set_global_transform = NULL;
    godot_method_bind** slot = name[4] == 'g' ? &set_global_transform : &set_transform; /* "set_global_..." */
    if (!*slot) *slot = kjg_api->godot_method_bind_get_method("Spatial", name);
    return *slot;
}

static void* spatial_tag(void) {
    static void* tag = NULL;
    if (!tag && kjg_api_1_2) {
        godot_string class_name = kjg_api->godot_string_chars_to_utf8("Spatial");
        godot_string_name name;
        kjg_api->godot_string_name_new(&name, &class_name);
        tag = kjg_api_1_2->godot_get_class_tag(&name);
        kjg_api->godot_string_name_destroy(&name);
        kjg_api->godot_string_destroy(&class_name);
    }
    return tag;
}

/* The link nodes of write_links, checked: each a live Spatial (a freed node or another kind of
   object is refused before anything is written). */
static int live_spatials(const godot_array* links, int32_t count, godot_object** out) {
    for (int32_t i = 0; i < count; ++i) {
        godot_variant v = kjg_api->godot_array_get(links, i);
        godot_object* object = kjg_is_type(&v, GODOT_VARIANT_TYPE_OBJECT) ? kjg_api->godot_variant_as_object(&v) : NULL;
        kjg_api->godot_variant_destroy(&v);
        if (!object || !kjg_api_1_1->godot_is_instance_valid(object) || !kjg_api_1_2->godot_object_cast_to(object, spatial_tag())) return 0;
        out[i] = object;
    }
    return 1;
}

/* write_links(links: Array of Spatial, scales: PoolVector3Array, local: PoolIntArray, base:
   Transform) -> bool. Body i's pose goes into links[i]: its own axes scaled by scales[i]; as its
   transform where local[i] is 1 (a child of the mechanism), else as its global transform, base
   times the pose. All or nothing. */
static godot_variant write_links(kjg_mechanism* self, int argc, godot_variant** argv) {
    if (!kjg_arguments_are(self, "write_links", argc, argv, "apit",
                           "links: Array, scales: PoolVector3Array, local: PoolIntArray, base: Transform") ||
        !kjg_has_mechanism(self, "write_links"))
        return kjg_variant_from_bool(0);
    if (!kjg_api_1_1 || !kjg_api_1_2)
        return kjg_fail(self, kjg_variant_from_bool(0), "write_links needs the GDNative core API 1.2 (Godot 3.2 or later)");
    int32_t count = 0;
    kj_status status = kj_mechanism_body_count(self->id, &count);
    if (status != KJ_OK) return kjg_fail_status(self, kjg_variant_from_bool(0), "write_links", status);
    if (count > self->pose_capacity) {
        kj_pose* grown = (kj_pose*)realloc(self->poses, (size_t)count * (sizeof(kj_pose) + sizeof(godot_object*)));
        if (!grown) return kjg_fail(self, kjg_variant_from_bool(0), "write_links: out of memory");
        self->poses = grown;
        self->pose_capacity = count;
    }
    godot_object** objects = (godot_object**)(void*)(self->poses + self->pose_capacity);
    godot_array links = kjg_api->godot_variant_as_array(argv[0]);
    godot_pool_vector3_array scales = kjg_api->godot_variant_as_pool_vector3_array(argv[1]);
    godot_pool_int_array local = kjg_api->godot_variant_as_pool_int_array(argv[2]);
    godot_transform base = kjg_api->godot_variant_as_transform(argv[3]);
    int ok = kjg_api->godot_array_size(&links) == count && kjg_api->godot_pool_vector3_array_size(&scales) == count &&
             kjg_api->godot_pool_int_array_size(&local) == count;
    if (!ok) kjg_fail(self, kjg_variant_nil(), "write_links: links, scales and local need one entry per body (%d)", (int)count);
    if (ok && !(ok = live_spatials(&links, count, objects)))
        kjg_fail(self, kjg_variant_nil(), "write_links: a link is freed or not a Spatial");
    if (ok) {
        status = kj_mechanism_get_body_poses(self->id, self->poses, count, &count);
        if (status != KJ_OK) {
            ok = 0;
            kjg_fail_status(self, kjg_variant_nil(), "write_links", status);
        }
    }
    for (int32_t i = 0; ok && i < count; ++i) {
        const godot_vector3 s = kjg_api->godot_pool_vector3_array_get(&scales, i);
        const double scale[3] = {kjg_api->godot_vector3_get_axis(&s, GODOT_VECTOR3_AXIS_X),
                                 kjg_api->godot_vector3_get_axis(&s, GODOT_VECTOR3_AXIS_Y),
                                 kjg_api->godot_vector3_get_axis(&s, GODOT_VECTOR3_AXIS_Z)};
        godot_transform placed = kjg_transform_from_pose_scaled(&self->poses[i], scale);
        const int is_local = kjg_api->godot_pool_int_array_get(&local, i) != 0;
        if (!is_local) placed = kjg_api->godot_transform_operator_multiply(&base, &placed);
        const void* args[1] = {&placed};
        kjg_api->godot_method_bind_ptrcall(spatial_method(is_local ? "set_transform" : "set_global_transform"), objects[i], args, NULL);
    }
    kjg_api->godot_array_destroy(&links);
    kjg_api->godot_pool_vector3_array_destroy(&scales);
    kjg_api->godot_pool_int_array_destroy(&local);
    if (ok) kjg_succeed(self);
    return kjg_variant_from_bool(ok);
}

const kjg_method_entry kjg_node_methods[] = {
    {"write_links", write_links},
    {NULL, NULL},
};
