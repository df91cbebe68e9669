// Every joint type's Jacobian blocks against central finite differences of its own residual.
#include "joints/joint_type.hpp"
#include "linear/block_system.hpp"
#include "math/math.hpp"
#include "random_frames.hpp"

#include <gtest/gtest.h>

#include <random>

namespace kj {
namespace {

constexpr double kLength = kTestLengthScale;

Frame perturbed(const Frame& f, const Eigen::Matrix<double, 6, 1>& x) {
    Frame out = f;
    out.position += x.head<3>();
    out.rotation = quat_exp(x.tail<3>() / kLength).toRotationMatrix() * f.rotation;
    return out;
}

class JointJacobian : public ::testing::TestWithParam<JointType> {};

TEST_P(JointJacobian, StructuralRowsMatchFiniteDifferences) {
    std::mt19937 rng(7);
    const JointTypeOps& ops = joint_type_ops(GetParam());
    for (int trial = 0; trial < 20; ++trial) {
        JointSpec spec;
        spec.type = GetParam();
        spec.anchor_a = Vec3(30, -20, 10);
        spec.anchor_b = Vec3(-5, 40, 25);
        spec.axis_a = Vec3(0.3, 0.5, 0.8);
        spec.axis_b = Vec3(1, -0.6, 0).normalized();
        spec.lead = -7.0;  // screw: a left-handed thread
        JointGeometry g;
        const Frame a0 = random_frame(rng), b0 = random_frame(rng);
        ops.freeze(spec, a0, b0, g);
        const Frame a = random_frame(rng), b = random_frame(rng);  // away from the assembled pose
        RowBlock block;
        ops.structure(g, a, b, kLength, block);
        ASSERT_EQ(block.count, ops.structural_rows);
        const double h = 1e-5;
        for (int side = 0; side < 2; ++side) {
            for (int c = 0; c < 6; ++c) {
                Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Zero();
                dx(c) = h;
                RowBlock plus, minus;
                ops.structure(g, side == 0 ? perturbed(a, dx) : a, side == 1 ? perturbed(b, dx) : b, kLength, plus);
                ops.structure(g, side == 0 ? perturbed(a, -dx) : a, side == 1 ? perturbed(b, -dx) : b, kLength, minus);
                for (int k = 0; k < block.count; ++k) {
                    const double numeric = (plus.residual(k) - minus.residual(k)) / (2 * h);
                    const double analytic = side == 0 ? block.jac_a(k, c) : block.jac_b(k, c);
                    EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << ops.name << " row " << k << " col " << c;
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllTypes, JointJacobian,
                         ::testing::Values(JointType::Revolute, JointType::Prismatic, JointType::Spherical, JointType::Universal,
                                           JointType::Cylindrical, JointType::Planar, JointType::Screw, JointType::PointOnLine,
                                           JointType::PointInPlane, JointType::Distance));

// The value row's Jacobian is exact while the axes are aligned: check it at an aligned pose.
TEST(JointValue, ValueRowsMatchFiniteDifferencesWhenAligned) {
    for (JointType type :
         {JointType::Revolute, JointType::Prismatic, JointType::Cylindrical, JointType::Planar, JointType::Screw, JointType::PointOnLine}) {
        const JointTypeOps& ops = joint_type_ops(type);
        JointSpec spec;
        spec.type = type;
        spec.axis_a = Vec3(0, 0.6, 0.8);
        spec.anchor_a = Vec3(10, 0, 0);
        spec.lead = 4.0;
        JointGeometry g;
        const Frame a0, b0;
        ops.freeze(spec, a0, b0, g);
        Frame b = b0;
        b.rotation = Eigen::AngleAxisd(0.7, spec.axis_a.normalized()).toRotationMatrix();
        b.position = Eigen::AngleAxisd(0.7, spec.axis_a.normalized()) * (-spec.anchor_a) + spec.anchor_a + 25.0 * spec.axis_a.normalized();
        JointValueRow row;
        ops.value_row(g, a0, b, kLength, row);
        const double h = 1e-6;
        for (int c = 0; c < 6; ++c) {
            Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Zero();
            dx(c) = h;
            JointValueRow plus, minus;
            ops.value_row(g, a0, perturbed(b, dx), kLength, plus);
            ops.value_row(g, a0, perturbed(b, -dx), kLength, minus);
            const double numeric = row.row_scale * (plus.value - minus.value) / (2 * h);
            EXPECT_NEAR(row.jac_b(c), numeric, 1e-6) << ops.name << " col " << c;
        }
    }
}

// The other scalar coordinates (a cylindrical joint's slide, a planar joint's x and y) are exact at
// any pose: their rows against finite differences on both bodies away from the assembled pose, and
// their values against the joint's reported coordinates.
TEST(JointCoordinateRows, SlideRowsMatchFiniteDifferencesAnywhere) {
    std::mt19937 rng(11);
    for (JointType type : {JointType::Cylindrical, JointType::Planar}) {
        const JointTypeOps& ops = joint_type_ops(type);
        for (int trial = 0; trial < 10; ++trial) {
            JointSpec spec;
            spec.type = type;
            spec.anchor_a = Vec3(30, -20, 10);
            spec.anchor_b = Vec3(-5, 40, 25);
            spec.axis_a = Vec3(0.3, 0.5, 0.8);
            JointGeometry g;
            ops.freeze(spec, random_frame(rng), random_frame(rng), g);
            const Frame a = random_frame(rng), b = random_frame(rng);
            double reported[kMaxJointCoordinates];
            ops.coordinates(g, a, b, reported);
            for (int coordinate = 0; coordinate < ops.scalar_coordinates; ++coordinate) {
                if (coordinate == ops.value_coordinate) continue;
                JointValueRow row;
                ops.coordinate_row(g, a, b, kLength, coordinate, row);
                EXPECT_NEAR(row.value, reported[coordinate], 1e-9) << ops.name << " " << coordinate;
                const double h = 1e-5;
                for (int side = 0; side < 2; ++side) {
                    for (int c = 0; c < 6; ++c) {
                        Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Zero();
                        dx(c) = h;
                        JointValueRow plus, minus;
                        ops.coordinate_row(g, side == 0 ? perturbed(a, dx) : a, side == 1 ? perturbed(b, dx) : b, kLength, coordinate,
                                           plus);
                        ops.coordinate_row(g, side == 0 ? perturbed(a, -dx) : a, side == 1 ? perturbed(b, -dx) : b, kLength, coordinate,
                                           minus);
                        const double numeric = row.row_scale * (plus.value - minus.value) / (2 * h);
                        const double analytic = side == 0 ? row.jac_a(c) : row.jac_b(c);
                        EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
                            << ops.name << " " << coordinate << " col " << c;
                    }
                }
            }
        }
    }
}

// Assembly moves tree joints along their motion axes: a small step along any of them keeps the
// joint's rows at zero, and a drivable joint's value moves with its own axis only, by the step.
TEST(JointCoordinates, MotionAxesMoveTheirOwnCoordinateAndKeepTheJointClosed) {
    for (int index = 0; index < kJointTypeCount; ++index) {
        const JointType type = static_cast<JointType>(index);
        const JointTypeOps& ops = joint_type_ops(type);
        JointSpec spec;
        spec.type = type;
        spec.anchor_a = Vec3(30, -20, 10);
        spec.anchor_b = type == JointType::Distance ? Vec3(-5, 40, 25) : Vec3::Zero();
        spec.axis_a = Vec3(0.3, 0.5, 0.8);
        spec.axis_b = type == JointType::Universal ? Vec3(0.8, 0, -0.3) : Vec3::Zero();
        spec.lead = 6.0;
        Frame a;
        a.rotation = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
        a.position = Vec3(5, 6, 7);
        Frame b;
        b.rotation = Eigen::AngleAxisd(-0.3, Vec3(3, -1, 2).normalized()).toRotationMatrix();
        b.position = a.position + a.rotation * spec.anchor_a - b.rotation * spec.anchor_b;  // anchors meet
        if (type == JointType::Distance) b.position += Vec3(0, 0, 80);                      // a rod of 80 mm
        if (type == JointType::Universal)
            spec.axis_b = b.rotation.transpose() * (a.rotation * Vec3(0.8, 0, -0.3).cross(spec.axis_a)).normalized();
        JointGeometry g;
        ops.freeze(spec, a, b, g);
        MotionAxis axes[kMaxJointCoordinates];
        const int count = ops.motion_axes(g, a, b, axes);
        ASSERT_EQ(count, ops.coordinate_count) << ops.name;
        double before[kMaxJointCoordinates] = {};
        ASSERT_EQ(ops.coordinates(g, a, b, before), count) << ops.name;
        const double h = 1e-6;
        for (int k = 0; k < count; ++k) {
            Frame moved = b;
            const Vec3 pivot =
                axes[k].about_anchor_b ? Vec3(b.position + b.rotation * g.anchor_b) : Vec3(a.position + a.rotation * g.anchor_a);
            if (axes[k].rotation) {
                const Mat3 turn = Eigen::AngleAxisd(h, axes[k].axis).toRotationMatrix();
                moved.rotation = turn * b.rotation;
                moved.position = pivot + turn * (b.position - pivot) + axes[k].pitch * h * axes[k].axis;
            } else {
                moved.position += h * axes[k].axis;
            }
            RowBlock rows;
            ops.structure(g, a, moved, kLength, rows);
            for (int r = 0; r < rows.count; ++r) EXPECT_NEAR(rows.residual(r), 0.0, 1e-9) << ops.name << " axis " << k << " row " << r;
            double after[kMaxJointCoordinates] = {};
            ops.coordinates(g, a, moved, after);
            if (!ops.drivable()) continue;
            const int c = ops.value_coordinate;
            EXPECT_NEAR((after[c] - before[c]) / h, c == k ? 1.0 : 0.0, 1e-6) << ops.name << " axis " << k;
        }
    }
}

TEST(BlockSystem, CholmodAndDenseAgreeOnARandomChain) {
    BlockPattern pattern;
    pattern.block_count = 5;
    for (int i = 0; i + 1 < 5; ++i) pattern.off_diagonal.emplace_back(i, i + 1);
    pattern.off_diagonal.emplace_back(0, 4);  // a loop
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // A = J^T J from a random J with the pattern's blocks, plus a ridge: positive definite.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(60, 30);
    int row = 0;
    for (const auto& [i, j] : pattern.off_diagonal) {
        for (int r = 0; r < 12 && row < 60; ++r, ++row) {
            for (int c = 0; c < 6; ++c) {
                J(row, 6 * i + c) = u(rng);
                J(row, 6 * j + c) = u(rng);
            }
        }
    }
    const Eigen::MatrixXd A = J.transpose() * J;
    std::vector<Mat6> diagonal(5), off;
    for (int b = 0; b < 5; ++b) diagonal[b] = A.block<6, 6>(6 * b, 6 * b);
    for (const auto& [i, j] : pattern.off_diagonal) off.push_back(A.block<6, 6>(6 * i, 6 * j));
    auto sparse = make_cholmod_system(pattern);
    auto dense = make_dense_system(pattern);
    ASSERT_TRUE(sparse->factorize(diagonal, off, 1e-3));
    ASSERT_TRUE(dense->factorize(diagonal, off, 1e-3));
    Eigen::VectorXd rhs = Eigen::VectorXd::Random(30), xs(30), xd(30);
    sparse->solve(rhs, xs);
    dense->solve(rhs, xd);
    EXPECT_LT((xs - xd).norm(), 1e-9 * xd.norm());
    const Eigen::MatrixXd ridge = A + 1e-3 * Eigen::MatrixXd::Identity(30, 30);
    EXPECT_LT((ridge * xs - rhs).norm(), 1e-9 * rhs.norm());
}

// The sparse backends against the dense one over several factorizations of new values (the CHOLMOD
// system refactors on its captured pattern after the first; the block Cholesky on its symbolic
// blocks), and an indefinite matrix refused without spoiling the next factorization.
using SystemFactory = std::unique_ptr<BlockSystem> (*)(const BlockPattern&);
class SparseBackend : public ::testing::TestWithParam<SystemFactory> {};

TEST_P(SparseBackend, RepeatedFactorizationsMatchDense) {
    BlockPattern pattern;
    pattern.block_count = 7;
    for (int i = 0; i + 1 < 7; ++i) pattern.off_diagonal.emplace_back(i, i + 1);
    pattern.off_diagonal.emplace_back(0, 6);
    pattern.off_diagonal.emplace_back(2, 5);  // two loops: fill outside the band
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto blocks_of = [&](const Eigen::MatrixXd& A, std::vector<Mat6>& diagonal, std::vector<Mat6>& off) {
        diagonal.assign(7, Mat6::Zero());
        off.clear();
        for (int b = 0; b < 7; ++b) diagonal[b] = A.block<6, 6>(6 * b, 6 * b);
        for (const auto& [i, j] : pattern.off_diagonal) off.push_back(A.block<6, 6>(6 * i, 6 * j));
    };
    auto random_normal_matrix = [&]() {
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(96, 42);
        int row = 0;
        for (const auto& [i, j] : pattern.off_diagonal) {
            for (int r = 0; r < 12; ++r, ++row) {
                for (int c = 0; c < 6; ++c) {
                    J(row, 6 * i + c) = u(rng);
                    J(row, 6 * j + c) = u(rng);
                }
            }
        }
        return Eigen::MatrixXd(J.transpose() * J);
    };
    auto sparse = GetParam()(pattern);
    auto dense = make_dense_system(pattern);
    std::vector<Mat6> diagonal, off;
    for (int round = 0; round < 4; ++round) {  // round 0: CHOLMOD; then the captured pattern
        const Eigen::MatrixXd A = random_normal_matrix();
        blocks_of(A, diagonal, off);
        ASSERT_TRUE(sparse->factorize(diagonal, off, 1e-6)) << round;
        ASSERT_TRUE(dense->factorize(diagonal, off, 1e-6)) << round;
        Eigen::VectorXd rhs = Eigen::VectorXd::Random(42), xs(42), xd(42);
        sparse->solve(rhs, xs);
        dense->solve(rhs, xd);
        EXPECT_LT((xs - xd).norm(), 1e-8 * xd.norm()) << round;
        const Eigen::MatrixXd ridge = A + 1e-6 * Eigen::MatrixXd::Identity(42, 42);
        EXPECT_LT((ridge * xs - rhs).norm(), 1e-9 * rhs.norm()) << round;
        EXPECT_GT(sparse->reciprocal_condition(), 0.0);
        EXPECT_LE(sparse->reciprocal_condition(), 1.0);
    }
    Eigen::MatrixXd indefinite = random_normal_matrix();
    indefinite(20, 20) = -50.0;
    blocks_of(indefinite, diagonal, off);
    EXPECT_FALSE(sparse->factorize(diagonal, off, 0.0));
    blocks_of(random_normal_matrix(), diagonal, off);
    EXPECT_TRUE(sparse->factorize(diagonal, off, 1e-6));  // usable again after a refusal
}

INSTANTIATE_TEST_SUITE_P(CholmodAndBlock, SparseBackend, ::testing::Values(&make_cholmod_system, &make_block_cholesky_system));

TEST(Rotation, ExponentialAndLogarithmAreInverse) {
    const Vec3 v(0.3, -1.2, 2.0);
    EXPECT_LT((quat_log(quat_exp(v)) - v).norm(), 1e-12);
    EXPECT_LT((quat_log(quat_exp(Vec3(1e-14, 0, 0))) - Vec3(1e-14, 0, 0)).norm(), 1e-20);
}

}  // namespace
}  // namespace kj
