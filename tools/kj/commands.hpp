// The kj subcommands, each on the C ABI alone.
#pragma once

#include <string>
#include <vector>

namespace kjcli {

// keyframe: for MJCF files, the <key> to start from ("" for the model's initial configuration).
int validate(const std::string& path, const std::string& keyframe, bool json);
// drives: NAME=VALUE (deg or mm)
int solve(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drives, bool json);
// drive: NAME=FROM:TO:STEP; format: "table", "csv" or "json"
int sweep(const std::string& path, const std::string& keyframe, const std::string& drive, const std::string& format);
int convert(const std::string& in, const std::string& out);

}  // namespace kjcli
