// kj: validate, solve, sweep and convert mechanism files from a shell. Exit codes: 0 done,
// 2 usage error, 3 bad file, 4 a solve that did not converge.
#include "commands.hpp"
#include "mechanism_file.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace {
const char* const kFileHelp = "mechanism file: .json, MJCF (.xml, .mjcf), .urdf or .sdf";
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"kj: closed kinematic chains from a shell (kinematic-joints " + std::string(kj_version_string()) + ")"};
    app.require_subcommand(1);
    std::string file, output, drive, keyframe;
    std::vector<std::string> drives;
    bool json = false, csv = false;
    kjcli::StartOptions start;
    const auto start_options = [&](CLI::App* command) {
        command->add_flag("--assemble", start.assemble,
                          "assemble before the first solve: close open loops on the branch the limits allow (done anyway when the "
                          "first solve fails)");
        command->add_option("--tolerance", start.tolerance_mm, "largest constraint error accepted, mm (default: the file's, else 1e-10)")
            ->check(CLI::PositiveNumber);
    };

    CLI::App* validate = app.add_subcommand("validate", "Print the validation report: counts, loops, mobility, messages");
    validate->add_option("FILE", file, kFileHelp)->required();
    validate->add_flag("--json", json, "one JSON object instead of a table");
    validate->add_option("--keyframe", keyframe, "MJCF: start from this <key>");

    CLI::App* solve = app.add_subcommand("solve", "Set drives, solve once, print poses, joint values and the report");
    solve->add_option("FILE", file, kFileHelp)->required();
    solve->add_option("--drive", drives, "NAME=VALUE, degrees or mm; repeatable");
    solve->add_flag("--json", json, "one JSON object instead of tables");
    solve->add_option("--keyframe", keyframe, "MJCF: start from this <key>");
    start_options(solve);

    CLI::App* sweep = app.add_subcommand("sweep", "Drive one joint along FROM:TO:STEP, solving every step");
    sweep->add_option("FILE", file, kFileHelp)->required();
    sweep->add_option("--drive", drive, "NAME=FROM:TO:STEP, degrees or mm")->required();
    auto* csv_flag = sweep->add_flag("--csv", csv, "comma-separated values, one row per step");
    sweep->add_flag("--json", json, "one JSON object per step")->excludes(csv_flag);
    sweep->add_option("--keyframe", keyframe, "MJCF: start from this <key>");
    start_options(sweep);

    CLI::App* convert = app.add_subcommand("convert", "Write any supported mechanism file as kinematic-joints JSON");
    convert->add_option("IN", file, "mechanism file")->required();
    convert->add_option("OUT", output, "JSON file to write")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kjcli::kOk : kjcli::kUsage;
    }
    try {
        if (*validate) return kjcli::validate(file, keyframe, json);
        if (*solve) return kjcli::solve(file, keyframe, drives, start, json);
        if (*sweep) return kjcli::sweep(file, keyframe, drive, start, csv ? "csv" : json ? "json" : "table");
        return kjcli::convert(file, output);
    } catch (const kjcli::Failure& f) {
        std::fprintf(stderr, "kj: %s\n", f.what());
        return f.code;
    }
}
