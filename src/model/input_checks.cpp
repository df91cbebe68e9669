#include "input_checks.hpp"

#include "mechanism.hpp"

#include <cmath>

namespace kj {

void fail(ErrorCode code, const std::string& message) { throw Error(code, message); }

void require_value(double x, const std::string& what) {
    if (!std::isfinite(x)) fail(ErrorCode::InvalidArgument, what + " is not finite");
    if (std::abs(x) > kMaxMagnitude) {
        fail(ErrorCode::InvalidArgument,
             what + " = " + std::to_string(x) + " is beyond the accepted range of +-1e+09 (mm, or deg for an angle)");
    }
}

// Positions, anchors and points: finite and within +-kMaxMagnitude, so that no norm or product overflows.
void require_finite(const Vec3& v, const std::string& what) {
    if (!all_finite(v)) fail(ErrorCode::InvalidArgument, what + " has a non-finite component");
    if (v.cwiseAbs().maxCoeff() > kMaxMagnitude) {
        fail(ErrorCode::InvalidArgument, what + " has a component beyond the accepted range of +-1e+09 mm");
    }
}

namespace {

// Directions and quaternions may have any finite length: scaling by the largest component first
// keeps their norm from overflowing (1e200) or underflowing.
template <typename Vector>
Vector unit_or_fail(const Vector& v, const std::string& what, const char* zero_message) {
    if (!v.allFinite()) fail(ErrorCode::InvalidArgument, what + " has a non-finite component");
    const double largest = v.cwiseAbs().maxCoeff();
    const Vector scaled = largest > 0.0 ? Vector(v / largest) : v;
    if (largest == 0.0 || scaled.norm() * largest < 1e-300) fail(ErrorCode::InvalidArgument, what + zero_message);
    return scaled.normalized();
}

}  // namespace

Vec3 checked_direction(const Vec3& v, const std::string& what) {
    return unit_or_fail(v, what, " is a zero vector; it must give a direction");
}

Quat checked_rotation(const Quat& q, const std::string& what) {
    return Quat(unit_or_fail(Eigen::Vector4d(q.coeffs()), what, " is a zero quaternion"));
}

namespace {

// Names are saved to JSON and handed to engines as UTF-8: well-formed sequences only (no overlong
// forms, no surrogates, nothing above U+10FFFF).
bool is_utf8(const std::string& text) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const auto* end = p + text.size();
    while (p < end) {
        const unsigned char c = *p;
        int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (length == 0 || end - p < length) return false;
        uint32_t code = length == 1 ? c : c & (0x7F >> length);
        for (int k = 1; k < length; ++k) {
            if ((p[k] & 0xC0) != 0x80) return false;
            code = (code << 6) | (p[k] & 0x3F);
        }
        static constexpr uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        p += length;
    }
    return true;
}

}  // namespace

void require_name(const std::string& name, const char* what) {
    if (name.size() > kMaxNameBytes) {
        fail(ErrorCode::InvalidArgument, std::string(what) + " is " + std::to_string(name.size()) + " bytes long, beyond the limit of " +
                                             std::to_string(kMaxNameBytes));
    }
    if (!is_utf8(name)) fail(ErrorCode::InvalidArgument, std::string(what) + " is not valid UTF-8");
}

void require_limits(double lower, double upper) {
    require_value(lower, "lower_limit");
    require_value(upper, "upper_limit");
    if (lower > upper) fail(ErrorCode::InvalidArgument, "lower_limit is above upper_limit");
}

}  // namespace kj
