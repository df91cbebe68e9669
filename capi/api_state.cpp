// Solving, reading the state back, and validation.
#include "convert.hpp"

#include "../src/assembly/assembler.hpp"
#include "../src/solve/constraint_singularity.hpp"
#include "../src/solve/solver.hpp"

#include <algorithm>

using namespace kj;
using namespace kj::api;

namespace {

// Coordinates in ABI units: angles in degrees, lengths in mm.
int coordinates_in_abi_units(const Mechanism& m, int joint, double out[kMaxJointCoordinates]) {
    const int count = joint_coordinates(m.model(), m.state(), joint, out);
    const JointTypeOps& ops = joint_type_ops(m.model().joints()[joint].spec.type);
    for (int k = 0; k < count; ++k) out[k] *= caller_unit(ops.coordinate[k].quantity);
    return count;
}

double value_in_abi_units(const Mechanism& m, int joint) {
    return joint_value(m.model(), m.state(), joint) * value_unit(m.model().joints()[joint].spec.type);
}

}  // namespace

namespace {

void copy_name(const std::string& name, char* buffer, size_t capacity, size_t* out_needed) {
    if (out_needed) *out_needed = name.size() + 1;
    if (capacity < name.size() + 1) {
        throw ApiError(KJ_ERROR_CAPACITY,
                       "the buffer holds " + std::to_string(capacity) + " bytes, the name needs " + std::to_string(name.size() + 1));
    }
    require_pointer(buffer, "buffer");
    std::memcpy(buffer, name.c_str(), name.size() + 1);
}

const ValidationMessage& message_at(const Entry& e, int32_t index) {
    if (index < 0 || static_cast<size_t>(index) >= e.messages.size()) {
        throw ApiError(KJ_ERROR_OUT_OF_RANGE, "index = " + std::to_string(index) + " but the last validation left " +
                                                  std::to_string(e.messages.size()) + " messages");
    }
    return e.messages[static_cast<size_t>(index)];
}

// A sentence into a fixed array: whole when it fits, else cut before a UTF-8 character (never inside
// one) and marked "...", so that a cut is never silent.
void copy_cut(const std::string& text, char* out, size_t capacity) {
    size_t n = text.size();
    if (n + 1 > capacity) {
        n = capacity - 4;                                                           // room for "..." and the NUL
        while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // text[n] starts a character
        std::memcpy(out, text.data(), n);
        std::memcpy(out + n, "...", 4);
        return;
    }
    std::memcpy(out, text.data(), n);
    out[n] = '\0';
}

void assemble_into(kj_mechanism_id mechanism, const AssemblySettings& settings, kj_assembly_report* out_report) {
    Entry& e = lookup(mechanism);
    const AssemblyReport report = kj::assemble(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces, settings);
    if (!out_report) return;
    kj_assembly_report out{};
    out.closed = report.closed ? 1 : 0;
    out.group_count = report.group_count;
    out.open_group_count = report.open_group_count;
    out.starts = report.starts;
    out.iterations = report.iterations;
    out.unsearched_group_count = report.unsearched_group_count;
    out.residual_mm = report.residual_mm;
    write_output(out_report, out);
}

constexpr int32_t kMostAssemblyStarts = 4096;
constexpr int32_t kMostAssemblyIterations = 1000;
constexpr double kLeastAssemblyWork = 1e3, kMostAssemblyWork = 5e10;

AssemblySettings assembly_settings_of(const kj_assembly_settings* settings) {
    require_initialised(settings, kAssemblySettingsCookie, "settings");
    if (settings->max_starts < 1 || settings->max_starts > kMostAssemblyStarts)
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "settings.max_starts must be in 1 .. 4096, not " + std::to_string(settings->max_starts));
    if (settings->max_iterations < 1 || settings->max_iterations > kMostAssemblyIterations)
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT,
                       "settings.max_iterations must be in 1 .. 1000, not " + std::to_string(settings->max_iterations));
    if (!(settings->work_budget >= kLeastAssemblyWork && settings->work_budget <= kMostAssemblyWork))
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "settings.work_budget must be in 1e3 .. 5e10 multiply-adds");
    AssemblySettings s;
    s.max_starts = settings->max_starts;
    s.max_iterations = settings->max_iterations;
    s.work_budget = settings->work_budget;
    return s;
}

}  // namespace

extern "C" {

KJ_API kj_status kj_body_get_name(kj_mechanism_id mechanism, int32_t body, char* buffer, size_t capacity, size_t* out_needed) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        copy_name(m.model().bodies()[body].name, buffer, capacity, out_needed);
    });
}

