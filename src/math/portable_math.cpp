#include "portable_math.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace kj::portable {

namespace {

// pi/2 in three parts; the first two have 33 significant bits, so k times either is exact for the
// |k| < 2^20 that the reduction meets.
constexpr double kHalfPi1 = 0x1.921fb54400000p+0;
constexpr double kHalfPi2 = 0x1.0b4611a600000p-34;
constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kHalfPi = 0x1.921fb54442d18p+0;
constexpr double kPi = 0x1.921fb54442d18p+1;
constexpr double kSixthPi = 0x1.0c152382d7366p-1;
constexpr double kSqrt3 = 0x1.bb67ae8584caap+0;
constexpr double kTanTwelfthPi = 0.2679491924311227;  // 2 - sqrt(3)

// Taylor series on |r| <= pi/4, where the first omitted term is below 2e-25 of the result. Each
// coefficient is 1/n! rounded to the nearest double; Horner's rule in r^2, no fused multiply-add.
double sin_reduced(double r) {
    const double w = r * r;
    const double tail =
        -0.16666666666666666 +
        w * (0.008333333333333333 +
             w * (-0.0001984126984126984 +
                  w * (2.7557319223985893e-06 +
                       w * (-2.505210838544172e-08 +
                            w * (1.6059043836821613e-10 +
                                 w * (-7.647163731819816e-13 +
                                      w * (2.8114572543455206e-15 + w * (-8.22063524662433e-18 + w * 1.9572941063391263e-20))))))));
    return r + r * w * tail;
}

double cos_reduced(double r) {
    const double w = r * r;
    const double tail =
        0.041666666666666664 +
        w * (-0.001388888888888889 +
             w * (2.48015873015873e-05 +
                  w * (-2.755731922398589e-07 +
                       w * (2.08767569878681e-09 +
                            w * (-1.1470745597729725e-11 +
                                 w * (4.779477332387385e-14 + w * (-1.5619206968586225e-16 + w * 4.110317623312165e-19)))))));
    return 1.0 - 0.5 * w + w * w * tail;
}

// -1/3, 1/5, -1/7, ... up to 1/29, highest first for Horner's rule; divided once, by the compiler.
constexpr auto kAtanCoefficients = [] {
    std::array<double, 14> c{};
    for (int i = 0; i < 14; ++i) {
        const int n = 29 - 2 * i;
        c[i] = (n % 4 == 1 ? 1.0 : -1.0) / n;
    }
    return c;
}();

// atan on [0, 1]: above tan(pi/12), atan(t) = pi/6 + atan(u) with u = (sqrt(3) t - 1) / (sqrt(3) + t),
// so |u| <= tan(pi/12) and the series u - u^3/3 + ... needs 15 terms.
double atan_unit(double t) {
    double base = 0.0;
    if (t > kTanTwelfthPi) {
        base = kSixthPi;
        t = (kSqrt3 * t - 1.0) / (kSqrt3 + t);
    }
    const double w = t * t;
    double tail = 0.0;
    for (const double coefficient : kAtanCoefficients) tail = coefficient + w * tail;
    return base + (t + t * w * tail);
}

}  // namespace

SinCos sin_cos(double x) {
    if (!std::isfinite(x)) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (x == 0.0) return {x, 1.0};  // keeps the sign of zero
    const double k = std::floor(x * kTwoOverPi + 0.5);
    const double r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
    const double s = sin_reduced(r), c = cos_reduced(r);
    switch (static_cast<long long>(k - 4.0 * std::floor(k * 0.25))) {
        case 0:
            return {s, c};
        case 1:
            return {c, -s};
        case 2:
            return {-s, -c};
        default:
            return {-c, s};
    }
}

double atan2(double y, double x) {
    if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
    if (std::isinf(x) || std::isinf(y)) return std::atan2(y, x);  // exact multiples of pi/4 everywhere
    const double ax = std::fabs(x), ay = std::fabs(y);
    double a = 0.0;
    if (ay <= ax) {
        if (ax > 0.0) a = atan_unit(ay / ax);
    } else {
        a = kHalfPi - atan_unit(ax / ay);
    }
    if (std::signbit(x)) a = kPi - a;
    return std::copysign(a, y);
}

double asin(double x) { return atan2(x, std::sqrt((1.0 - x) * (1.0 + x))); }

}  // namespace kj::portable
