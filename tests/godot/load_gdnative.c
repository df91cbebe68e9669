/* The Godot addon's GDNative library on every platform the plugins are built for: it loads the way
 * Godot loads it (dlopen, or LoadLibrary on Windows, by path), which finds the kinematic_joints
 * library beside it, and has the three entry points Godot looks up. Godot itself runs only on the
 * Linux x86_64 host (tests/godot/run_tests.sh); under Wine and qemu this is what can be checked.
 * Usage: kj_godot_load_test GDNATIVE_LIBRARY */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>

#include "../c/dynamic_library.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: kj_godot_load_test GDNATIVE_LIBRARY\n");
        return 2;
    }
    library_handle library = library_open(argv[1]);
    if (!library) {
        fprintf(stderr, "FAIL: %s does not load: %s\n", argv[1], library_error());
        return 1;
    }
    const char* entry_points[] = {"godot_gdnative_init", "godot_gdnative_terminate", "godot_nativescript_init"};
    for (size_t i = 0; i < sizeof entry_points / sizeof entry_points[0]; ++i) {
        if (!library_symbol(library, entry_points[i])) {
            fprintf(stderr, "FAIL: %s lacks %s\n", argv[1], entry_points[i]);
            return 1;
        }
    }
    /* Godot never calls anything else by name: nothing else may be exported. */
    if (library_symbol(library, "kjg_mechanism_methods") || library_symbol(library, "kjg_api")) {
        fprintf(stderr, "FAIL: %s exports its internals\n", argv[1]);
        return 1;
    }
    library_close(library);
    printf("ok: %s loads, with its three GDNative entry points\n", argv[1]);
    return 0;
}
