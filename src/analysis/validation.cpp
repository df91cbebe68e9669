#include "validation.hpp"

#include "../solve/idle_spin.hpp"
#include "../solve/solver.hpp"
#include "singularity.hpp"

#include "../kinematics/floating_groups.hpp"
#include "../solve/evaluation.hpp"

#include <cstdio>
#include <numeric>
#include <set>

namespace kj {

namespace {

class Validator {
public:
    Validator(const Model& model, State& state, Workspaces& workspaces)
        : model_(model), state_(state), workspaces_(workspaces), ws_(workspaces.forward(model, state)) {}

    ValidationReport run() {
        count();
        check_geometry();
        check_limits();
        check_connectivity();
        check_rank();
        check_idle_spin();
        check_singularity();
        for (const auto& msg : report_.messages) {
            if (msg.severity == Severity::Error) ++report_.error_count;
            if (msg.severity == Severity::Warning) ++report_.warning_count;
        }
        return report_;
    }

private:
    void say(MessageCode code, Severity severity, int body, int joint, std::string text) {
        report_.messages.push_back(ValidationMessage{code, severity, body, joint, std::move(text)});
    }

    std::string body_name(int b) const {
        if (b == kGround) return "the world";
        const std::string& name = model_.bodies()[b].name;
        return name.empty() ? "body " + std::to_string(b) : "'" + name + "'";
    }

    std::string joint_name(int j) const {
        const std::string& name = model_.joints()[j].spec.name;
        return name.empty() ? "joint " + std::to_string(j) : "'" + name + "'";
    }

    // A slot's joint, with the coordinate named when it is not the joint's value ("'table' (x)").
    std::string slot_name(int s) const {
        const CoordinateSlot& slot = model_.coordinate_slots()[s];
        const std::string name = joint_name(slot.joint);
        if (s == slot.joint) return name;
        return name + " (" + joint_type_ops(model_.joints()[slot.joint].spec.type).coordinate[slot.coordinate].name + ")";
    }

    void count() {
        report_.body_count = static_cast<int>(model_.bodies().size());
        report_.moving_body_count = static_cast<int>(ws_.moving_bodies.size());
        report_.joint_count = static_cast<int>(model_.joints().size());
        int rows = 0;
        for (const Joint& j : model_.joints()) rows += joint_type_ops(j.spec.type).structural_rows;
        rows += static_cast<int>(model_.couplings().size());  // one row each
        for (const JointState& s : state_.joint_states()) report_.drive_count += s.driven ? 1 : 0;
        report_.structural_rows = rows;
        report_.grubler_dof = 6 * report_.moving_body_count - rows;
    }

    // A pose (an import's start, a caller's set pose) can put a limited joint outside its range; a
    // solve then pulls it to the nearer limit, which the joint's loops may not reach (Cassie's feet).
    void check_limits() {
        const auto& slots = model_.coordinate_slots();
        for (size_t s = 0; s < slots.size(); ++s) {
            const CoordinateSlot& slot = slots[s];
            if (!slot.use_limits) continue;
            const double value = slot_value(model_, state_, static_cast<int>(s));
            const double slack = 1e-9 * std::max(1.0, std::abs(value));
            if (value >= slot.lower - slack && value <= slot.upper + slack) continue;
            const char* unit_name = slot.quantity == Quantity::Angle ? " deg" : " mm";
            say(MessageCode::OutsideLimits, Severity::Warning, -1, slot.joint,
                "joint " + slot_name(static_cast<int>(s)) + " is at " + shortest(value * caller_unit(slot.quantity)) + unit_name +
                    " at the current pose, outside its limits " + shortest(slot.lower_as_given) + " .. " + shortest(slot.upper_as_given) +
                    unit_name + "; a solve pulls it to the nearer limit, where its loops may not close");
        }
    }

    // Six digits, and rounding noise about zero shown as 0.
    static std::string shortest(double x) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", std::abs(x) < 1e-9 ? 0.0 : x);
        return text;
    }

    void check_geometry() {
        for (int j = 0; j < report_.joint_count; ++j) {
            const Joint& joint = model_.joints()[j];
            const JointGeometry& g = joint.geometry;
            if (joint_type_ops(joint.spec.type).axes_perpendicular) {
                const Vec3 n = state_.frame(joint.spec.body_a).rotation * g.axis_a;
                const Vec3 s = state_.frame(joint.spec.body_b).rotation * g.axis_b;
                if (std::abs(n.dot(s)) > 1e-6) {
                    say(MessageCode::UniversalNotPerpendicular, Severity::Warning, -1, j,
                        std::string(joint_type_ops(joint.spec.type).name) + " joint " + joint_name(j) +
                            ": its axes are not perpendicular at the current pose (cos = " + std::to_string(n.dot(s)) +
                            "); the solver will force them perpendicular");
                }
            }
        }
    }

