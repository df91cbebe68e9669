#include "mechanism_file.hpp"

#include <fstream>
#include <sstream>

namespace kjcli {

LoadedMechanism::LoadedMechanism(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Failure(kBadFile, path + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    const std::string content = text.str();
    const std::string extension = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
    using Reader = kj_status (*)(const char*, size_t, kj_mechanism_id*, char*, size_t);
    Reader reader = nullptr;
    if (extension == ".json") reader = kj_mechanism_load_json;
    else if (extension == ".xml" || extension == ".mjcf") {
        reader = [](const char* t, size_t n, kj_mechanism_id* id, char* b, size_t c) { return kj_mechanism_import_mjcf(t, n, nullptr, id, b, c); };
    }
    else if (extension == ".urdf") reader = kj_mechanism_import_urdf;
    else if (extension == ".sdf") reader = kj_mechanism_import_sdformat;
    else throw Failure(kBadFile, path + ": unknown format (.json, .xml or .mjcf for MJCF, .urdf, .sdf)");
    char message[4096];
    if (reader(content.data(), content.size(), &id_, message, sizeof message) != KJ_OK) throw Failure(kBadFile, path + ": " + message);
    notes_ = message;
}

void check(kj_status status, const std::string& what) {
    if (status != KJ_OK) throw Failure(kUsage, what + ": " + kj_last_error_message());
}

}  // namespace kjcli
