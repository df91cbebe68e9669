#include "sdformat_import.hpp"

#include "file_limits.hpp"

#include "format_error.hpp"

#include <mutex>
#include <string>

#if defined(_WIN32)

namespace kj::formats {

// libsdformat is built for Linux only; a Windows user converts the file there (kj convert).
std::string import_sdformat(std::string_view text, kj_mechanism_id) {
    check_sdformat_text(text);
    throw FormatError(KJ_ERROR_INVALID_STATE,
                      "SDFormat import is not in this build (it needs libsdformat, which the Linux builds load as a plugin): "
                      "convert the file to kinematic-joints JSON with 'kj convert' on Linux");
}

}  // namespace kj::formats

#else

#include <dlfcn.h>

namespace kj::formats {

namespace {

using PluginImport = kj_status (*)(const char*, size_t, kj_mechanism_id, char*, size_t);

constexpr const char* kPluginFile = "libkinematic_joints_sdformat.so";

struct Plugin {
    PluginImport import = nullptr;
    std::string problem;  // why it could not be loaded
};

// The plugin sits next to this library; it is loaded once and never unloaded.
const Plugin& plugin() {
    static Plugin loaded;
    static std::once_flag once;
    std::call_once(once, [] {
        Dl_info self{};
        std::string directory;
        if (dladdr(reinterpret_cast<void*>(&plugin), &self) && self.dli_fname) {
            directory = self.dli_fname;
            const size_t slash = directory.find_last_of('/');
            directory = slash == std::string::npos ? "" : directory.substr(0, slash + 1);
        }
        const std::string path = directory + kPluginFile;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            loaded.problem = "SDFormat import needs " + path + " (built when libsdformat-dev is installed): " + (why ? why : "not found");
            return;
        }
        loaded.import = reinterpret_cast<PluginImport>(dlsym(handle, "kj_sdformat_plugin_import"));
        if (!loaded.import) loaded.problem = path + " has no kj_sdformat_plugin_import";
    });
    return loaded;
}

}  // namespace

std::string import_sdformat(std::string_view text, kj_mechanism_id mechanism) {
    check_sdformat_text(text);
    const Plugin& p = plugin();
    if (!p.import) throw FormatError(KJ_ERROR_INVALID_STATE, p.problem);
    std::string message(4096, '\0');
    const kj_status status = p.import(text.data(), text.size(), mechanism, message.data(), message.size());
    message.resize(message.find('\0'));
    if (status != KJ_OK) throw FormatError(status, message);
    return message;
}

}  // namespace kj::formats

#endif