    // Bodies as graph nodes; the world and every fixed body are the ground node 0.
    void check_connectivity() {
        const int nodes = report_.moving_body_count + 1;
        std::vector<int> parent(nodes);
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        auto node_of = [&](int body) { return body == kGround || ws_.moving_index[body] < 0 ? 0 : ws_.moving_index[body] + 1; };
        std::vector<int> degree(nodes, 0);
        std::set<int> static_bases;
        for (const Joint& joint : model_.joints()) {
            const int a = node_of(joint.spec.body_a), b = node_of(joint.spec.body_b);
            ++degree[a];
            ++degree[b];
            parent[find(a)] = find(b);
            for (int body : {joint.spec.body_a, joint.spec.body_b}) {
                if (body == kGround || model_.bodies()[body].fixed) static_bases.insert(body);
            }
        }
        int components = 0;
        for (int x = 0; x < nodes; ++x) components += find(x) == x ? 1 : 0;
        report_.loop_count = report_.joint_count - nodes + components;
        if (static_bases.size() > 1) {
            std::string names;
            for (int b : static_bases) names += (names.empty() ? "" : ", ") + body_name(b);
            say(MessageCode::MultipleStaticBases, Severity::Error, -1, -1,
                "the mechanism is anchored to " + std::to_string(static_bases.size()) + " independent static bases (" + names +
                    "); moving one does not move the others");
        }
        for (int k = 0; k < report_.moving_body_count; ++k) {
            const int body = ws_.moving_bodies[k];
            if (degree[k + 1] == 0) {
                say(MessageCode::UnconnectedBody, Severity::Warning, body, -1,
                    "no joint reaches body " + body_name(body) + "; the solver leaves it where it is");
            }
        }
        // One message per floating group (a free-floating robot is one group, not one message per link),
        // naming its first body; a body no joint reaches has its own message above.
        std::vector<char> fixed(model_.bodies().size(), 0);
        for (size_t b = 0; b < fixed.size(); ++b) fixed[b] = model_.bodies()[b].fixed;
        for (const FloatingGroup& group : floating_groups(model_, fixed)) {
            const int body = group.first_body, count = group.body_count;
            if (count == 1 && degree[ws_.moving_index[body] + 1] == 0) continue;
            say(MessageCode::FloatingGroup, Severity::Warning, body, -1,
                count == 1 ? "body " + body_name(body) + " is not connected to the world or a fixed body; it floats freely"
                           : "a group of " + std::to_string(count) + " bodies, from " + body_name(body) +
                                 ", is not connected to the world or a fixed body; it floats freely");
        }
    }

