// Couplings: their names and Mechanism::add_coupling, which checks a coupling against its joints.
#include "coupling.hpp"

#include "../joints/joint_type.hpp"
#include "input_checks.hpp"
#include "mechanism.hpp"

#include <cmath>

namespace kj {

namespace {

constexpr const char* kCouplingTypeNames[kCouplingTypeCount] = {"linear", "gear", "rack_and_pinion"};

// A gear turns both coordinates; a rack and pinion turns a and slides b; a linear coupling takes any.
void check_quantities(const CouplingSpec& spec, const Joint& a, const Joint& b, Quantity qa, Quantity qb) {
    const auto name = [](const Joint& j) { return "'" + j.spec.name + "' (" + joint_type_ops(j.spec.type).name + ")"; };
    if (spec.type == CouplingType::Gear && (qa != Quantity::Angle || qb != Quantity::Angle))
        fail(ErrorCode::InvalidArgument, "a gear couples two turning joints; joint " + name(qa == Quantity::Angle ? b : a) + " slides");
    if (spec.type == CouplingType::RackAndPinion && qa != Quantity::Angle)
        fail(ErrorCode::InvalidArgument, "a rack and pinion's joint_a is the pinion, a turning joint; joint " + name(a) + " slides");
    if (spec.type == CouplingType::RackAndPinion && qb != Quantity::Length)
        fail(ErrorCode::InvalidArgument, "a rack and pinion's joint_b is the rack, a sliding joint; joint " + name(b) + " turns");
}

}  // namespace

const char* coupling_type_name(CouplingType type) {
    const auto index = static_cast<unsigned>(type);
    return index < kCouplingTypeCount ? kCouplingTypeNames[index] : nullptr;
}

bool find_coupling_type(const std::string& name, CouplingType* out_type) {
    for (int index = 0; index < kCouplingTypeCount; ++index) {
        if (name != kCouplingTypeNames[index]) continue;
        if (out_type) *out_type = static_cast<CouplingType>(index);
        return true;
    }
    return false;
}

void Model::require_coupling(int coupling) const {
    if (coupling < 0 || coupling >= static_cast<int>(couplings_.size())) {
        fail(ErrorCode::OutOfRange, "coupling = " + std::to_string(coupling) + " is not a coupling of this mechanism (" +
                                        std::to_string(couplings_.size()) + " couplings)");
    }
}

int Mechanism::add_coupling(const CouplingSpec& spec) {
    const TouchOnChange touch(state_);
    if (!coupling_type_name(spec.type))
        fail(ErrorCode::InvalidArgument, "coupling type " + std::to_string(static_cast<int>(spec.type)) + " is not a known coupling type");
    if (model_.couplings_.size() >= static_cast<size_t>(kMaxCouplings)) {
        fail(ErrorCode::InvalidState, "the mechanism has " + std::to_string(kMaxCouplings) + " couplings, the most one mechanism may have");
    }
    require_name(spec.name, "the coupling's name");
    for (const int joint : {spec.joint_a, spec.joint_b}) {
        if (joint < 0 || joint >= static_cast<int>(model_.joints_.size())) {
            fail(ErrorCode::OutOfRange, std::string(joint == spec.joint_a ? "joint_a" : "joint_b") + " = " + std::to_string(joint) +
                                            " is not a joint of this mechanism (" + std::to_string(model_.joints_.size()) + " joints)");
        }
    }
    const Joint& a = model_.joints_[spec.joint_a];
    const Joint& b = model_.joints_[spec.joint_b];
    for (const Joint* j : {&a, &b}) {
        if (!joint_type_ops(j->spec.type).drivable()) {
            fail(ErrorCode::InvalidArgument, "joint '" + j->spec.name + "' is " + joint_type_ops(j->spec.type).name +
                                                 ", which has no value to couple; couplings tie " + joint_type_names(true) + " joints");
        }
    }
    const int slot_a = spec.coordinate_a == -1 ? spec.joint_a : model_.coordinate_slot(spec.joint_a, spec.coordinate_a);
    const int slot_b = spec.coordinate_b == -1 ? spec.joint_b : model_.coordinate_slot(spec.joint_b, spec.coordinate_b);
    if (slot_a == slot_b) {
        fail(ErrorCode::InvalidArgument,
             "a coupling ties two different joints, or two coordinates of one (joint_a == joint_b, the same coordinate)");
    }
    const Quantity qa = model_.slots_[slot_a].quantity, qb = model_.slots_[slot_b].quantity;
    check_quantities(spec, a, b, qa, qb);
    require_value(spec.ratio, "ratio");
    require_value(spec.offset, "offset");
    if (spec.ratio == 0.0)
        fail(ErrorCode::InvalidArgument, "ratio = 0 holds joint_b still whatever joint_a does: a drive of joint_b does that");
    for (const Coupling& other : model_.couplings_) {
        if (!spec.name.empty() && other.spec.name == spec.name)
            fail(ErrorCode::DuplicateName, "a coupling named '" + spec.name + "' already exists");
    }

    Coupling coupling;
    coupling.spec = spec;
    coupling.slot_a = slot_a;
    coupling.slot_b = slot_b;
    const double unit_a = caller_unit(qa), unit_b = caller_unit(qb);
    // value_b (b's unit) = ratio * value_a (a's unit) + offset; a rack's ratio is mm per 360 degrees.
    const double caller_ratio = spec.type == CouplingType::RackAndPinion ? spec.ratio / 360.0 : spec.ratio;
    coupling.ratio = caller_ratio * unit_a / unit_b;
    coupling.offset = spec.offset / unit_b;
    model_.couplings_.push_back(coupling);
    ++model_.joint_coupling_counts_[spec.joint_a];
    ++model_.joint_coupling_counts_[spec.joint_b];
    ++model_.topology_version_;
    ++model_.rows_version_;
    return static_cast<int>(model_.couplings_.size()) - 1;
}

}  // namespace kj
