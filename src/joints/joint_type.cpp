#include "joint_type.hpp"

namespace kj {

extern const JointTypeOps kRevoluteOps;
extern const JointTypeOps kPrismaticOps;
extern const JointTypeOps kSphericalOps;
extern const JointTypeOps kUniversalOps;

namespace {

// In JointType order: a type's number is its index here.
const JointTypeOps* const kTypes[kJointTypeCount] = {&kRevoluteOps, &kPrismaticOps, &kSphericalOps, &kUniversalOps};

}  // namespace

const JointTypeOps& joint_type_ops(JointType type) {
    const int index = static_cast<int>(type);
    return *kTypes[index >= 0 && index < kJointTypeCount ? index : 0];
}

const JointTypeOps* find_joint_type(std::string_view name, JointType* out_type) {
    for (int index = 0; index < kJointTypeCount; ++index) {
        if (name != kTypes[index]->name) continue;
        if (out_type) *out_type = static_cast<JointType>(index);
        return kTypes[index];
    }
    return nullptr;
}

std::string joint_type_names() {
    std::string names;
    for (int index = 0; index < kJointTypeCount; ++index) {
        if (index > 0) names += index + 1 == kJointTypeCount ? " or " : ", ";
        names += kTypes[index]->name;
    }
    return names;
}

double first_coordinate(const double coordinates[3]) { return coordinates[0]; }

double continuous_value(const Joint& joint, double raw) {
    const double value = raw + joint.spec.value_at_assembly;
    if (!joint_type_ops(joint.spec.type).value_wraps) return value;
    return joint.state.value + wrap_angle(value - joint.state.value);
}

}  // namespace kj
