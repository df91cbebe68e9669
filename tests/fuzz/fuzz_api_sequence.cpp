// Fuzz target: call sequences over the whole C ABI, decoded from bytes, on the example mechanisms and on
// mechanisms built call by call. After every call it checks the ABI's contract:
// - a failed call sets a non-empty message and leaves the mechanism bit-identical (mechanism_snapshot);
// - an OK call leaves every number the mechanism reports finite, and writes only finite outputs;
// - the pure inverse query leaves the mechanism bit-identical even when it succeeds;
// - a destroyed or stale id is refused with KJ_ERROR_INVALID_HANDLE;
// - a saved mechanism loads again.
// The sanitizers of the build report memory and undefined-behaviour errors on their own.
#include "fuzz_input.hpp"
#include "mechanism_snapshot.hpp"

#include <kinematic_joints/kj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using kj_fuzz::FuzzInput;
using kj_fuzz::MechanismSnapshot;
using kj_fuzz::violation;

constexpr int kMaxCalls = 48;       // per input: keeps one execution in milliseconds
constexpr int kMaxMechanisms = 4;   // live at once
constexpr int kMaxBuiltParts = 40;  // bodies or joints added per input
// The solving one call may do, so that an input costs milliseconds (docs/reliability.md): every
// mechanism the input makes or loads starts with these budgets, and the settings call picks among
// them or values the library refuses. The library's own largest budgets are tests' to drive.
constexpr int32_t kBudgetIterations = 12;
constexpr int32_t kBudgetSubsteps = 8;
// The assembly search's: a few starts of a few dozen iterations, about a millisecond of work.
constexpr int32_t kBudgetAssemblyStarts = 4;
constexpr int32_t kBudgetAssemblyIterations = 40;
constexpr double kBudgetAssemblyWork = 5e6;

std::vector<std::string> g_example_texts;

