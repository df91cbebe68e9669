// kj: validate, solve, sweep and convert mechanism files from a shell. Exit codes: 0 done,
// 2 usage error, 3 bad file, 4 a solve that did not converge.
#include "commands.hpp"
#include "mechanism_file.hpp"
#include "suggest.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace {

const char* const kFileHelp = "mechanism file: .json, MJCF (.xml, .mjcf), .urdf or .sdf";

// A first word that is no command: said with the closest command, before CLI11's generic message.
bool refuse_unknown_command(const CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return false;
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) commands.push_back(sub->get_name());
    if (std::find(commands.begin(), commands.end(), argv[1]) != commands.end()) return false;
    std::fprintf(stderr, "kj: '%s' is not a kj command%s (the commands: %s)\n", argv[1], kjcli::did_you_mean(argv[1], commands).c_str(),
                 kjcli::listed(commands).c_str());
    return true;
}

// Options the chosen command does not have, each with the closest one it does.
bool refuse_unknown_options(const CLI::App& app, int argc, char** argv) {
    const CLI::App* command = nullptr;
    for (const CLI::App* sub : app.get_subcommands()) command = sub;
    if (command == nullptr) return false;
    std::vector<std::string> known;
    for (const CLI::App* scope : {&app, command}) {
        for (const CLI::Option* option : scope->get_options()) {
            for (const std::string& name : option->get_lnames()) known.push_back("--" + name);
        }
    }
    bool refused = false;
    for (int k = 2; k < argc; ++k) {
        const std::string word(argv[k], std::strcspn(argv[k], "="));
        if (word.rfind("--", 0) != 0 || std::find(known.begin(), known.end(), word) != known.end()) continue;
        std::fprintf(stderr, "kj %s: no option '%s'%s (see kj %s --help)\n", command->get_name().c_str(), word.c_str(),
                     kjcli::did_you_mean(word, known).c_str(), command->get_name().c_str());
        refused = true;
    }
    return refused;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"kj: closed kinematic chains from a shell (kinematic-joints " + std::string(kj_version_string()) + ")"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "kj " + std::string(kj_version_string()) + " (kinematic-joints library " + kj_version_string() +
                                          ", ABI " + std::to_string(KJ_ABI_VERSION) + ")");
    std::string file, output, keyframe;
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
    std::vector<std::string> undrive;
    solve->add_option("--undrive", undrive, "NAME: clear the drive the file sets on this joint; repeatable");
    solve->add_flag("--json", json, "one JSON object instead of tables");
    solve->add_option("--keyframe", keyframe, "MJCF: start from this <key>");
    start_options(solve);

    CLI::App* sweep = app.add_subcommand("sweep", "Drive joints along FROM:TO:STEP together, solving every step");
    std::vector<std::string> sweep_drives;
    bool json_document = false;
    kjcli::SweepOutput what;
    sweep->add_option("FILE", file, kFileHelp)->required();
    sweep->add_option("--drive", sweep_drives, "NAME=FROM:TO:STEP (swept) or NAME=VALUE (held), degrees or mm; repeatable")->required();
    sweep->add_option("--undrive", undrive, "NAME: clear the drive the file sets on this joint; repeatable");
    sweep->add_flag("--joints", what.joints, "print the joint values of each step (csv and JSON always do)");
    sweep->add_flag("--bodies", what.bodies, "print the body poses of each step");
    sweep->add_flag("--velocities", what.velocities,
                    "print each drivable joint's rate (and with --bodies each body's velocity) for the swept drives moving one STEP per "
                    "second");
    auto* csv_flag = sweep->add_flag("--csv", csv, "comma-separated values, one row per step");
    auto* json_flag = sweep->add_flag("--json", json, "JSON Lines: one JSON object per line and step (--json-document for one document)");
    json_flag->excludes(csv_flag);
    sweep->add_flag("--json-document", json_document, "one JSON document: {\"steps\": [...]}")->excludes(csv_flag)->excludes(json_flag);
    sweep->add_option("--keyframe", keyframe, "MJCF: start from this <key>");
    start_options(sweep);

    CLI::App* info = app.add_subcommand("info", "List the bodies and joints: names, types, coordinates, limits, drives");
    info->add_option("FILE", file, kFileHelp)->required();
    info->add_option("--keyframe", keyframe, "MJCF: start from this <key>");

    CLI::App* convert = app.add_subcommand("convert",
                                           "Write any supported mechanism file as kinematic-joints JSON, refusing to drop "
                                           "what it cannot carry unless --lossy");
    convert->add_option("IN", file, "mechanism file")->required();
    convert->add_option("OUT", output, "JSON file to write (.json)")->required();
    bool lossy = false;
    convert->add_flag("--lossy", lossy, "write the file even when the importer could not carry everything (its notes are printed)");

    if (refuse_unknown_command(app, argc, argv)) return kjcli::kUsage;
    try {
        app.parse(argc, argv);
    } catch (const CLI::ExtrasError& e) {
        if (refuse_unknown_options(app, argc, argv)) return kjcli::kUsage;
        app.exit(e);
        return kjcli::kUsage;
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kjcli::kOk : kjcli::kUsage;
    }
    try {
        if (*validate) return kjcli::validate(file, keyframe, json);
        if (*solve) return kjcli::solve(file, keyframe, drives, undrive, start, json);
        if (*sweep) {
            what.format = csv ? "csv" : json ? "json" : json_document ? "document" : "table";
            what.joints = what.joints || what.format != "table";
            return kjcli::sweep(file, keyframe, sweep_drives, undrive, start, what);
        }
        if (*info) return kjcli::info(file, keyframe);
        return kjcli::convert(file, output, lossy);
    } catch (const kjcli::Failure& f) {
        std::fprintf(stderr, "kj: %s\n", f.what());
        return f.code;
    }
}
