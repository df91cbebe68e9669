#include "joint_type.hpp"

namespace kj {

extern const JointTypeOps kRevoluteOps;
extern const JointTypeOps kPrismaticOps;
extern const JointTypeOps kSphericalOps;
extern const JointTypeOps kUniversalOps;

const JointTypeOps& joint_type_ops(JointType type) {
    switch (type) {
        case JointType::Prismatic: return kPrismaticOps;
        case JointType::Spherical: return kSphericalOps;
        case JointType::Universal: return kUniversalOps;
        case JointType::Revolute: break;
    }
    return kRevoluteOps;
}

}  // namespace kj
