// Joint read-back for editors through the C ABI (docs/editor.md): every joint at once, in ABI units.
#include "convert.hpp"
#include "output.hpp"

#include "../src/analysis/joint_readout.hpp"
#include "../src/model/joint_values.hpp"

#include <limits>

using namespace kj;
using namespace kj::api;

namespace {

int32_t coordinate_flags(const CoordinateSlot& slot, const JointState& state) {
    return (slot.use_limits ? KJ_COORDINATE_LIMITED : 0) | (state.driven ? KJ_COORDINATE_DRIVEN : 0) |
           (state.drive_clamped ? KJ_COORDINATE_CLAMPED : 0) | (state.limit_active ? KJ_COORDINATE_HELD : 0);
}

kj_joint_readout readout_in_abi_units(const Model& model, const State& state, int joint, double length_scale) {
    const JointReadout core = read_joint(model, state, joint, length_scale);
    const Joint& j = model.joints()[joint];
    const JointTypeOps& ops = joint_type_ops(j.spec.type);
    kj_joint_readout r{};
    r.type = static_cast<int32_t>(j.spec.type);
    r.coordinate_count = core.coordinate_count;
    r.scalar_count = ops.scalar_coordinates;
    r.anchor_a = to_abi(core.anchor_a);
    r.anchor_b = to_abi(core.anchor_b);
    r.axis_a = to_abi(core.axis_a);
    r.axis_b = to_abi(core.axis_b);
    r.residual_mm = core.residual_mm;
    r.residual_deg = core.residual_rad * kDegPerRad;
    r.axes_angle_deg = core.axes_angle_rad * kDegPerRad;
    r.open = core.open ? 1 : 0;
    for (int k = 0; k < core.coordinate_count && k < KJ_MAX_JOINT_COORDINATES; ++k)
        r.coordinates[k] = core.coordinates[k] * caller_unit(ops.coordinate[k].quantity);
    constexpr double kNoLimit = std::numeric_limits<double>::infinity();
    for (int k = 0; k < KJ_READOUT_SCALARS; ++k) {
        r.to_lower[k] = r.to_upper[k] = kNoLimit;
        if (k >= r.scalar_count) continue;
        const int slot = model.coordinate_slot(joint, k);
        const CoordinateSlot& s = model.coordinate_slots()[slot];
        const double value = slot_value(model, state, slot) * caller_unit(s.quantity);
        r.scalar_flags[k] = coordinate_flags(s, state.joint_states()[slot]);
        r.scalar_value[k] = value;
        r.lower_limit[k] = s.lower_as_given;
        r.upper_limit[k] = s.upper_as_given;
        if (s.use_limits) {
            r.to_lower[k] = value - s.lower_as_given;
            r.to_upper[k] = s.upper_as_given - value;
        }
    }
    return r;
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_get_joint_readouts(kj_mechanism_id mechanism, kj_joint_readout* readouts, int32_t capacity,
                                                 int32_t* out_count) {
    return guarded(__func__, [&] {
        const Mechanism& m = lookup(mechanism).mechanism;
        const size_t joints = m.model().joints().size();
        if (readouts == nullptr) {
            require_pointer(out_count, "out_count (readouts is NULL, so only the count can be returned)");
            *out_count = static_cast<int32_t>(joints);
            return;
        }
        require_capacity(capacity, joints, "readouts");
        // The caller's size of the first readout is the array's stride, read before any is written.
        const uint32_t stride = output_size<kj_joint_readout>(readouts[0].struct_size);
        const double scale = length_scale(m.model(), m.state());
        for (size_t j = 0; j < joints; ++j) {
            const int joint = static_cast<int>(j);
            write_output(output_element(readouts, stride, joint), readout_in_abi_units(m.model(), m.state(), joint, scale), stride);
        }
        if (out_count) *out_count = static_cast<int32_t>(joints);
    });
}

}  // extern "C"
