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
    const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
    if (!json) throw Failure(kBadFile, path + ": only the kinematic-joints JSON format (.json) is read so far");
    char error[1024];
    if (kj_mechanism_load_json(content.data(), content.size(), &id_, error, sizeof error) != KJ_OK) {
        throw Failure(kBadFile, path + ": " + error);
    }
}

void check(kj_status status, const std::string& what) {
    if (status != KJ_OK) throw Failure(kUsage, what + ": " + kj_last_error_message());
}

}  // namespace kjcli
