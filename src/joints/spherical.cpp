// Spherical: point coincidence only; coordinates = rotation vector of B relative to A since assembly.
#include "rows.hpp"

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, RowBlock& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
}

int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[3]) {
    const Quat relative(a.rotation.transpose() * b.rotation);
    // Rotation since assembly, expressed in A's frame.
    const Vec3 v = quat_log(relative * g.relative_at_assembly.conjugate());
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
    return 3;
}

}  // namespace

extern const JointTypeOps kSphericalOps{"spherical", 3, 3, false, freeze, structure, nullptr, coordinates};

}  // namespace kj
