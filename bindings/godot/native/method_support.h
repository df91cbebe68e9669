/* The methods of the NativeScript class KinematicJointsNative: one mechanism of the library, its
 * calls taking and giving Godot's types and units. Each method checks its arguments, returns a
 * value that says whether it failed (false, -1 or an empty result) and keeps the library's message
 * for last_error(); the GDScript nodes put it in Godot's error output with the node's name. */
#ifndef KJ_GODOT_METHOD_SUPPORT_H
#define KJ_GODOT_METHOD_SUPPORT_H

#include "godot_bridge.h"

#define KJG_MECHANISM_MAGIC 0x4b4a4d45u /* "KJME": marks our instances among other NativeScripts' */

typedef struct kjg_mechanism {
    uint32_t magic;
    kj_mechanism_id id; /* KJ_NULL_MECHANISM until built or loaded */
    char last_error[1024];
    kj_pose* poses; /* write_links' buffer, grown with the body count, freed with the instance */
    int32_t pose_capacity;
} kjg_mechanism;

typedef godot_variant (*kjg_method)(kjg_mechanism* self, int argc, godot_variant** argv);

typedef struct kjg_method_entry {
    const char* name;
    kjg_method method;
} kjg_method_entry;

/* The tables the library registers, each terminated by a NULL name. */
extern const kjg_method_entry kjg_build_methods[];
extern const kjg_method_entry kjg_solve_methods[];
extern const kjg_method_entry kjg_read_methods[];
extern const kjg_method_entry kjg_node_methods[];

/* What every method starts and ends with. A failure keeps its message for last_error() and returns
   `result`; kjg_fail_status takes the library's message. */
godot_variant kjg_fail(kjg_mechanism* self, godot_variant result, const char* format, ...);
godot_variant kjg_fail_status(kjg_mechanism* self, godot_variant result, const char* method, kj_status status);
void kjg_succeed(kjg_mechanism* self);
/* The arguments' count and types; `types` holds one letter per argument: s String, n finite number,
   b bool, v Vector3, t Transform, a Array, o Object, p PoolVector3Array, i PoolIntArray. usage names them in the message. */
int kjg_arguments_are(kjg_mechanism* self, const char* method, int argc, godot_variant** argv, const char* types, const char* usage);
/* 0, with a message, if nothing is loaded or built yet; kjg_ensure_mechanism creates an empty one. */
int kjg_has_mechanism(kjg_mechanism* self, const char* method);
int kjg_ensure_mechanism(kjg_mechanism* self, const char* method);
/* An int argument, clamped into int32_t (an index out of range is the library's to refuse). */
int32_t kjg_int_argument(const godot_variant* v);
/* The KJ_UNIT_* of a joint's value (and its drive and limits); 0 for a joint that is not there. */
int kjg_value_unit(kj_mechanism_id id, int32_t joint, int32_t* out_unit);

void kjg_mechanism_release(kjg_mechanism* self);
void kjg_mechanism_free_buffers(kjg_mechanism* self); /* with the instance */
/* The mechanism of another KinematicJointsNative instance (solve_batch), or NULL if it is not one. */
kjg_mechanism* kjg_mechanism_of_object(godot_object* object);

#endif
