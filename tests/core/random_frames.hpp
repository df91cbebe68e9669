// Random frames for the joint tests: within 200 mm of the origin, any rotation; and the length scale
// the tests evaluate rows with.
#pragma once

#include "math/math.hpp"

#include <random>

namespace kj {

constexpr double kTestLengthScale = 300.0;

inline Frame random_frame(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Frame f;
    f.position = 200.0 * Vec3(u(rng), u(rng), u(rng));
    f.rotation = Quat(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    return f;
}

}  // namespace kj
