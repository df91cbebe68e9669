// The kj subcommands, each on the C ABI alone.
#pragma once

#include <string>
#include <vector>

namespace kjcli {

// How the first solve of `solve` and `sweep` starts.
struct StartOptions {
    bool assemble = false;      // assemble before the first solve (a file whose loops are open)
    double tolerance_mm = 0.0;  // > 0: the solver's tolerance instead of the file's
};

// keyframe: for MJCF files, the <key> to start from ("" for the model's initial configuration).
int validate(const std::string& path, const std::string& keyframe, bool json);
// drives: NAME=VALUE (deg or mm)
int solve(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives, const StartOptions& start,
          bool json);
// drive: NAME=FROM:TO:STEP; format: "table", "csv" or "json"
int sweep(const std::string& path, const std::string& keyframe, const std::string& drive, const StartOptions& start,
          const std::string& format);
// OUT must be .json; what the importer could not carry fails the conversion unless `lossy`.
int convert(const std::string& in, const std::string& out, bool lossy);
// Bodies and joints with their names, types, coordinates, limits and drives.
int info(const std::string& path, const std::string& keyframe);

}  // namespace kjcli
