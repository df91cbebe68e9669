#include "mechanism_file.hpp"

#include <fstream>
#include <sstream>

namespace kjcli {

LoadedMechanism::LoadedMechanism(const std::string& path, const std::string& keyframe) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Failure(kBadFile, path + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    const std::string content = text.str();
    const std::string extension = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
    const bool mjcf = extension == ".xml" || extension == ".mjcf";
    if (!keyframe.empty() && !mjcf) throw Failure(kUsage, "--keyframe applies to MJCF files only");
    char message[4096];
    kj_status status = KJ_OK;
    if (extension == ".json")
        status = kj_mechanism_load_json(content.data(), content.size(), &id_, message, sizeof message);
    else if (mjcf)
        status = kj_mechanism_import_mjcf(content.data(), content.size(), keyframe.empty() ? nullptr : keyframe.c_str(), &id_, message,
                                          sizeof message);
    else if (extension == ".urdf")
        status = kj_mechanism_import_urdf(content.data(), content.size(), &id_, message, sizeof message);
    else if (extension == ".sdf")
        status = kj_mechanism_import_sdformat(content.data(), content.size(), &id_, message, sizeof message);
    else
        throw Failure(kBadFile, path + ": unknown format (.json, .xml or .mjcf for MJCF, .urdf, .sdf)");
    if (status != KJ_OK) throw Failure(kBadFile, path + ": " + message);
    notes_ = message;
}

void check(kj_status status, const std::string& what) {
    if (status != KJ_OK) throw Failure(kUsage, what + ": " + kj_last_error_message());
}

kj_validation_report validated(kj_mechanism_id m) {
    kj_validation_report r{};
    r.struct_size = sizeof r;
    const kj_status status = kj_mechanism_validate(m, &r);
    if (status != KJ_ERROR_VALIDATION) check(status, "validate");
    return r;
}

}  // namespace kjcli
