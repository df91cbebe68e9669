/* The methods of the NativeScript class KinematicJointsNative: one mechanism of the library, its
 * calls taking and giving Godot's types and units. Each method checks its arguments, returns a
 * value that says whether it failed (false, -1 or an empty result) and keeps the library's message
 * for last_error(); the GDScript nodes put it in Godot's error output with the node's name. */
#ifndef KJ_GODOT_MECHANISM_METHODS_H
#define KJ_GODOT_MECHANISM_METHODS_H

#include "godot_bridge.h"

#define KJG_MECHANISM_MAGIC 0x4b4a4d45u /* "KJME": marks our instances among other NativeScripts' */

typedef struct kjg_mechanism {
    uint32_t magic;
    kj_mechanism_id id; /* KJ_NULL_MECHANISM until built or loaded */
    char last_error[1024];
} kjg_mechanism;

typedef godot_variant (*kjg_method)(kjg_mechanism* self, int argc, godot_variant** argv);

typedef struct kjg_method_entry {
    const char* name;
    kjg_method method;
} kjg_method_entry;

/* The table the library registers, terminated by a NULL name. */
extern const kjg_method_entry kjg_mechanism_methods[];

void kjg_mechanism_release(kjg_mechanism* self);
/* The mechanism of another KinematicJointsNative instance (solve_batch), or NULL if it is not one. */
kjg_mechanism* kjg_mechanism_of_object(godot_object* object);

#endif
