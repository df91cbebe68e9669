/* The GDNative entry points: Godot calls godot_gdnative_init when it loads the library through the
 * addon's .gdnlib, then godot_nativescript_init to learn the class KinematicJointsNative. */
#include <stdlib.h>
#include <string.h>

#include "method_support.h"

#define KJG_CLASS "KinematicJointsNative"

/* GDN_EXPORT is empty off Windows, where the library's other symbols are hidden. */
#if defined(_WIN32)
#define KJG_EXPORT GDN_EXPORT
#else
#define KJG_EXPORT __attribute__((visibility("default")))
#endif

static void* create_instance(godot_object* instance, void* method_data) {
    (void)instance;
    (void)method_data;
    kjg_mechanism* self = (kjg_mechanism*)calloc(1, sizeof *self);
    if (self) self->magic = KJG_MECHANISM_MAGIC;
    return self;
}

static void destroy_instance(godot_object* instance, void* method_data, void* user_data) {
    (void)instance;
    (void)method_data;
    kjg_mechanism* self = (kjg_mechanism*)user_data;
    if (!self) return;
    kjg_mechanism_release(self);
    kjg_mechanism_free_buffers(self);
    self->magic = 0;
    free(self);
}

static godot_variant call_method(godot_object* instance, void* method_data, void* user_data, int argc, godot_variant** argv) {
    (void)instance;
    const kjg_method_entry* entry = (const kjg_method_entry*)method_data;
    kjg_mechanism* self = (kjg_mechanism*)user_data;
    if (!self) {
        kjg_api->godot_print_error("KinematicJointsNative: the instance could not be allocated", entry->name, __FILE__, __LINE__);
        return kjg_variant_nil();
    }
    return entry->method(self, argc, argv);
}

KJG_EXPORT void godot_gdnative_init(godot_gdnative_init_options* options) {
    kjg_api = options->api_struct;
    for (unsigned i = 0; i < kjg_api->num_extensions; ++i) {
        if (kjg_api->extensions[i]->type == GDNATIVE_EXT_NATIVESCRIPT)
            kjg_nativescript_api = (const godot_gdnative_ext_nativescript_api_struct*)kjg_api->extensions[i];
    }
    kjg_find_core_extensions();
    /* The library and the headers it was built against must agree on every struct it passes. */
    if (kj_check_abi(KJ_ABI_VERSION) != KJ_OK)
        kjg_api->godot_print_error(kj_last_error_message(), "godot_gdnative_init", __FILE__, __LINE__);
}

KJG_EXPORT void godot_gdnative_terminate(godot_gdnative_terminate_options* options) {
    (void)options;
    kjg_api = NULL;
    kjg_nativescript_api = NULL;
}

KJG_EXPORT void godot_nativescript_init(void* handle) {
    if (!kjg_nativescript_api) return;
    godot_instance_create_func create = {NULL, NULL, NULL};
    create.create_func = &create_instance;
    godot_instance_destroy_func destroy = {NULL, NULL, NULL};
    destroy.destroy_func = &destroy_instance;
    /* A tool class: the editor plugin (Validate) calls it in the editor too. */
    kjg_nativescript_api->godot_nativescript_register_tool_class(handle, KJG_CLASS, "Reference", create, destroy);
    const kjg_method_entry* tables[] = {kjg_build_methods, kjg_solve_methods, kjg_read_methods, kjg_node_methods};
    for (size_t t = 0; t < sizeof tables / sizeof tables[0]; ++t) {
        for (const kjg_method_entry* entry = tables[t]; entry->name; ++entry) {
            godot_instance_method method = {NULL, NULL, NULL};
            method.method = &call_method;
            method.method_data = (void*)entry;
            godot_method_attributes attributes = {GODOT_METHOD_RPC_MODE_DISABLED};
            kjg_nativescript_api->godot_nativescript_register_method(handle, KJG_CLASS, entry->name, attributes, method);
        }
    }
}
