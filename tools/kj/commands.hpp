// The kj subcommands, each on the C ABI alone.
#pragma once

#include <string>
#include <vector>

namespace kjcli {

int validate(const std::string& path, bool json);
// drives: NAME=VALUE (deg or mm)
int solve(const std::string& path, const std::vector<std::string>& drives, bool json);
// drive: NAME=FROM:TO:STEP; format: "table", "csv" or "json"
int sweep(const std::string& path, const std::string& drive, const std::string& format);
int convert(const std::string& in, const std::string& out);

}  // namespace kjcli
