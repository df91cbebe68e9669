#include "joint_type.hpp"

#include <vector>

namespace kj {

extern const JointTypeOps kRevoluteOps;
extern const JointTypeOps kPrismaticOps;
extern const JointTypeOps kSphericalOps;
extern const JointTypeOps kUniversalOps;
extern const JointTypeOps kCylindricalOps;
extern const JointTypeOps kPlanarOps;
extern const JointTypeOps kScrewOps;
extern const JointTypeOps kPointOnLineOps;
extern const JointTypeOps kPointInPlaneOps;
extern const JointTypeOps kDistanceOps;

const JointTypeOps* const kJointTypeTable[kJointTypeCount] = {&kRevoluteOps,     &kPrismaticOps, &kSphericalOps, &kUniversalOps,
                                                              &kCylindricalOps,  &kPlanarOps,    &kScrewOps,     &kPointOnLineOps,
                                                              &kPointInPlaneOps, &kDistanceOps};

const JointTypeOps* find_joint_type(std::string_view name, JointType* out_type) {
    for (int index = 0; index < kJointTypeCount; ++index) {
        if (name != kJointTypeTable[index]->name) continue;
        if (out_type) *out_type = static_cast<JointType>(index);
        return kJointTypeTable[index];
    }
    return nullptr;
}

std::string joint_type_names(bool drivable_only) {
    std::vector<const char*> names;
    for (const JointTypeOps* ops : kJointTypeTable) {
        if (!drivable_only || ops->drivable()) names.push_back(ops->name);
    }
    std::string text;
    for (size_t index = 0; index < names.size(); ++index) {
        if (index > 0) text += index + 1 == names.size() ? " or " : ", ";
        text += names[index];
    }
    return text;
}

double first_coordinate(const double coordinates[kMaxJointCoordinates]) { return coordinates[0]; }

}  // namespace kj
