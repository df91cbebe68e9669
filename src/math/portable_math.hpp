// sin, cos, atan2 and asin computed the same way on every platform. The C runtimes' versions (glibc,
// Windows' CRT, Apple's libm) may differ in the last bit, and the solver promises the same bits on
// every platform (docs/platforms.md), so its per-step path and the importers use these instead.
// Accuracy: within about 1 ulp of the true value for |x| below 2^20 (sin, cos).
#pragma once

namespace kj::portable {

struct SinCos {
    double sin;
    double cos;
};

SinCos sin_cos(double x);
double atan2(double y, double x);
double asin(double x);  // x in [-1, 1]

}  // namespace kj::portable
