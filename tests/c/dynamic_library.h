/* Loading a shared library at run time as an engine does: dlopen/dlsym on POSIX systems,
 * LoadLibrary/GetProcAddress on Windows, behind one small interface for the loader harness. */
#ifndef KJ_TEST_DYNAMIC_LIBRARY_H
#define KJ_TEST_DYNAMIC_LIBRARY_H

#include <stdio.h>
#include <string.h>

#if defined(_WIN32)
#include <windows.h>

typedef HMODULE library_handle;

static library_handle library_open(const char* path) { return LoadLibraryA(path); }

static void* library_symbol(library_handle library, const char* name) {
    FARPROC symbol = GetProcAddress(library, name);
    void* address;
    memcpy(&address, &symbol, sizeof address);
    return address;
}

static void library_close(library_handle library) { FreeLibrary(library); }

/* The reason of the last failure, as text (a Windows error code). */
static const char* library_error(void) {
    static char text[64];
    snprintf(text, sizeof text, "Windows error %lu", (unsigned long)GetLastError());
    return text;
}

#else
#include <dlfcn.h>

typedef void* library_handle;

static library_handle library_open(const char* path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void* library_symbol(library_handle library, const char* name) { return dlsym(library, name); }
static void library_close(library_handle library) { dlclose(library); }

static const char* library_error(void) {
    const char* why = dlerror();
    return why ? why : "unknown";
}

#endif

#endif