    void check_rank() {
        const ResidualNorms norms = evaluate_rows(model_, state_, ws_, Phase::Tracking);
        std::vector<Eigen::Triplet<double>> structure, with_drives;
        int structural_rows = 0, all_rows = 0;
        for (int j = 0; j < report_.joint_count; ++j) {
            const JointRows& rows = ws_.linearization.rows[j];
            for (int k = 0; k < rows.block.count; ++k) {
                const bool is_structural = k < rows.structural;
                if (!is_structural && rows.extra[k - rows.structural] != ExtraRow::Drive) continue;
                for (int side = 0; side < 2; ++side) {
                    const int block = side == 0 ? ws_.joint_block_a[j] : ws_.joint_block_b[j];
                    if (block < 0) continue;
                    const auto& jac = side == 0 ? rows.block.jac_a : rows.block.jac_b;
                    for (int c = 0; c < 6; ++c) {
                        if (jac(k, c) == 0.0) continue;
                        if (is_structural) structure.emplace_back(structural_rows, 6 * block + c, jac(k, c));
                        with_drives.emplace_back(all_rows, 6 * block + c, jac(k, c));
                    }
                }
                if (is_structural) ++structural_rows;
                ++all_rows;
            }
        }
        for (const CouplingRow& row : ws_.linearization.coupling_rows) {
            for (int k = 0; k < row.block_count; ++k) {
                for (int c = 0; c < 6; ++c) {
                    if (row.jacobian[k](c) == 0.0) continue;
                    structure.emplace_back(structural_rows, 6 * row.block[k] + c, row.jacobian[k](c));
                    with_drives.emplace_back(all_rows, 6 * row.block[k] + c, row.jacobian[k](c));
                }
            }
            ++structural_rows;
            ++all_rows;
        }
        const int cols = 6 * report_.moving_body_count;
        const int rank = numerical_rank(structural_rows, cols, structure);
        report_.mobility = cols - rank;
        report_.redundant_constraints = structural_rows - rank;
        report_.undriven_dof = cols - numerical_rank(all_rows, cols, with_drives);
        if (report_.redundant_constraints > 0) {
            say(MessageCode::RedundantConstraints, Severity::Info, -1, -1,
                std::to_string(report_.redundant_constraints) + " constraint rows are redundant at the current pose (Grubler-Kutzbach " +
                    std::to_string(report_.grubler_dof) + ", true mobility " + std::to_string(report_.mobility) + ")");
        }
        if (report_.undriven_dof > 0) {
            say(MessageCode::UndrivenFreedom, Severity::Warning, -1, -1,
                std::to_string(report_.undriven_dof) + " degrees of freedom are left undriven; the solver keeps them where they are");
        }
        const int effective_drives = report_.mobility - report_.undriven_dof;
        if (report_.drive_count > effective_drives) {
            std::string driven;
            const int slot_count = static_cast<int>(state_.joint_states().size());
            for (int s = 0, listed = 0; s < slot_count; ++s) {
                if (!state_.joint_states()[s].driven) continue;
                driven += (listed == 0 ? "" : listed + 1 == report_.drive_count ? " and " : ", ") + slot_name(s);
                ++listed;
            }
            say(MessageCode::ConflictingDrives, Severity::Warning, -1, -1,
                std::to_string(report_.drive_count) + " drives on a mechanism of mobility " + std::to_string(effective_drives) + ": " +
                    driven + "; they conflict, and a solve ends in the closest achievable pose");
        }
        if (norms.structural > model_.settings().tolerance_mm && norms.worst_joint >= 0) {
            say(MessageCode::NotAssembled, Severity::Warning, -1, norms.worst_joint,
                "the current pose does not satisfy the joints (largest error " + std::to_string(norms.structural) + " mm at joint " +
                    joint_name(norms.worst_joint) + "); a solve closes a small gap, assembly a large one");
        }
    }

    // A rotation of one body about the line through two of its anchors that no row resists.
    void check_idle_spin() {
        std::vector<std::vector<int>> joints_of(model_.bodies().size());
        for (int j = 0; j < report_.joint_count; ++j) {
            for (int body : {model_.joints()[j].spec.body_a, model_.joints()[j].spec.body_b}) {
                if (body != kGround) joints_of[body].push_back(j);
            }
        }
        for (int block = 0; block < report_.moving_body_count; ++block) {
            const int body = ws_.moving_bodies[block];
            Eigen::Matrix<double, 6, 1> spin;
            if (idle_spin(model_, ws_, body, joints_of[body], spin)) {
                say(MessageCode::IdleSpin, Severity::Warning, body, -1,
                    "body " + body_name(body) +
                        " spins freely about the line through its joint anchors (an idle DOF, e.g. a rod between two spherical joints)");
            }
        }
    }

    // Near a constraint singularity where the drives determine the mechanism, but barely: the measure
    // (solve/constraint_singularity.hpp) and the joints and bodies along its direction.
    void check_singularity() {
        const int effective_drives = report_.mobility - report_.undriven_dof;
        if (report_.moving_body_count == 0 || report_.undriven_dof > 0 || report_.drive_count != effective_drives) return;
        current_linearization(model_, state_, workspaces_);
        const double measure = estimate_constraint_singularity(model_, ws_, kQuerySingularityIterations);
        if (!(measure >= 0.0) || measure >= kNearSingularity) return;
        std::vector<Participant> joints, bodies;
        constraint_participants(model_, ws_, kParticipantShare, joints, bodies);
        std::string joint_list, body_list;
        for (size_t k = 0; k < joints.size(); ++k) joint_list += (k == 0 ? "" : ", ") + joint_name(joints[k].index);
        for (size_t k = 0; k < bodies.size(); ++k) body_list += (k == 0 ? "" : ", ") + body_name(bodies[k].index);
        char figure[32];
        std::snprintf(figure, sizeof figure, "%.3g", measure);
        say(MessageCode::NearSingularity, Severity::Warning, bodies.empty() ? -1 : bodies.front().index,
            joints.empty() ? -1 : joints.front().index,
            std::string("the pose is near a constraint singularity (measure ") + figure + ", below " + kNearSingularityText +
                "): the drives barely determine " + body_list + "; joints " + joint_list + " move along it");
    }

    const Model& model_;
    State& state_;
    Workspaces& workspaces_;
    SolverWorkspace& ws_;
    ValidationReport report_;
};

}  // namespace

ValidationReport validate(const Model& model, State& state, Workspaces& workspaces) { return Validator(model, state, workspaces).run(); }

}  // namespace kj
