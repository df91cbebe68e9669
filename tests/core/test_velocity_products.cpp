// Every joint type's velocity products (MovingRowBlock, MovingValueRow) against second differences of its own rows
// as the two bodies move with constant velocities: origins along straight lines, frames turning at
// constant angular velocities. The rows' Jacobians are not used, so this checks the products alone.
#include "joints/joint_type.hpp"
#include "math/math.hpp"
#include "random_frames.hpp"

#include <gtest/gtest.h>

#include <random>

namespace kj {
namespace {

constexpr double kLength = kTestLengthScale;

RowMotion random_motion(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RowMotion m;
    m.linear_a = 150.0 * Vec3(u(rng), u(rng), u(rng));
    m.angular_a = 1.5 * Vec3(u(rng), u(rng), u(rng));
    m.linear_b = 150.0 * Vec3(u(rng), u(rng), u(rng));
    m.angular_b = 1.5 * Vec3(u(rng), u(rng), u(rng));
    return m;
}

// The frame at time t moving with origin velocity `linear` and angular velocity `angular`.
Frame moved(const Frame& f, const Vec3& linear, const Vec3& angular, double t) {
    return Frame{f.position + t * linear, quat_exp(t * angular).toRotationMatrix() * f.rotation};
}

// Second difference of `row(t)` at t = 0 with Richardson's step (h and h/2): error O(h^4).
template <class Row>
double second_derivative(Row row, double h) {
    const auto at = [&](double step) { return (row(step) - 2.0 * row(0.0) + row(-step)) / (step * step); };
    return (4.0 * at(0.5 * h) - at(h)) / 3.0;
}

JointSpec spec_of(JointType type) {
    JointSpec spec;
    spec.type = type;
    spec.anchor_a = Vec3(30, -20, 10);
    spec.anchor_b = Vec3(-5, 40, 25);
    spec.axis_a = Vec3(0.3, 0.5, 0.8);
    spec.axis_b = Vec3(1, -0.6, 0).normalized();
    spec.lead = -7.0;  // screw: a left-handed thread
    return spec;
}

class VelocityProduct : public ::testing::TestWithParam<JointType> {};

// At poses away from the assembled one (the products hold anywhere, as the rows' Jacobians do).
TEST_P(VelocityProduct, StructuralAndScalarRowsMatchSecondDifferences) {
    std::mt19937 rng(23);
    const JointTypeOps& ops = joint_type_ops(GetParam());
    const double h = 1e-3;  // s
    for (int trial = 0; trial < 20; ++trial) {
        const JointSpec spec = spec_of(GetParam());
        JointGeometry g;
        ops.freeze(spec, random_frame(rng), random_frame(rng), g);
        const Frame a = random_frame(rng), b = random_frame(rng);
        const RowMotion m = random_motion(rng);
        const auto frame_a = [&](double t) { return moved(a, m.linear_a, m.angular_a, t); };
        const auto frame_b = [&](double t) { return moved(b, m.linear_b, m.angular_b, t); };

        MovingRowBlock block(m);
        ops.moving_structure(g, a, b, kLength, block);
        for (int k = 0; k < block.count; ++k) {
            const auto residual = [&](double t) {
                RowBlock at;
                ops.structure(g, frame_a(t), frame_b(t), kLength, at);
                return at.residual(k);
            };
            // The screw's row jumps by a lead where the nearest turn of the thread changes.
            if (std::abs(residual(h) - residual(-h)) > 0.5 * std::abs(spec.lead)) continue;
            const double numeric = second_derivative(residual, h);
            EXPECT_NEAR(block.velocity_product(k), numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
                << ops.name << " trial " << trial << " row " << k;
        }
        for (int coordinate = 0; coordinate < ops.scalar_coordinates; ++coordinate) {
            MovingValueRow row(m);
            scalar_coordinate_row(ops, g, a, b, kLength, coordinate, row);
            // The turn wraps at a half turn: away from it, the value is smooth over the steps.
            if (std::abs(row.value) > 3.0) continue;
            const double numeric = second_derivative(
                [&](double t) {
                    JointValueRow at;
                    scalar_coordinate_row(ops, g, frame_a(t), frame_b(t), kLength, coordinate, at);
                    return at.row_scale * at.value;
                },
                h);
            EXPECT_NEAR(row.velocity_product, numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
                << ops.name << " trial " << trial << " coordinate " << coordinate;
        }
    }
}

// The rows and their Jacobians are the same bits with or without the products.
TEST_P(VelocityProduct, MovingRowsAreTheSolversRows) {
    std::mt19937 rng(5);
    const JointTypeOps& ops = joint_type_ops(GetParam());
    JointGeometry g;
    ops.freeze(spec_of(GetParam()), random_frame(rng), random_frame(rng), g);
    const Frame a = random_frame(rng), b = random_frame(rng);
    RowBlock plain;
    plain.residual.setZero();
    plain.jac_a.setZero();
    plain.jac_b.setZero();
    const RowMotion m = random_motion(rng);
    MovingRowBlock moving(m);
    moving.residual.setZero();
    moving.jac_a.setZero();
    moving.jac_b.setZero();
    ops.structure(g, a, b, kLength, plain);
    ops.moving_structure(g, a, b, kLength, moving);
    EXPECT_EQ(plain.count, moving.count) << ops.name;
    EXPECT_EQ(plain.angular, moving.angular) << ops.name;
    EXPECT_TRUE(plain.residual == moving.residual && plain.jac_a == moving.jac_a && plain.jac_b == moving.jac_b) << ops.name;
}

INSTANTIATE_TEST_SUITE_P(AllTypes, VelocityProduct,
                         ::testing::Values(JointType::Revolute, JointType::Prismatic, JointType::Spherical, JointType::Universal,
                                           JointType::Cylindrical, JointType::Planar, JointType::Screw, JointType::PointOnLine,
                                           JointType::PointInPlane, JointType::Distance),
                         [](const auto& info) { return std::string(joint_type_ops(info.param).name); });

}  // namespace
}  // namespace kj
