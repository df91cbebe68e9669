// The platform-independent sin, cos, atan2 and asin against the C runtime's (within 2 ulp, which the
// runtime is within 1 of the truth), identities, and the exact values at the quadrant boundaries.
#include "math/portable_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace {

using kj::portable::asin;
using kj::portable::atan2;
using kj::portable::sin_cos;

double ulps_apart(double a, double b) {
    if (a == b) return 0.0;
    const double scale = std::max(std::fabs(a), std::fabs(b));
    return std::fabs(a - b) / (std::nextafter(scale, INFINITY) - scale);
}

// Where the runtime's own value is near zero, its ulp says little; compare absolutely against 1.
double error_in_ulps(double value, double reference) {
    return std::min(ulps_apart(value, reference), std::fabs(value - reference) / std::numeric_limits<double>::epsilon());
}

TEST(PortableMath, SinAndCosAgreeWithTheRuntimeWithinTwoUlpOverManyTurns) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> angle(-2000.0, 2000.0);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const double x = i < 1000 ? (i - 500) * 1e-3 : angle(random);
        const auto [s, c] = sin_cos(x);
        worst = std::max({worst, error_in_ulps(s, std::sin(x)), error_in_ulps(c, std::cos(x))});
        ASSERT_NEAR(s * s + c * c, 1.0, 1e-15) << x;
    }
    EXPECT_LE(worst, 2.0);
    std::printf("largest gap from the runtime's sin and cos: %.2f ulp\n", worst);
}

TEST(PortableMath, Atan2AgreesWithTheRuntimeInEveryQuadrant) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const double y = coordinate(random), x = coordinate(random) * (i % 3 == 0 ? 1e-6 : 1.0);
        worst = std::max(worst, error_in_ulps(atan2(y, x), std::atan2(y, x)));
    }
    EXPECT_LE(worst, 2.0);
    std::printf("largest gap from the runtime's atan2: %.2f ulp\n", worst);
}

TEST(PortableMath, Atan2InvertsSinCos) {
    for (int i = -3000; i <= 3000; ++i) {
        const double t = i * (std::numbers::pi / 3000.0) * 0.999999;
        const auto [s, c] = sin_cos(t);
        EXPECT_NEAR(atan2(s, c), t, 4e-16 * std::max(1.0, std::fabs(t))) << t;
    }
}

TEST(PortableMath, ExactValuesAndSignedZeros) {
    EXPECT_EQ(sin_cos(0.0).sin, 0.0);
    EXPECT_EQ(sin_cos(0.0).cos, 1.0);
    EXPECT_TRUE(std::signbit(sin_cos(-0.0).sin));
    EXPECT_EQ(atan2(0.0, 1.0), 0.0);
    EXPECT_TRUE(std::signbit(atan2(-0.0, 1.0)));
    EXPECT_EQ(atan2(0.0, -1.0), std::numbers::pi);
    EXPECT_EQ(atan2(-0.0, -1.0), -std::numbers::pi);
    EXPECT_EQ(atan2(1.0, 0.0), std::numbers::pi / 2);
    EXPECT_EQ(atan2(0.0, -0.0), std::numbers::pi);
    EXPECT_LE(ulps_apart(atan2(1.0, 1.0), std::numbers::pi / 4), 1.0);
    EXPECT_EQ(asin(1.0), std::numbers::pi / 2);
    EXPECT_EQ(asin(-1.0), -std::numbers::pi / 2);
    EXPECT_LE(ulps_apart(asin(0.5), std::numbers::pi / 6), 1.0);
    EXPECT_TRUE(std::isnan(sin_cos(INFINITY).sin));
    EXPECT_TRUE(std::isnan(atan2(NAN, 1.0)));
}

}  // namespace
