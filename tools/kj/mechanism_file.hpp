// Reading a mechanism file into a kj_mechanism_id, and the exit codes the kj command returns.
#pragma once

#include "kinematic_joints/kj.h"

#include <stdexcept>
#include <string>

namespace kjcli {

enum ExitCode : int { kOk = 0, kUsage = 2, kBadFile = 3, kNotConverged = 4 };

// A failure with its exit code and a sentence for stderr.
struct Failure : std::runtime_error {
    Failure(ExitCode c, const std::string& what) : std::runtime_error(what), code(c) {}
    ExitCode code;
};

// Owns a mechanism read from a file: kinematic-joints JSON, MJCF (.xml, .mjcf), URDF or SDFormat.
class LoadedMechanism {
public:
    // keyframe: MJCF only, the <key> to place the bodies at ("" for qpos0).
    explicit LoadedMechanism(const std::string& path, const std::string& keyframe = "");
    ~LoadedMechanism() { kj_mechanism_destroy(id_); }
    LoadedMechanism(const LoadedMechanism&) = delete;
    LoadedMechanism& operator=(const LoadedMechanism&) = delete;
    kj_mechanism_id id() const { return id_; }
    // What the importer could not represent (one line each), for stderr.
    const std::string& notes() const { return notes_; }

private:
    kj_mechanism_id id_ = KJ_NULL_MECHANISM;
    std::string notes_;
};

// Throws Failure(kUsage) naming the call when a kj_* call fails on the command's input.
void check(kj_status status, const std::string& what);
// The validation report, configuration errors and all (they are in its counts and messages).
kj_validation_report validated(kj_mechanism_id m);

}  // namespace kjcli