KJ_API kj_status kj_joint_get_name(kj_mechanism_id mechanism, int32_t joint, char* buffer, size_t capacity, size_t* out_needed) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        require_joint_index(m, joint);
        copy_name(m.model().joints()[joint].spec.name, buffer, capacity, out_needed);
    });
}

KJ_API kj_status kj_mechanism_solve(kj_mechanism_id mechanism, kj_solve_report* out_report) {
    return guarded(__func__, [&] {
        Entry& e = lookup(mechanism);
        kj::solve(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces);
        if (out_report)
            write_output(out_report,
                         to_abi_report(solve_report_singularity(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces)));
    });
}

KJ_API kj_status kj_mechanism_assemble(kj_mechanism_id mechanism, kj_assembly_report* out_report) {
    return guarded(__func__, [&] { assemble_into(mechanism, AssemblySettings{}, out_report); });
}

KJ_API kj_status kj_assembly_settings_init(kj_assembly_settings* settings, uint32_t struct_size) {
    return guarded(__func__, [&] {
        require_struct_size(settings, struct_size, "settings");
        const AssemblySettings d;
        std::memset(settings, 0, sizeof *settings);
        settings->struct_size = sizeof *settings;
        settings->internal_cookie = kAssemblySettingsCookie;
        settings->max_starts = d.max_starts;
        settings->max_iterations = d.max_iterations;
        settings->work_budget = d.work_budget;
    });
}

KJ_API kj_status kj_mechanism_assemble_with_settings(kj_mechanism_id mechanism, const kj_assembly_settings* settings,
                                                     kj_assembly_report* out_report) {
    return guarded(__func__, [&] { assemble_into(mechanism, assembly_settings_of(settings), out_report); });
}

KJ_API kj_status kj_mechanism_get_solve_report(kj_mechanism_id mechanism, kj_solve_report* out_report) {
    return guarded(__func__, [&] {
        require_pointer(out_report, "out_report");
        Entry& e = lookup(mechanism);
        write_output(out_report, to_abi_report(solve_report_singularity(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces)));
    });
}

KJ_API kj_status kj_mechanism_body_count(kj_mechanism_id mechanism, int32_t* out_count) {
    return guarded(__func__, [&] {
        require_pointer(out_count, "out_count");
        *out_count = static_cast<int32_t>(lookup(mechanism).mechanism.model().bodies().size());
    });
}

KJ_API kj_status kj_mechanism_joint_count(kj_mechanism_id mechanism, int32_t* out_count) {
    return guarded(__func__, [&] {
        require_pointer(out_count, "out_count");
        *out_count = static_cast<int32_t>(lookup(mechanism).mechanism.model().joints().size());
    });
}

KJ_API kj_status kj_body_get_pose(kj_mechanism_id mechanism, int32_t body, kj_pose* out_pose) {
    return guarded(__func__, [&] {
        require_pointer(out_pose, "out_pose");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_body_index(m, body);
        *out_pose = to_abi(m.state().poses()[body]);
    });
}

KJ_API kj_status kj_body_set_pose(kj_mechanism_id mechanism, int32_t body, const kj_pose* pose) {
    return guarded(__func__, [&] {
        require_pointer(pose, "pose");
        lookup(mechanism).mechanism.set_body_pose(body, to_core(*pose));
    });
}

KJ_API kj_status kj_body_set_fixed(kj_mechanism_id mechanism, int32_t body, int32_t fixed) {
    return guarded(__func__, [&] { lookup(mechanism).mechanism.set_body_fixed(body, fixed != 0); });
}

KJ_API kj_status kj_mechanism_get_body_poses(kj_mechanism_id mechanism, kj_pose* poses, int32_t capacity, int32_t* out_count) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        const size_t count = m.model().bodies().size();
        if (out_count) *out_count = static_cast<int32_t>(count);
        if (poses == nullptr) {
            require_pointer(out_count, "out_count (poses is NULL, so only the count can be returned)");
            return;
        }
        require_capacity(capacity, count, "poses");
        for (size_t b = 0; b < count; ++b) poses[b] = to_abi(m.state().poses()[b]);
    });
}

KJ_API kj_status kj_joint_get_value(kj_mechanism_id mechanism, int32_t joint, double* out_value) {
    return guarded(__func__, [&] {
        require_pointer(out_value, "out_value");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_joint_index(m, joint);
        *out_value = value_in_abi_units(m, joint);
    });
}

