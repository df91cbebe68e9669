// What the kj subcommands share: names, numbers, the report as JSON, and the first solve.
#pragma once

#include "commands.hpp"
#include "mechanism_file.hpp"

#include <string>
#include <vector>

namespace kjcli {

const char* joint_type_name(int32_t type);
// "deg" or "mm": the unit of a joint type's value, its one-coordinate drive and limits, as the
// library's joint table gives it (kj_joint_type_get_info).
const char* value_unit_name(int32_t type);
// A body's or joint's name, or body_N / joint_N for an unnamed one.
std::string name_of(kj_mechanism_id m, int32_t index, bool joint);
std::vector<std::string> joint_names(kj_mechanism_id m);
// The joint so named; else Failure(kUsage) with the closest name and the list.
int32_t joint_named(kj_mechanism_id m, const std::string& name);
// What a --drive or --undrive names: a joint, or one coordinate of a cylindrical or planar joint as
// NAME.COORDINATE (telescope.slide, table.x). coordinate -1: the joint's value.
struct DriveTarget {
    std::string name;
    int32_t joint = -1;
    int32_t coordinate = -1;
};
// Failure(kUsage) for an unknown joint or coordinate, and for a joint with several coordinates
// named alone (the sentence lists them as NAME.COORDINATE).
DriveTarget drive_target_named(kj_mechanism_id m, const std::string& name);
void set_drive(kj_mechanism_id m, const DriveTarget& target, double value, const std::string& what);
// The target's drive request and clamped target; true when it was clamped.
bool drive_clamped(kj_mechanism_id m, const DriveTarget& target, double* clamped_to);
// JSON string literal for a name (UTF-8; quotes, backslashes and controls escaped).
std::string quoted(const std::string& text);
std::string number_text(double value);  // %g
// A finite number, or Failure(kUsage) naming `what`.
double number(const std::string& text, const std::string& what);
int32_t count_of(kj_mechanism_id m, bool joints);
// A drive beyond the limits is never shown as met: "driven, clamped to 75 (asked 90)".
std::string clamp_note(const kj_joint_state& s);
std::string report_json(const kj_solve_report& r);
// "largest errors: joints 1.1e-14 mm, 0 deg; drives 0 mm, 13 deg": each residual in its own unit.
std::string residuals_text(const kj_solve_report& r);
// A validation message's whole sentence (kj_message's text is cut at 255 bytes).
std::string message_text(kj_mechanism_id m, int32_t index);
// --undrive: each named joint's drive cleared.
void clear_drives(kj_mechanism_id m, const std::vector<std::string>& names);
// One solve, its report at today's size.
kj_solve_report solve(kj_mechanism_id m);
void apply_tolerance(kj_mechanism_id m, const StartOptions& start);
// The first solve. A file whose pose does not close (an imported tree with open loop joints) cannot
// be solved from where it is: then it is assembled, its branch chosen by the limits, and solved again.
kj_solve_report first_solve(kj_mechanism_id m, const StartOptions& start);

}  // namespace kjcli
