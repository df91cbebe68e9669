/* The Godot addon's GDNative library on every platform the plugins are built for: it loads the way
 * Godot 3.2 loads it (dlopen by path; on Windows LoadLibraryExW with the library's own folder added by
 * AddDllDirectory), which finds the kinematic_joints library beside it, and has the three entry
 * points Godot looks up. Godot itself runs only on the
 * Linux x86_64 host (tests/godot/run_tests.sh); under Wine and qemu this is what can be checked.
 * Usage: kj_godot_load_test GDNATIVE_LIBRARY */
#define _POSIX_C_SOURCE 200809L
#if defined(_WIN32) && !defined(_WIN32_WINNT)
#define _WIN32_WINNT 0x0602 /* AddDllDirectory, as Godot calls it */
#endif
#include <stdio.h>

#include "../c/dynamic_library.h"

#if defined(_WIN32)
/* As Godot's OS_Windows::open_dynamic_library with p_also_set_library_path. */
static library_handle open_as_godot(const char* path) {
    wchar_t wide[4096], folder[4096];
    if (!MultiByteToWideChar(CP_UTF8, 0, path, -1, wide, 4096)) return NULL;
    wcscpy(folder, wide);
    wchar_t* slash = wcsrchr(folder, L'/');
    wchar_t* backslash = wcsrchr(folder, L'\\');
    if (backslash > slash) slash = backslash;
    if (slash) *slash = L'\0';
    DLL_DIRECTORY_COOKIE cookie = AddDllDirectory(folder);
    library_handle library = LoadLibraryExW(wide, NULL, LOAD_LIBRARY_SEARCH_DEFAULT_DIRS);
    if (cookie) RemoveDllDirectory(cookie);
    (void)library_open; /* the harness's plain LoadLibraryA is not how Godot loads */
    return library;
}
#else
static library_handle open_as_godot(const char* path) { return library_open(path); }
#endif

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: kj_godot_load_test GDNATIVE_LIBRARY\n");
        return 2;
    }
    library_handle library = open_as_godot(argv[1]);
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
