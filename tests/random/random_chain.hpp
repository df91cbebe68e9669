// Random closed chains nobody designed, and an independent reference solver for them.
//
// A chain is one loop through the ground: ground -> b1 -> ... -> bn -> ground, every joint assembled
// exactly at random body poses (both anchors at one world point, the axes one world line). Spatial
// loops mix revolute, prismatic, spherical and universal joints; planar loops have revolutes and
// prismatics with parallel axes. The generator counts the mobility; the drives are chain joints.
//
// The reference works in minimal coordinates: the chain joints' values place each body by forward
// kinematics, and the closing joint's own rows (written here, not the library's) are solved by a dense
// Levenberg-Marquardt with a central-difference Jacobian, continued in small sub-steps.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace kjrandom {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

enum class Type { Revolute, Prismatic, Spherical, Universal };

inline int freedoms(Type t) { return t == Type::Spherical ? 3 : t == Type::Universal ? 2 : 1; }

struct JointSpec {
    Type type = Type::Revolute;
    int body_a = 0, body_b = 0;  // 0 is the fixed ground
    Vec3 anchor;                 // world, at assembly
    Vec3 axis, secondary_axis;   // world, at assembly (secondary: universal only)
};

struct Chain {
    uint64_t seed = 0;
    bool planar = false;
    std::vector<Eigen::Isometry3d> assembly;  // per body, world; body 0 is the ground at identity
    std::vector<JointSpec> joints;            // joint i joins body i and i+1; the last closes on the ground
    std::vector<int> drives;                  // chain joints (revolute or prismatic) the sweep drives
    int mobility = 0;                         // counted by the generator
};

// Deterministic for a seed on every platform (no standard distributions).
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
    uint64_t next();
    double uniform(double lo, double hi) { return lo + (hi - lo) * ((next() >> 11) * 0x1.0p-53); }
    int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }
    Vec3 vector3(double lo, double hi);  // each coordinate uniform in [lo, hi)
    Vec3 direction();
    Quat rotation();

private:
    uint64_t state_;
};

// A chain for this seed, or one drawn again (deterministically) until its count is consistent.
Chain generate_chain(uint64_t seed);

// Minimal coordinates of the chain joints (all but the closing joint): revolute 1 (rad), prismatic 1
// (mm), spherical 3 (rotation vector), universal 2 (rad).
class Reference {
public:
    explicit Reference(const Chain& chain);

    int coordinate_count() const { return coordinate_count_; }
    int first_coordinate(int joint) const { return offset_[joint]; }
    // World poses of every body for the coordinates q.
    void place(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) const;
    // The closing joint's rows (mm; angles times the length scale).
    Eigen::VectorXd closure(const Eigen::VectorXd& q) const;
    Eigen::MatrixXd closure_jacobian(const Eigen::VectorXd& q, const std::vector<char>& free) const;
    // Levenberg-Marquardt on the free coordinates from q; true if the closure fell below tolerance_mm.
    bool close(Eigen::VectorXd& q, const std::vector<char>& free, double tolerance_mm) const;
    // From q at the drives' current values to `drive_values` (deg or mm), in `substeps` steps; false
    // (q left at the last closed sub-step) where the chain cannot follow.
    // With `smallest_sigma`: also the smallest singular value met at the sub-steps (the path between
    // two well-conditioned poses may pass close to a singular one).
    bool continue_to(Eigen::VectorXd& q, const std::vector<double>& drive_values, int substeps, double* smallest_sigma = nullptr) const;
    void set_drives(Eigen::VectorXd& q, const std::vector<double>& drive_values) const;
    // Smallest singular value of the closure Jacobian in the free coordinates, angles taken as mm of
    // arc at the length scale: how far a residual of 1 mm can move the pose.
    double smallest_singular_value(const Eigen::VectorXd& q) const;
    // Largest distance of a body origin or joint anchor from the world origin.
    double extent(const std::vector<Eigen::Isometry3d>& poses) const;
    const std::vector<char>& free() const { return free_; }

private:
    Eigen::Isometry3d motion(int joint, const Eigen::VectorXd& q) const;  // the joint's own motion, assembly frame
    const Chain& chain_;
    std::vector<int> offset_;
    std::vector<char> free_;  // per coordinate: not a drive
    int coordinate_count_ = 0;
    double length_scale_ = 300.0;
};

}  // namespace kjrandom