KJ_API kj_status kj_joint_get_coordinates(kj_mechanism_id mechanism, int32_t joint, double* out_values, int32_t capacity,
                                          int32_t* out_count) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        require_joint_index(m, joint);
        double c[kMaxJointCoordinates];
        const int count = coordinates_in_abi_units(m, joint, c);
        if (out_count) *out_count = count;
        if (out_values == nullptr) {
            require_pointer(out_count, "out_count (out_values is NULL, so only the count can be returned)");
            return;
        }
        require_capacity(capacity, static_cast<size_t>(count), "out_values");
        std::copy(c, c + count, out_values);
    });
}

KJ_API kj_status kj_mechanism_get_joint_values(kj_mechanism_id mechanism, double* values, int32_t capacity, int32_t* out_count) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        const size_t count = m.model().joints().size();
        if (out_count) *out_count = static_cast<int32_t>(count);
        if (values == nullptr) {
            require_pointer(out_count, "out_count (values is NULL, so only the count can be returned)");
            return;
        }
        require_capacity(capacity, count, "values");
        for (size_t j = 0; j < count; ++j) values[j] = value_in_abi_units(m, static_cast<int>(j));
    });
}

KJ_API kj_status kj_joint_get_state(kj_mechanism_id mechanism, int32_t joint, kj_joint_state* out_state) {
    return guarded(__func__, [&] {
        require_pointer(out_state, "out_state");
        const Mechanism& m = lookup(mechanism).mechanism;
        require_joint_index(m, joint);
        const Joint& j = m.model().joints()[joint];
        const double unit = value_unit(j.spec.type);
        kj_joint_state s{};
        s.type = static_cast<int32_t>(j.spec.type);
        const JointState& state = m.state().joint_states()[joint];
        s.driven = state.driven ? 1 : 0;
        s.drive_clamped = state.drive_clamped ? 1 : 0;
        s.limit_active = state.limit_active ? 1 : 0;
        s.value = value_in_abi_units(m, joint);
        s.drive_request = state.drive_request_as_given;
        s.drive_target = state.drive_target * unit;
        // The struct holds the first three (point-on-line, point-in-plane and distance joints have more).
        double c[kMaxJointCoordinates];
        s.coordinate_count = coordinates_in_abi_units(m, joint, c);
        std::copy(c, c + std::min(s.coordinate_count, 3), s.coordinates);
        write_output(out_state, s);
    });
}

KJ_API kj_status kj_mechanism_validate(kj_mechanism_id mechanism, kj_validation_report* out_report) {
    return guarded(__func__, [&] {
        Entry& e = lookup(mechanism);
        ValidationReport r = validate(e.mechanism.model(), e.mechanism.mutable_state(), e.workspaces);
        kj_validation_report out{};
        out.body_count = r.body_count;
        out.moving_body_count = r.moving_body_count;
        out.joint_count = r.joint_count;
        out.drive_count = r.drive_count;
        out.loop_count = r.loop_count;
        out.grubler_dof = r.grubler_dof;
        out.mobility = r.mobility;
        out.redundant_constraints = r.redundant_constraints;
        out.undriven_dof = r.undriven_dof;
        out.message_count = static_cast<int32_t>(r.messages.size());
        out.error_count = r.error_count;
        out.warning_count = r.warning_count;
        e.messages = std::move(r.messages);
        if (out_report) write_output(out_report, out);
        if (out.error_count > 0) {
            const auto first = std::find_if(e.messages.begin(), e.messages.end(),
                                            [](const ValidationMessage& m) { return m.severity == Severity::Error; });
            throw ApiError(KJ_ERROR_VALIDATION, std::to_string(out.error_count) + " configuration error" +
                                                    (out.error_count > 1 ? "s" : "") + ", the first: " + first->text);
        }
    });
}

KJ_API kj_status kj_mechanism_get_message(kj_mechanism_id mechanism, int32_t index, kj_message* out_message) {
    return guarded(__func__, [&] {
        require_pointer(out_message, "out_message");
        const Entry& e = lookup(mechanism);
        const ValidationMessage& msg = message_at(e, index);
        kj_message out{};
        out.code = static_cast<int32_t>(msg.code);
        out.severity = static_cast<int32_t>(msg.severity);
        out.body = msg.body;
        out.joint = msg.joint;
        copy_cut(msg.text, out.text, sizeof out.text);
        write_output(out_message, out);
    });
}

KJ_API kj_status kj_mechanism_get_message_text(kj_mechanism_id mechanism, int32_t index, char* buffer, size_t capacity,
                                               size_t* out_needed) {
    return guarded(__func__, [&] { copy_name(message_at(lookup(mechanism), index).text, buffer, capacity, out_needed); });
}

}  // extern "C"
