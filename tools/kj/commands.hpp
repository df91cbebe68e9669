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
// drives: NAME=VALUE (deg or mm); undrive: joints whose file drive is cleared first.
int solve(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives,
          const std::vector<std::string>& undrive, const StartOptions& start, bool json);
// What a sweep prints for each step.
struct SweepOutput {
    std::string format = "table";  // "table", "csv", "json" (JSON Lines: one object per step) or "document" (one JSON document)
    bool joints = false;           // joint values (always in csv and JSON)
    bool bodies = false;           // body poses
    // The joints' rates (and with `bodies` the bodies' velocities) for the swept drives moving one
    // STEP per second, held drives still.
    bool velocities = false;
};

// drives: NAME=FROM:TO:STEP (swept together, the same number of steps each) or NAME=VALUE (held);
// undrive: joints whose file drive is cleared first.
int sweep(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives,
          const std::vector<std::string>& undrive, const StartOptions& start, const SweepOutput& what);
// OUT must be .json; what the importer could not carry fails the conversion unless `lossy`.
int convert(const std::string& in, const std::string& out, bool lossy);
// Bodies and joints with their names, types, coordinates, limits and drives.
int info(const std::string& path, const std::string& keyframe);

}  // namespace kjcli