std::vector<std::string> read_examples() {
    std::vector<std::string> texts;
    for (const char* name : {"fourbar.json", "slidercrank.json", "gripper.json", "scissor_1.json", "delta19.json"}) {
        std::ifstream file(std::string(KJ_FUZZ_EXAMPLES_DIR) + "/" + name, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        if (text.empty()) violation("missing example file", name);
        texts.push_back(std::move(text));
    }
    return texts;
}

bool finite(double v) { return std::isfinite(v); }

class Session {
public:
    explicit Session(FuzzInput& in) : in_(in) {}
    ~Session() {
        for (kj_mechanism_id id : live_) kj_mechanism_destroy(id);
    }

    void run() {
        for (int call = 0; call < kMaxCalls && !in_.exhausted(); ++call) step();
    }

private:
    FuzzInput& in_;
    std::vector<kj_mechanism_id> live_;
    std::vector<kj_mechanism_id> dead_;
    std::unordered_map<kj_mechanism_id, MechanismSnapshot> snapshots_;
    const bool trace_ = std::getenv("KJ_FUZZ_TRACE") != nullptr;  // each call and its status on stderr
    int built_parts_ = 0;
    std::vector<unsigned char> saved_state_;  // the last kj_mechanism_save_state, of any mechanism
    MechanismSnapshot saved_state_read_;      // what its mechanism read back when it was saved

    kj_vec3 vec3() { return {in_.number(), in_.number(), in_.number()}; }
    kj_pose pose() {
        kj_pose p;
        p.position = vec3();
        p.rotation = {in_.number(), in_.number(), in_.number(), in_.number()};
        if (in_.byte() < 128) p.rotation = {0, 0, 0, 1};  // mostly valid rotations, so solves happen
        return p;
    }

    kj_mechanism_id pick_live() {
        return live_.empty() ? KJ_NULL_MECHANISM : live_[static_cast<size_t>(in_.small(static_cast<int32_t>(live_.size())))];
    }
    int32_t count_of(kj_mechanism_id m, kj_status (*counter)(kj_mechanism_id, int32_t*)) {
        int32_t n = 0;
        counter(m, &n);
        return n;
    }

    void adopt(kj_status status, kj_mechanism_id id) {
        if (status == KJ_OK) {
            if (id == KJ_NULL_MECHANISM) violation("an OK create returned the null id");
            bound_budgets(id);
            live_.push_back(id);
        }
    }

    static void bound_budgets(kj_mechanism_id id) {
        kj_solver_settings settings;
        kj_solver_settings_init(&settings, sizeof settings);
        if (kj_mechanism_get_solver_settings(id, &settings) != KJ_OK) violation("a live mechanism's settings do not read");
        settings.max_iterations = std::min(settings.max_iterations, kBudgetIterations);
        settings.max_substeps = std::min(settings.max_substeps, kBudgetSubsteps);
        if (kj_mechanism_set_solver_settings(id, &settings) != KJ_OK) violation("a live mechanism refuses its own settings, bounded");
    }

    // Runs one call on a live mechanism and checks the contract around it.
    // What a call may change: nothing it reports (reads, the inverse query), only the live state
    // (assemble, validate: the saved JSON holds the definition), or the definition too (a solve
    // with targets moves the drives, which are saved).
    enum class Changes { Nothing, State, Definition };

    // The state after one call is the state before the next on the same mechanism, so each call costs
    // one snapshot (a batch, which solves outside this wrapper, forgets them). The definition record
    // (which holds the saved state too) is taken after every call but a successful pure query.
    template <typename Call>
    kj_status checked(kj_mechanism_id m, const char* name, Changes changes, Call&& call) {
        auto known = snapshots_.find(m);
        if (known == snapshots_.end()) known = snapshots_.emplace(m, kj_fuzz::take_snapshot(m)).first;
        MechanismSnapshot before = std::move(known->second);
        const kj_status status = call();
        const std::string message = status == KJ_OK ? std::string() : kj_last_error_message();  // before the snapshot's calls
        const bool definition_may_differ = status != KJ_OK || changes != Changes::Nothing;
        known->second = kj_fuzz::take_snapshot(m, definition_may_differ || !before.has_definition);
        MechanismSnapshot& after = known->second;
        if (!after.has_definition) {
            after.definition = std::move(before.definition);
            after.has_definition = true;
            before.has_definition = false;
        }
        if (trace_) std::fprintf(stderr, "%s -> %d %s\n", name, status, message.c_str());
        if (status != KJ_OK) {
            if (message.empty()) violation("a failed call left no message:", name);
            if (const char* what = before.first_difference(after)) {
                if (trace_)
                    std::fprintf(stderr, "definition %zu bytes before, %zu after\n", before.definition.size(), after.definition.size());
                if (trace_ && before.definition.size() == after.definition.size()) {
                    size_t at = 0;
                    while (at < before.definition.size() && before.definition[at] == after.definition[at]) ++at;
                    size_t last = before.definition.size();
                    while (last > at && before.definition[last - 1] == after.definition[last - 1]) --last;
                    std::fprintf(stderr, "bytes %zu .. %zu of %zu differ\n", at, last, before.definition.size());
                }
                violation(name, (std::string("failed and changed ") + what).c_str());
            }
        } else {
            if (changes == Changes::Nothing && !(before == after)) violation("a pure query changed the mechanism:", name);
            if (!after.all_finite()) violation("an OK call left a non-finite number in the mechanism:", name);
        }
        return status;
    }

    void add_coupling(kj_mechanism_id m, int32_t joints) {
        if (built_parts_++ >= kMaxBuiltParts) return;
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        const std::string name = in_.name();
        def.name = name.c_str();
        def.type = in_.byte() < 250 ? in_.small(3) : in_.shifted_index(4, 3);
        def.joint_a = in_.shifted_index(joints + 1, -1);
        def.joint_b = in_.shifted_index(joints + 1, -1);
        def.ratio = in_.byte() < 128 ? 2.0 : in_.number();
        def.offset = in_.byte() < 160 ? 0.0 : in_.number();
        if (in_.byte() == 255) def.internal_cookie ^= 1u;
        int32_t coupling = -7;
        checked(m, "kj_mechanism_add_coupling", Changes::Definition, [&] { return kj_mechanism_add_coupling(m, &def, &coupling); });
    }

    void step() {
        const uint8_t op = in_.byte();
        switch (op % 32) {
            case 0:
            case 1: {
                if (live_.size() >= kMaxMechanisms) return;
                kj_mechanism_id id = KJ_NULL_MECHANISM;
                // delta19 (the last example, 19 bodies) one time in eight: the small ones keep executions fast.
                const int32_t choice = in_.small(8);
                const std::string& text = g_example_texts[static_cast<size_t>(choice < 7 ? choice % 4 : 4)];
                char message[64];
                const kj_status status = kj_mechanism_load_json(text.data(), text.size(), &id, message, sizeof message);
                adopt(status, id);
                return;
            }
            case 2: {
                if (live_.size() >= kMaxMechanisms) return;
                kj_mechanism_id id = KJ_NULL_MECHANISM;
                const kj_status status = kj_mechanism_create(&id);
                adopt(status, id);
                return;
            }
            case 3: {
                if (live_.empty()) return;
                const size_t which = static_cast<size_t>(in_.small(static_cast<int32_t>(live_.size())));
                if (kj_mechanism_destroy(live_[which]) != KJ_OK) violation("destroying a live mechanism failed");
                snapshots_.erase(live_[which]);
                dead_.push_back(live_[which]);
                live_.erase(live_.begin() + static_cast<std::ptrdiff_t>(which));
                return;
            }
            case 4:
                stale_call();
                return;
            default:
                break;
        }
        const kj_mechanism_id m = pick_live();
        if (m == KJ_NULL_MECHANISM) return;
        mechanism_call(m, op % 32);
    }

    void stale_call() {
        kj_mechanism_id id = dead_.empty() ? static_cast<kj_mechanism_id>(in_.u32())
                                           : dead_[static_cast<size_t>(in_.small(static_cast<int32_t>(dead_.size())))];
        for (kj_mechanism_id live : live_) {
            if (live == id) return;  // a random id that happens to be live
        }
        kj_solve_report report;
        int32_t count = 0;
        const kj_status statuses[] = {kj_mechanism_solve(id, &report), kj_mechanism_body_count(id, &count), kj_joint_set_drive(id, 0, 1.0),
                                      kj_mechanism_destroy(id)};
        for (kj_status s : statuses) {
            if (s != KJ_ERROR_INVALID_HANDLE) violation("a destroyed or unknown id was not refused");
        }
    }

    void mechanism_call(kj_mechanism_id m, int op) {
        const int32_t bodies = count_of(m, kj_mechanism_body_count);
        const int32_t joints = count_of(m, kj_mechanism_joint_count);
        switch (op) {
            case 5:
            case 6: {
                if (built_parts_++ >= kMaxBuiltParts) return;
                kj_body_def def;
                kj_body_def_init(&def, sizeof def);
                const std::string name = in_.name();
                def.name = name.c_str();
                def.pose = pose();
                def.fixed = in_.small(3) == 0;
                if (in_.byte() == 255) def.struct_size = 7;
                int32_t body = -7;
                checked(m, "kj_mechanism_add_body", Changes::Definition, [&] { return kj_mechanism_add_body(m, &def, &body); });
                return;
            }
            case 7:
            case 8: {
                if (built_parts_++ >= kMaxBuiltParts) return;
                kj_joint_def def;
                kj_joint_def_init(&def, sizeof def);
                const std::string name = in_.name();
                def.name = name.c_str();
                def.type = in_.byte() < 250 ? in_.small(KJ_JOINT_DISTANCE + 1) : in_.shifted_index(4, KJ_JOINT_DISTANCE + 1);
                def.body_a = in_.shifted_index(bodies + 1, -1);
                def.body_b = in_.shifted_index(bodies + 1, -1);
                def.anchor_a = vec3();
                def.anchor_b = vec3();
                def.axis_a = in_.byte() < 128 ? kj_vec3{0, 0, 1} : vec3();
                def.axis_b = in_.byte() < 160 ? kj_vec3{0, 0, 0} : vec3();
                def.use_limits = in_.small(3) == 0;
                def.lower_limit = in_.number();
                def.upper_limit = in_.number();
                def.value_at_assembly = in_.byte() < 160 ? 0.0 : in_.number();
                def.lead = in_.byte() < 128 ? 5.0 : in_.number();
                def.distance = in_.byte() < 200 ? 0.0 : in_.number();
                if (in_.byte() == 255) def.internal_cookie ^= 1u;
                int32_t joint = -7;
                checked(m, "kj_mechanism_add_joint", Changes::Definition, [&] { return kj_mechanism_add_joint(m, &def, &joint); });
                return;
            }
            case 9:
            case 10: {
                const int32_t j = in_.index(joints);
                const double value = in_.number();
                checked(m, "kj_joint_set_drive", Changes::Definition, [&] { return kj_joint_set_drive(m, j, value); });
                return;
            }
            case 11: {
                const int32_t j = in_.index(joints);
                checked(m, "kj_joint_clear_drive", Changes::Definition, [&] { return kj_joint_clear_drive(m, j); });
                return;
            }
            case 12: {
                const int32_t count = in_.index(4);
                std::array<int32_t, 8> list{};
                std::array<double, 8> values{};
                for (size_t i = 0; i < list.size(); ++i) {
                    list[i] = in_.index(joints);
                    values[i] = in_.number();
                }
                const int32_t passed = count >= 0 && count <= 8 ? count : (count < 0 ? count : 8);
                checked(m, "kj_mechanism_set_drive_values", Changes::Definition,
                        [&] { return kj_mechanism_set_drive_values(m, in_.byte() == 0 ? nullptr : list.data(), values.data(), passed); });
                return;
            }
            case 13: {
                const int32_t j = in_.index(joints);
                const int32_t use = in_.small(3) - 1;
                const double lower = in_.number(), upper = in_.number();
                checked(m, "kj_joint_set_limits", Changes::Definition, [&] { return kj_joint_set_limits(m, j, use, lower, upper); });
                return;
            }
            case 14: {
                kj_solver_settings settings;
                kj_solver_settings_init(&settings, sizeof settings);
                kj_mechanism_get_solver_settings(m, &settings);
                // Within the budgets, or refused (0, negative, past the library's 1000 and 10000).
                static constexpr int32_t kIterations[] = {kBudgetIterations, 1, 5, 0, -1, 8, 1001, 3};
                static constexpr int32_t kSubsteps[] = {kBudgetSubsteps, 1, 4, 0, -3, 10001, 6, 2};
                settings.max_iterations = kIterations[in_.small(8)];
                settings.max_substeps = kSubsteps[in_.small(8)];
                if (in_.byte() < 64) settings.damping = in_.number();
                if (in_.byte() < 64) settings.tolerance_mm = in_.number();
                if (in_.byte() < 64) settings.length_scale_mm = in_.number();
                if (in_.byte() < 64) settings.max_drive_step_deg = in_.number();
                if (in_.byte() < 64) settings.max_drive_step_mm = in_.number();
                // One byte picks both switches: 0-3 the backends and one unknown value, then ABI 1's
                // dense switch alone and the dense switch against CHOLMOD (refused).
                const int32_t backend = in_.small(6);
                settings.linear_backend = backend < 4    ? backend
                                          : backend == 4 ? KJ_LINEAR_BACKEND_BLOCK_CHOLESKY
                                                         : KJ_LINEAR_BACKEND_CHOLMOD;
                settings.use_dense_backend = backend >= 4 ? 1 : 0;
                checked(m, "kj_mechanism_set_solver_settings", Changes::Definition,
                        [&] { return kj_mechanism_set_solver_settings(m, &settings); });
                return;
            }
            case 15:
            case 16: {
                kj_solve_report report;
                const bool with_report = in_.byte() != 0;
                const kj_status s = checked(m, "kj_mechanism_solve", Changes::Definition,
                                            [&] { return kj_mechanism_solve(m, with_report ? &report : nullptr); });
                if (s == KJ_OK && with_report && report.converged && !std::isfinite(report.residual_mm))
                    violation("converged with a non-finite residual");
                return;
            }
            case 17: {
                // Within the harness's search budget (kj_mechanism_assemble is this call with the
                // defaults, tests/api/test_assembly_settings.cpp), or settings the library refuses.
                kj_assembly_settings settings;
                if (kj_assembly_settings_init(&settings, sizeof settings) != KJ_OK) violation("kj_assembly_settings_init failed");
                settings.max_starts = 1 + in_.small(kBudgetAssemblyStarts);
                settings.max_iterations = 1 + in_.small(kBudgetAssemblyIterations);
                settings.work_budget = kBudgetAssemblyWork;
                const uint8_t refused = in_.byte();
                if (refused >= 240) {  // one field out of its range: the call must refuse it and change nothing
                    static constexpr int32_t kBadStarts[] = {0, -1, 4097, INT32_MIN}, kBadIterations[] = {0, 1001, INT32_MAX};
                    static constexpr double kBadWork[] = {NAN, INFINITY, -1.0, 999.0, 5.01e10, 1e308};
                    const int which = refused - 240;
                    if (which < 4)
                        settings.max_starts = kBadStarts[which];
                    else if (which < 7)
                        settings.max_iterations = kBadIterations[which - 4];
                    else if (which < 13)
                        settings.work_budget = kBadWork[which - 7];
                    else
                        settings.internal_cookie ^= 1u;  // not prepared by its _init
                }
                kj_assembly_report report;
                const kj_status s = checked(m, "kj_mechanism_assemble_with_settings", Changes::State,
                                            [&] { return kj_mechanism_assemble_with_settings(m, &settings, &report); });
                if (refused >= 240 && s == KJ_OK) violation("assembly accepted settings out of their ranges");
                if (s == KJ_OK && !std::isfinite(report.residual_mm)) violation("assembly reported a non-finite residual");
                if (s == KJ_OK && report.starts > settings.max_starts * std::max(report.group_count, 1))
                    violation("assembly took more starts than its settings allow");
                return;
            }
            case 18: {
                kj_validation_report report;
                const kj_status s = checked(m, "kj_mechanism_validate", Changes::State, [&] { return kj_mechanism_validate(m, &report); });
                if (s != KJ_OK) return;
                for (int32_t i = -1; i <= report.message_count; ++i) {
                    kj_message message;
                    const kj_status ms = kj_mechanism_get_message(m, i, &message);
                    const bool valid = i >= 0 && i < report.message_count;
                    if ((ms == KJ_OK) != valid) violation("kj_mechanism_get_message disagrees with message_count");
                    if (valid && (message.text[0] == '\0' || std::memchr(message.text, '\0', sizeof message.text) == nullptr)) {
                        violation("a validation message is empty or not terminated");
                    }
                }
                return;
            }
            case 19: {
                const int32_t b = in_.shifted_index(bodies + 1, -1);
                const kj_pose p = pose();
                checked(m, "kj_body_set_pose", Changes::Definition, [&] { return kj_body_set_pose(m, b, &p); });
                return;
            }
            case 20: {
                const int32_t b = in_.shifted_index(bodies + 1, -1);
                const int32_t fixed = in_.small(3);
                checked(m, "kj_body_set_fixed", Changes::Definition, [&] { return kj_body_set_fixed(m, b, fixed); });
                return;
            }
            case 21:
                read_calls(m, bodies, joints);
                return;
            case 22:
            case 23: {
                const int32_t link = in_.shifted_index(bodies + 1, -1);
                const kj_vec3 local = in_.byte() < 128 ? kj_vec3{0, 0, 0} : vec3();
                const kj_vec3 target = vec3();
                std::array<double, 16> values{};
                const int32_t capacity = in_.index(17);
                const int32_t passed_capacity = capacity >= 0 && capacity <= 16 ? capacity : 16;
                int32_t reachable = -1;
                const kj_status s = checked(m, "kj_mechanism_solve_inverse", Changes::Nothing, [&] {
                    return kj_mechanism_solve_inverse(m, link, local, target, values.data(), passed_capacity, &reachable);
                });
                if (s == KJ_OK) {
                    for (int32_t i = 0; i < passed_capacity && i < count_of(m, kj_mechanism_active_joint_count); ++i) {
                        if (!finite(values[static_cast<size_t>(i)])) violation("kj_mechanism_solve_inverse wrote a non-finite value");
                    }
                }
                return;
            }
            case 24: {
                const int32_t link = in_.shifted_index(bodies + 1, -1);
                const kj_vec3 local = vec3(), target = vec3();
                int32_t reachable = -1;
                checked(m, "kj_mechanism_drive_to_position", Changes::Definition,
                        [&] { return kj_mechanism_drive_to_position(m, link, local, target, &reachable); });
                return;
            }
            case 25:
            case 26: {
                const int32_t link = in_.shifted_index(bodies + 1, -1);
                const kj_vec3 local = in_.byte() < 128 ? kj_vec3{0, 0, 0} : vec3();
                if (in_.byte() < 128) {
                    const kj_vec3 target = vec3();
                    checked(m, "kj_mechanism_set_target", Changes::Definition,
                            [&] { return kj_mechanism_set_target(m, link, local, target); });
                } else {
                    const kj_pose target = pose();
                    checked(m, "kj_mechanism_set_target_pose", Changes::Definition,
                            [&] { return kj_mechanism_set_target_pose(m, link, local, &target); });
                }
                return;
            }
            case 27: {
                const int32_t link = in_.shifted_index(bodies + 1, -1);
                checked(m, "kj_mechanism_clear_target", Changes::Definition, [&] { return kj_mechanism_clear_target(m, link); });
                return;
            }
            case 28:
                save_and_load(m);
                return;
            case 29:
                batch();
                return;
            case 30: {
                const std::string name = in_.name();
                int32_t found = -7;
                checked(m, "kj_mechanism_find_body", Changes::Nothing,
                        [&] { return kj_mechanism_find_body(m, in_.byte() == 0 ? nullptr : name.c_str(), &found); });
                checked(m, "kj_mechanism_find_joint", Changes::Nothing, [&] { return kj_mechanism_find_joint(m, name.c_str(), &found); });
                return;
            }
            default: {
                const uint8_t choice = in_.byte();
                if (choice == 0) kj_shutdown();
                if (choice >= 128) add_coupling(m, joints);
                if (choice >= 64 && choice < 128) coordinate_call(m, joints);
                if (choice >= 1 && choice < 40) velocity_call(m, bodies, joints);
                if (choice >= 40 && choice < 52) state_snapshot_call(m);
                if (choice >= 52 && choice < 64) joint_readout_call(m, joints);
                return;
            }
        }
    }

    // Accelerations after the velocities (or without them): solved for accelerations of any count,
    // read back; none changes a pose.
    void acceleration_call(kj_mechanism_id m, int32_t bodies, int32_t joints, int32_t active) {
        std::array<double, 16> buffer{};
        const int32_t count = in_.byte() < 200 ? std::min(active, 16) : in_.index(17);
        for (int32_t k = 0; k < count && k < 16; ++k)
            buffer[static_cast<size_t>(k)] = in_.byte() < 200 ? in_.small(200) - 100.0 : in_.number();
        kj_velocity_report report;
        report.struct_size = sizeof report;
        const kj_status s = checked(m, "kj_mechanism_solve_accelerations", Changes::State, [&] {
            return kj_mechanism_solve_accelerations(m, in_.byte() == 0 ? nullptr : buffer.data(), count, &report);
        });
        if (s == KJ_OK && !finite(report.residual)) violation("kj_mechanism_solve_accelerations reported a non-finite residual");
        const int32_t body = in_.shifted_index(bodies + 1, -1);
        kj_twist acceleration;
        kj_vec3 point;
        double value = 0.0;
        if (checked(m, "kj_body_get_acceleration", Changes::Nothing, [&] { return kj_body_get_acceleration(m, body, &acceleration); }) ==
                KJ_OK &&
            !(finite(acceleration.linear.x) && finite(acceleration.angular.z)))
            violation("kj_body_get_acceleration wrote a non-finite acceleration");
        checked(m, "kj_body_get_point_acceleration", Changes::Nothing, [&] {
            return kj_body_get_point_acceleration(m, body, in_.byte() < 128 ? kj_vec3{0, 0, 0} : vec3(), &point);
        });
        const int32_t joint = in_.shifted_index(joints + 1, -1);
        checked(m, "kj_joint_get_acceleration", Changes::Nothing, [&] { return kj_joint_get_acceleration(m, joint, &value); });
        checked(m, "kj_joint_get_coordinate_acceleration", Changes::Nothing,
                [&] { return kj_joint_get_coordinate_acceleration(m, joint, in_.shifted_index(5, -1), &value); });
    }

    // Velocities and the drive Jacobian: solved for rates of any count, read back; none changes a pose.
    void velocity_call(kj_mechanism_id m, int32_t bodies, int32_t joints) {
        const int32_t active = count_of(m, kj_mechanism_active_joint_count);
        const int32_t body = in_.shifted_index(bodies + 1, -1);
        const kj_vec3 local = in_.byte() < 128 ? kj_vec3{0, 0, 0} : vec3();
        std::array<double, 16> buffer{};
        switch (in_.small(4)) {
            case 0: {
                const int32_t count = in_.byte() < 200 ? std::min(active, 16) : in_.index(17);
                for (int32_t k = 0; k < count && k < 16; ++k)
                    buffer[static_cast<size_t>(k)] = in_.byte() < 200 ? in_.small(60) - 30.0 : in_.number();
                kj_velocity_report report;
                report.struct_size = sizeof report;
                const kj_status s = checked(m, "kj_mechanism_solve_velocities", Changes::State, [&] {
                    return kj_mechanism_solve_velocities(m, in_.byte() == 0 ? nullptr : buffer.data(), count, &report);
                });
                if (s == KJ_OK && !finite(report.residual)) violation("kj_mechanism_solve_velocities reported a non-finite residual");
                acceleration_call(m, bodies, joints, active);
                return;
            }
            case 1: {
                kj_twist twist;
                kj_vec3 velocity;
                double rate = 0.0;
                if (checked(m, "kj_body_get_velocity", Changes::Nothing, [&] { return kj_body_get_velocity(m, body, &twist); }) == KJ_OK &&
                    !(finite(twist.linear.x) && finite(twist.angular.z)))
                    violation("kj_body_get_velocity wrote a non-finite twist");
                checked(m, "kj_body_get_point_velocity", Changes::Nothing,
                        [&] { return kj_body_get_point_velocity(m, body, local, &velocity); });
                const int32_t joint = in_.shifted_index(joints + 1, -1);
                checked(m, "kj_joint_get_rate", Changes::Nothing, [&] { return kj_joint_get_rate(m, joint, &rate); });
                checked(m, "kj_joint_get_coordinate_rate", Changes::Nothing,
                        [&] { return kj_joint_get_coordinate_rate(m, joint, in_.shifted_index(5, -1), &rate); });
                return;
            }
            case 2: {
                int32_t columns = -1;
                const int32_t capacity = std::min(in_.index(17), static_cast<int32_t>(buffer.size()));  // never past the buffer
                const kj_status s = checked(m, "kj_mechanism_get_point_jacobian", Changes::Nothing, [&] {
                    return kj_mechanism_get_point_jacobian(m, body, local, in_.byte() == 0 ? nullptr : buffer.data(), capacity, &columns);
                });
                if (s == KJ_OK && columns >= 0) {
                    for (int32_t k = 0; k < std::min(capacity, 3 * columns); ++k)
                        if (!finite(buffer[static_cast<size_t>(k)])) violation("a drive Jacobian with a non-finite entry");
                }
                return;
            }
            default: {
                int32_t reachable = -1;
                const kj_vec3 velocity = vec3();
                const int32_t capacity = std::min(in_.index(17), static_cast<int32_t>(buffer.size()));
                const kj_status s = checked(m, "kj_mechanism_drive_rates_for_point_velocity", Changes::Nothing, [&] {
                    return kj_mechanism_drive_rates_for_point_velocity(m, body, local, velocity, buffer.data(), capacity, &reachable);
                });
                if (s == KJ_OK) {
                    for (int32_t k = 0; k < std::min(capacity, active); ++k)
                        if (!finite(buffer[static_cast<size_t>(k)])) violation("drive rates with a non-finite entry");
                }
                singularity_call(m, body, local);
                return;
            }
        }
    }

    // State snapshots: saved into buffers of any size, restored as saved, damaged, cut short or onto
    // another mechanism. A damaged or cut one must be refused; one restored whole brings back every
    // part of the state that was read when it was saved.
    void state_snapshot_call(kj_mechanism_id m) {
        if (in_.byte() < 128 || saved_state_.empty()) {
            size_t needed = 0;
            kj_mechanism_save_state(m, nullptr, 0, &needed);
            const size_t capacity = in_.byte() < 32 && needed > 0 ? needed - 1 : needed;
            std::vector<unsigned char> bytes(capacity);
            const kj_status s = checked(m, "kj_mechanism_save_state", Changes::Nothing, [&] {
                return kj_mechanism_save_state(m, in_.byte() == 0 ? nullptr : bytes.data(), bytes.size(),
                                               in_.byte() == 0 ? nullptr : &needed);
            });
            if (s != KJ_OK) return;
            saved_state_ = std::move(bytes);
            saved_state_read_ = kj_fuzz::take_snapshot(m, false);
            return;
        }
        std::vector<unsigned char> bytes = saved_state_;
        const uint8_t how = in_.byte();
        const bool damaged = how < 64, cut = how >= 64 && how < 96;
        if (damaged)
            bytes[static_cast<size_t>(in_.small(static_cast<int32_t>(bytes.size())))] ^= static_cast<unsigned char>(1 + in_.small(255));
        if (cut) bytes.resize(static_cast<size_t>(in_.small(static_cast<int32_t>(bytes.size()))));  // a byte in it, never past it
        const kj_status s = checked(m, "kj_mechanism_restore_state", Changes::Definition,
                                    [&] { return kj_mechanism_restore_state(m, bytes.data(), bytes.size()); });
        if (s != KJ_OK) return;
        if (damaged || cut) violation("kj_mechanism_restore_state took a damaged or cut snapshot");
        if (const char* what = saved_state_read_.first_state_difference(kj_fuzz::take_snapshot(m, false)))
            violation("a restored state differs from the saved one in", what);
    }

    // Every joint's readout into arrays of any capacity and stride: a pure query, finite where it is OK.
    void joint_readout_call(kj_mechanism_id m, int32_t joints) {
        std::array<kj_joint_readout, 8> readouts{};
        // Wild (negative, or beyond the joints) but never beyond the array: the library writes what it is told it has.
        const int32_t capacity = std::min(in_.index(9), static_cast<int32_t>(readouts.size()));
        readouts[0].struct_size = in_.byte() < 200 ? sizeof(kj_joint_readout) : in_.byte();
        int32_t count = -1;
        const kj_status s = checked(m, "kj_mechanism_get_joint_readouts", Changes::Nothing, [&] {
            return kj_mechanism_get_joint_readouts(m, in_.byte() == 0 ? nullptr : readouts.data(), capacity,
                                                   in_.byte() == 0 ? nullptr : &count);
        });
        debug_draw_call(m);
        if (s != KJ_OK || count < 0) return;
        if (count != joints) violation("kj_mechanism_get_joint_readouts counted other joints than kj_mechanism_joint_count");
        for (int32_t k = 0; k < std::min(count, capacity); ++k) {
            const kj_joint_readout& r = readouts[static_cast<size_t>(k)];
            if (!finite(r.anchor_a.x) || !finite(r.anchor_b.z) || !finite(r.axis_a.y) || !finite(r.residual_mm) || !finite(r.residual_deg))
                violation("a joint readout with a non-finite number");
        }
    }

    // The debug-draw data into buffers of any capacity: a pure query; what it writes is finite and
    // names real joints, and a refusal writes nothing.
    void debug_draw_call(kj_mechanism_id m) {
        std::array<kj_draw_segment, 64> segments;
        std::array<kj_draw_point, 16> points;
        std::array<kj_draw_label, 8> labels;
        std::memset(segments.data(), 0xA5, sizeof segments);
        const int32_t flags = in_.byte() < 240 ? in_.small(4) : in_.byte();
        const double symbol = in_.byte() < 200 ? in_.small(50) : in_.number();
        // Wild (negative, or short) but never beyond the arrays.
        const int32_t segment_capacity = std::min(in_.index(65), static_cast<int32_t>(segments.size()));
        const int32_t point_capacity = std::min(in_.index(17), static_cast<int32_t>(points.size()));
        const int32_t label_capacity = std::min(in_.index(9), static_cast<int32_t>(labels.size()));
        int32_t s = -1, p = -1, l = -1;
        const bool with_segments = in_.byte() != 0, with_points = in_.byte() != 0, with_labels = in_.byte() != 0;
        const kj_status status = checked(m, "kj_mechanism_debug_draw", Changes::Nothing, [&] {
            return kj_mechanism_debug_draw(m, flags, symbol, with_segments ? segments.data() : nullptr, segment_capacity, &s,
                                           with_points ? points.data() : nullptr, point_capacity, &p, with_labels ? labels.data() : nullptr,
                                           label_capacity, &l);
        });
        if (status != KJ_OK) {
            const unsigned char* bytes = reinterpret_cast<const unsigned char*>(segments.data());
            for (size_t k = 0; k < sizeof segments; ++k)
                if (bytes[k] != 0xA5) violation("a refused kj_mechanism_debug_draw wrote a segment");
            return;
        }
        if (!with_segments) return;  // left out: nothing was written to check
        const int32_t joints = count_of(m, kj_mechanism_joint_count);
        for (int32_t k = 0; k < std::min(s, segment_capacity); ++k) {
            const kj_draw_segment& d = segments[static_cast<size_t>(k)];
            if (!finite(d.from.x) || !finite(d.to.z) || d.joint < -1 || d.joint >= joints) violation("a drawn segment out of its domain");
        }
    }

    // The singularity measures of a point: finite, and the listed joints and bodies real ones.
    void singularity_call(kj_mechanism_id m, int32_t body, kj_vec3 local) {
        kj_singularity_report report;
        report.struct_size = sizeof report;
        const int32_t orientation = in_.byte() & 1;
        const kj_status s = checked(m, "kj_mechanism_get_singularity", Changes::Nothing,
                                    [&] { return kj_mechanism_get_singularity(m, body, local, orientation, &report); });
        if (s != KJ_OK) return;
        if (!finite(report.constraint_measure) || !finite(report.inverse_measure))
            violation("kj_mechanism_get_singularity reported a non-finite measure");
        const int32_t joints = count_of(m, kj_mechanism_joint_count), bodies = count_of(m, kj_mechanism_body_count);
        for (int32_t k = 0; k < std::min<int32_t>(report.constraint_joint_count, KJ_SINGULARITY_LISTED); ++k)
            if (report.constraint_joints[k] < 0 || report.constraint_joints[k] >= joints)
                violation("a singularity names a joint that is not there");
        for (int32_t k = 0; k < std::min<int32_t>(report.constraint_body_count, KJ_SINGULARITY_LISTED); ++k)
            if (report.constraint_bodies[k] < 0 || report.constraint_bodies[k] >= bodies)
                violation("a singularity names a body that is not there");
    }

    // One coordinate of a joint (cylindrical and planar joints have several): drives, limits, reads.
    void coordinate_call(kj_mechanism_id m, int32_t joints) {
        const int32_t j = in_.index(joints), coordinate = in_.shifted_index(5, -1);
        switch (in_.small(5)) {
            case 0: {
                const double value = in_.number();
                checked(m, "kj_joint_set_coordinate_drive", Changes::Definition,
                        [&] { return kj_joint_set_coordinate_drive(m, j, coordinate, value); });
                return;
            }
            case 1:
                checked(m, "kj_joint_clear_coordinate_drive", Changes::Definition,
                        [&] { return kj_joint_clear_coordinate_drive(m, j, coordinate); });
                return;
            case 2: {
                const int32_t use = in_.small(3) - 1;
                const double lower = in_.number(), upper = in_.number();
                checked(m, "kj_joint_set_coordinate_limits", Changes::Definition,
                        [&] { return kj_joint_set_coordinate_limits(m, j, coordinate, use, lower, upper); });
                return;
            }
            case 3: {
                kj_coordinate_state state;
                state.struct_size = in_.byte() < 128 ? sizeof state : 0;
                int32_t count = 0;
                checked(m, "kj_joint_get_coordinate_state", Changes::Nothing,
                        [&] { return kj_joint_get_coordinate_state(m, j, coordinate, in_.byte() == 0 ? nullptr : &state); });
                checked(m, "kj_joint_scalar_coordinate_count", Changes::Nothing,
                        [&] { return kj_joint_scalar_coordinate_count(m, j, &count); });
                return;
            }
            default: {
                std::array<int32_t, 4> list{};
                int32_t count = 0;
                const int32_t capacity = in_.index(5);
                checked(m, "kj_mechanism_get_active_coordinates", Changes::Nothing, [&] {
                    return kj_mechanism_get_active_coordinates(m, in_.byte() == 0 ? nullptr : list.data(), std::min<int32_t>(capacity, 4),
                                                               &count);
                });
                return;
            }
        }
    }

    // Reads with short and exact buffers; every one is pure.
    void read_calls(kj_mechanism_id m, int32_t bodies, int32_t joints) {
        const int32_t b = in_.shifted_index(bodies + 1, -1), j = in_.index(joints);
        const int32_t capacity = std::min(in_.index(bodies + 2), bodies + 2);  // never more than the buffer holds
        std::vector<kj_pose> poses(static_cast<size_t>(std::max(capacity, 0)) + 1);
        std::vector<double> values(static_cast<size_t>(std::max(joints, 0)) + 4);
        int32_t count = 0;
        kj_pose single;
        checked(m, "kj_body_get_pose", Changes::Nothing, [&] { return kj_body_get_pose(m, b, &single); });
        checked(m, "kj_mechanism_get_body_poses", Changes::Nothing,
                [&] { return kj_mechanism_get_body_poses(m, poses.data(), capacity, &count); });
        checked(m, "kj_joint_get_value", Changes::Nothing, [&] { return kj_joint_get_value(m, j, values.data()); });
        const int32_t coordinate_capacity = in_.index(4);
        checked(m, "kj_joint_get_coordinates", Changes::Nothing, [&] {
            return kj_joint_get_coordinates(m, j, values.data(),
                                            std::min<int32_t>(coordinate_capacity, static_cast<int32_t>(values.size())), &count);
        });
        const size_t name_capacity = static_cast<size_t>(in_.small(6));
        char name[8];
        size_t needed = 0;
        checked(m, "kj_body_get_name", Changes::Nothing, [&] { return kj_body_get_name(m, b, name, name_capacity, &needed); });
        checked(m, "kj_joint_get_name", Changes::Nothing, [&] { return kj_joint_get_name(m, j, name, name_capacity, &needed); });
        kj_joint_state state;
        checked(m, "kj_joint_get_state", Changes::Nothing, [&] { return kj_joint_get_state(m, j, &state); });
        kj_solver_settings settings;
        settings.struct_size = in_.byte() == 0 ? 3 : sizeof settings;
        checked(m, "kj_mechanism_get_solver_settings", Changes::Nothing, [&] { return kj_mechanism_get_solver_settings(m, &settings); });
        std::vector<int32_t> active(4);
        checked(m, "kj_mechanism_get_active_joints", Changes::Nothing,
                [&] { return kj_mechanism_get_active_joints(m, active.data(), in_.small(5), &count); });
    }

    void save_and_load(kj_mechanism_id m) {
        size_t needed = 0;
        std::string text(static_cast<size_t>(in_.small(3) * 64), '\0');
        kj_status s = checked(m, "kj_mechanism_save_json", Changes::Nothing,
                              [&] { return kj_mechanism_save_json(m, text.empty() ? nullptr : text.data(), text.size(), &needed); });
        if (s == KJ_ERROR_CAPACITY) {
            text.assign(needed, '\0');
            s = checked(m, "kj_mechanism_save_json", Changes::Nothing,
                        [&] { return kj_mechanism_save_json(m, text.data(), text.size(), &needed); });
        }
        if (s != KJ_OK) violation("kj_mechanism_save_json failed with room enough");
        kj_mechanism_id copy = KJ_NULL_MECHANISM;
        char message[256];
        if (kj_mechanism_load_json(text.data(), needed - 1, &copy, message, sizeof message) != KJ_OK) {
            violation("a saved mechanism does not load:", message);
        }
        if (live_.size() < kMaxMechanisms) {
            bound_budgets(copy);  // a saved mechanism keeps its settings, which may be the defaults again
            live_.push_back(copy);
        } else {
            kj_mechanism_destroy(copy);
        }
    }

    void batch() {
        std::array<kj_mechanism_id, 6> ids{};
        const int32_t count = in_.small(7);
        for (int32_t i = 0; i < count; ++i) {
            const uint8_t choice = in_.byte();
            ids[static_cast<size_t>(i)] = choice < 230 || dead_.empty() ? pick_live() : dead_.front();
        }
        std::array<kj_solve_report, 6> reports{};
        reports[0].struct_size = count % 2 == 0 ? 0u : static_cast<uint32_t>(sizeof(kj_solve_report));  // either stride
        const int32_t threads = static_cast<int32_t>(in_.small(4)) - (in_.byte() == 0 ? 100 : 0);
        const kj_status s = kj_solve_batch(ids.data(), count, threads, in_.byte() == 0 ? nullptr : reports.data());
        snapshots_.clear();
        if (s != KJ_OK && kj_last_error_message()[0] == '\0') violation("a failed batch left no message");
        if (s != KJ_OK) return;
        for (kj_mechanism_id m : live_) {
            if (!kj_fuzz::take_snapshot(m).all_finite()) violation("an OK batch left a non-finite number in a mechanism");
        }
    }
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_example_texts = read_examples();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzInput in(data, size);
    Session session(in);
    session.run();
    return 0;
}
