// The row builders' velocity products (rows.hpp): with x' = w x x and, at no angular acceleration,
// x'' = w x (w x x) for any body-fixed vector x (a lever or a direction).
#include "rows.hpp"

namespace kj::rows {

namespace {

Vec3 centripetal(const Vec3& angular, const Vec3& fixed) { return angular.cross(angular.cross(fixed)); }

}  // namespace

// The anchors' separation d = a_B - a_A: its rate, and its second derivative.
Vec3 separation_rate(const RowMotion& m, const Anchor& a, const Anchor& b) {
    return m.linear_b + m.angular_b.cross(b.lever) - m.linear_a - m.angular_a.cross(a.lever);
}
Vec3 separation_product(const RowMotion& m, const Anchor& a, const Anchor& b) {
    return centripetal(m.angular_b, b.lever) - centripetal(m.angular_a, a.lever);
}

// Of d . u for an A-fixed direction u: d'' . u + 2 d' . u' + d . u''.
double separation_along_product(const RowMotion& m, const Vec3& u_a, const Anchor& a, const Anchor& b) {
    return separation_product(m, a, b).dot(u_a) + 2.0 * separation_rate(m, a, b).dot(m.angular_a.cross(u_a)) +
           (b.world - a.world).dot(centripetal(m.angular_a, u_a));
}

// Of L * (n_A . w_B): L (n'' . w + 2 n' . w' + n . w'').
double direction_dot_product(const RowMotion& m, const Vec3& n_a, const Vec3& w_b, double length_scale) {
    return length_scale * (centripetal(m.angular_a, n_a).dot(w_b) + 2.0 * m.angular_a.cross(n_a).dot(m.angular_b.cross(w_b)) +
                           n_a.dot(centripetal(m.angular_b, w_b)));
}

// The second derivative of turn_about_axis (rad/s^2) as the bodies move with `m`, exact at any pose:
// the turn is atan2(s, c) with s = (u x v) . n and c = u . v, so with r = s^2 + c^2,
// turn' = (c s' - s c') / r and turn'' = (c s'' - s c'') / r - turn' r' / r.
double turn_product(const JointGeometry& g, const Frame& a, const Frame& b, const RowMotion& m) {
    const Vec3 n = a.rotation * g.axis_a, u = a.rotation * g.perp_a1, v = b.rotation * g.perp_b1;
    const Vec3 dn = m.angular_a.cross(n), du = m.angular_a.cross(u), dv = m.angular_b.cross(v);
    const Vec3 ddn = m.angular_a.cross(dn), ddu = m.angular_a.cross(du), ddv = m.angular_b.cross(dv);
    const Vec3 uv = u.cross(v), duv = du.cross(v) + u.cross(dv), dduv = ddu.cross(v) + 2.0 * du.cross(dv) + u.cross(ddv);
    const double s = uv.dot(n), c = u.dot(v);
    const double ds = duv.dot(n) + uv.dot(dn), dc = du.dot(v) + u.dot(dv);
    const double dds = dduv.dot(n) + 2.0 * duv.dot(dn) + uv.dot(ddn), ddc = ddu.dot(v) + 2.0 * du.dot(dv) + u.dot(ddv);
    const double r = s * s + c * c;
    const double rate = (c * ds - s * dc) / r;
    return (c * dds - s * ddc) / r - rate * 2.0 * (s * ds + c * dc) / r;
}

}  // namespace kj::rows
