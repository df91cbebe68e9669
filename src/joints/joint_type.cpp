#include "joint_type.hpp"

namespace kj {

extern const JointTypeOps kRevoluteOps;
extern const JointTypeOps kPrismaticOps;
extern const JointTypeOps kSphericalOps;
extern const JointTypeOps kUniversalOps;

const JointTypeOps* const kJointTypeTable[kJointTypeCount] = {&kRevoluteOps, &kPrismaticOps, &kSphericalOps, &kUniversalOps};

const JointTypeOps* find_joint_type(std::string_view name, JointType* out_type) {
    for (int index = 0; index < kJointTypeCount; ++index) {
        if (name != kJointTypeTable[index]->name) continue;
        if (out_type) *out_type = static_cast<JointType>(index);
        return kJointTypeTable[index];
    }
    return nullptr;
}

std::string joint_type_names() {
    std::string names;
    for (int index = 0; index < kJointTypeCount; ++index) {
        if (index > 0) names += index + 1 == kJointTypeCount ? " or " : ", ";
        names += kJointTypeTable[index]->name;
    }
    return names;
}

double first_coordinate(const double coordinates[3]) { return coordinates[0]; }

}  // namespace kj
