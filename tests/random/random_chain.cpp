#include "random_chain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kjrandom {

uint64_t Random::next() {  // splitmix64
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Coordinates are drawn one statement each, last first: the order in which a call's arguments are
// evaluated is unspecified and differs between targets (GCC: last first on x86_64, first first on
// arm64), and the draws must not. The order is x86_64's, so the seeds keep the chains they had.
Vec3 Random::vector3(double lo, double hi) {
    const double z = uniform(lo, hi);
    const double y = uniform(lo, hi);
    const double x = uniform(lo, hi);
    return Vec3(x, y, z);
}

Vec3 Random::direction() {
    for (;;) {
        const Vec3 v = vector3(-1, 1);
        if (v.norm() > 0.2 && v.norm() <= 1.0) return v.normalized();
    }
}

Quat Random::rotation() {
    const auto draw4 = [this] {
        const double w = uniform(-1, 1);
        const Vec3 xyz = vector3(-1, 1);
        return Eigen::Vector4d(xyz.x(), xyz.y(), xyz.z(), w);
    };
    Eigen::Vector4d c = draw4();
    while (c.norm() < 0.2 || c.norm() > 1.0) c = draw4();
    c.normalize();
    return Quat(c(3), c(0), c(1), c(2));
}

namespace {

Vec3 perpendicular(Random& rng, const Vec3& axis) {
    for (;;) {
        const Vec3 v = rng.direction();
        const Vec3 normal_part = v - axis * axis.dot(v);
        if (normal_part.norm() > 0.2) return normal_part.normalized();
    }
}

// Joint types of one spatial loop: total freedom 6 + mobility, at most one prismatic, and no body
// between two spherical joints (it would spin idly about the line through them).
bool draw_spatial_types(Random& rng, int joint_count, int mobility, std::vector<Type>& types) {
    static constexpr Type kTypes[] = {Type::Revolute, Type::Prismatic, Type::Spherical, Type::Universal};
    for (int attempt = 0; attempt < 200; ++attempt) {
        types.clear();
        int total = 0, prismatic = 0;
        for (int j = 0; j < joint_count; ++j) {
            types.push_back(kTypes[rng.below(4)]);
            total += freedoms(types.back());
            prismatic += types.back() == Type::Prismatic ? 1 : 0;
        }
        bool idle = false;
        for (int j = 0; j + 1 < joint_count; ++j) idle = idle || (types[j] == Type::Spherical && types[j + 1] == Type::Spherical);
        if (total == 6 + mobility && prismatic <= 1 && !idle) return true;
    }
    return false;
}

Chain draw(Random& rng, uint64_t seed) {
    Chain c;
    c.seed = seed;
    c.planar = rng.below(3) == 0;
    const int moving = c.planar ? 3 + rng.below(3) : 2 + rng.below(3);
    const int joint_count = moving + 1;
    std::vector<Type> types;
    if (c.planar) {
        c.mobility = joint_count - 3;
        for (int j = 0; j < joint_count; ++j) types.push_back(rng.below(4) == 0 ? Type::Prismatic : Type::Revolute);
    } else {
        c.mobility = 1 + rng.below(3);
        if (!draw_spatial_types(rng, joint_count, c.mobility, types)) return Chain{};
    }
    // Poses and joints. A planar chain lives in the x-y plane of a random frame.
    const Quat frame = rng.rotation();
    const Vec3 normal = frame * Vec3::UnitZ();
    auto point = [&] {
        if (!c.planar) return rng.vector3(-250, 250);
        const double y = rng.uniform(-250, 250);
        const double x = rng.uniform(-250, 250);
        return Vec3(frame * Vec3(x, y, 0.0));
    };
    c.assembly.push_back(Eigen::Isometry3d::Identity());
    for (int b = 1; b <= moving; ++b) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = point();
        pose.linear() = (c.planar ? frame * Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitZ()) : rng.rotation()).toRotationMatrix();
        c.assembly.push_back(pose);
    }
    for (int j = 0; j < joint_count; ++j) {
        JointSpec s;
        s.type = types[j];
        s.body_a = j == moving ? 0 : j;
        s.body_b = j == moving ? moving : j + 1;
        s.anchor = point();
        if (c.planar) {
            s.axis = s.type == Type::Prismatic ? perpendicular(rng, normal) : normal;
        } else {
            s.axis = rng.direction();
            s.secondary_axis = perpendicular(rng, s.axis);
        }
        c.joints.push_back(s);
    }
    // Drives: chain joints with one coordinate (the closing joint is the reference's cut).
    std::vector<int> candidates;
    for (int j = 0; j < moving; ++j) {
        if (freedoms(c.joints[j].type) == 1) candidates.push_back(j);
    }
    if (static_cast<int>(candidates.size()) < c.mobility) return Chain{};
    for (int k = 0; k < c.mobility; ++k) {
        const int pick = k + rng.below(static_cast<int>(candidates.size()) - k);
        std::swap(candidates[k], candidates[pick]);
        c.drives.push_back(candidates[k]);
    }
    std::sort(c.drives.begin(), c.drives.end());
    return c;
}

int rank_of(const Eigen::MatrixXd& j) {
    if (j.cols() == 0) return 0;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
    const auto& s = svd.singularValues();
    int rank = 0;
    for (Eigen::Index k = 0; k < s.size(); ++k) rank += s(k) > 1e-7 * std::max(1.0, s(0)) ? 1 : 0;
    return rank;
}

// The generator's count holds at assembly (no special geometry), and the drives determine the rest.
bool consistent(const Chain& c) {
    if (c.joints.empty()) return false;
    const Reference ref(c);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(ref.coordinate_count());
    const std::vector<char> all(ref.coordinate_count(), 1);
    if (ref.coordinate_count() - rank_of(ref.closure_jacobian(q, all)) != c.mobility) return false;
    const Eigen::MatrixXd free = ref.closure_jacobian(q, ref.free());
    return rank_of(free) == free.cols();
}

}  // namespace

Chain generate_chain(uint64_t seed) {
    Random rng(seed);
    for (;;) {
        Chain c = draw(rng, seed);
        if (consistent(c)) return c;
    }
}

Reference::Reference(const Chain& chain) : chain_(chain) {
    const int chain_joints = static_cast<int>(chain.joints.size()) - 1;
    for (int j = 0; j < chain_joints; ++j) {
        offset_.push_back(coordinate_count_);
        coordinate_count_ += freedoms(chain.joints[j].type);
    }
    free_.assign(coordinate_count_, 1);
    for (int d : chain.drives) free_[offset_[d]] = 0;
}

Eigen::Isometry3d Reference::motion(int joint, const Eigen::VectorXd& q) const {
    const JointSpec& s = chain_.joints[joint];
    const int o = offset_[joint];
    Mat3 rotation = Mat3::Identity();
    switch (s.type) {
        case Type::Prismatic: {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translation() = q(o) * s.axis;
            return t;
        }
        case Type::Revolute:
            rotation = Eigen::AngleAxisd(q(o), s.axis).toRotationMatrix();
            break;
        case Type::Universal:
            rotation =
                Eigen::AngleAxisd(q(o), s.axis).toRotationMatrix() * Eigen::AngleAxisd(q(o + 1), s.secondary_axis).toRotationMatrix();
            break;
        case Type::Spherical: {
            const Vec3 phi = q.segment<3>(o);
            if (phi.norm() > 0) rotation = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
            break;
        }
    }
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation;
    t.translation() = s.anchor - rotation * s.anchor;
    return t;
}

void Reference::place(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) const {
    poses.assign(chain_.assembly.size(), Eigen::Isometry3d::Identity());
    Eigen::Isometry3d displacement = Eigen::Isometry3d::Identity();
    for (size_t j = 0; j + 1 < chain_.joints.size(); ++j) {
        displacement = displacement * motion(static_cast<int>(j), q);
        poses[j + 1] = displacement * chain_.assembly[j + 1];
    }
}

Eigen::VectorXd Reference::closure(const Eigen::VectorXd& q) const {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    for (size_t j = 0; j + 1 < chain_.joints.size(); ++j) d = d * motion(static_cast<int>(j), q);
    const JointSpec& s = chain_.joints.back();  // ground (A) to the last body (B)
    const Vec3 gap = d * s.anchor - s.anchor;
    const Mat3 r = d.linear();
    const double L = length_scale_;
    Eigen::VectorXd out;
    switch (s.type) {
        case Type::Spherical:
            out = gap;
            break;
        case Type::Revolute:
            out.resize(6);
            out << gap, L * (r * s.axis).cross(s.axis);
            break;
        case Type::Universal:
            out.resize(4);
            out << gap, L * (r * s.secondary_axis).dot(s.axis);
            break;
        case Type::Prismatic: {
            const Eigen::AngleAxisd aa(r);
            out.resize(6);
            out << L * aa.angle() * aa.axis(), gap - s.axis * s.axis.dot(gap);
            break;
        }
    }
    return out;
}

Eigen::MatrixXd Reference::closure_jacobian(const Eigen::VectorXd& q, const std::vector<char>& free) const {
    const Eigen::Index rows = closure(q).size();
    const int cols = static_cast<int>(std::count(free.begin(), free.end(), 1));
    Eigen::MatrixXd j(rows, cols);
    constexpr double h = 1e-6;
    int c = 0;
    Eigen::VectorXd p = q;
    for (int k = 0; k < coordinate_count_; ++k) {
        if (!free[k]) continue;
        p(k) = q(k) + h;
        const Eigen::VectorXd plus = closure(p);
        p(k) = q(k) - h;
        j.col(c++) = (plus - closure(p)) / (2 * h);
        p(k) = q(k);
    }
    return j;
}

bool Reference::close(Eigen::VectorXd& q, const std::vector<char>& free, double tolerance_mm) const {
    Eigen::VectorXd r = closure(q);
    double mu = 1e-9;
    for (int iteration = 0; iteration < 200; ++iteration) {
        if (r.cwiseAbs().maxCoeff() <= tolerance_mm) return true;
        const Eigen::MatrixXd j = closure_jacobian(q, free);
        Eigen::MatrixXd normal = j.transpose() * j;
        normal.diagonal() += mu * normal.diagonal() + Eigen::VectorXd::Constant(normal.rows(), 1e-300);
        const Eigen::VectorXd step = normal.ldlt().solve(-(j.transpose() * r));
        Eigen::VectorXd trial = q;
        for (int k = 0, c = 0; k < coordinate_count_; ++k) {
            if (free[k]) trial(k) += step(c++);
        }
        const Eigen::VectorXd trial_r = closure(trial);
        if (trial_r.squaredNorm() < r.squaredNorm()) {
            q = trial;
            r = trial_r;
            mu = std::max(1e-15, mu * 0.1);
        } else {
            mu *= 10;
            if (mu > 1e10) return false;
        }
    }
    return r.cwiseAbs().maxCoeff() <= tolerance_mm;
}

double Reference::smallest_singular_value(const Eigen::VectorXd& q) const {
    Eigen::MatrixXd j = closure_jacobian(q, free_);
    int column = 0;
    for (size_t joint = 0; joint + 1 < chain_.joints.size(); ++joint) {
        for (int k = 0; k < freedoms(chain_.joints[joint].type); ++k) {
            if (!free_[offset_[joint] + k]) continue;
            if (chain_.joints[joint].type != Type::Prismatic) j.col(column) /= length_scale_;
            ++column;
        }
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
    return svd.singularValues()(svd.singularValues().size() - 1);
}

double Reference::extent(const std::vector<Eigen::Isometry3d>& poses) const {
    double largest = 0.0;
    for (const Eigen::Isometry3d& p : poses) largest = std::max(largest, p.translation().norm());
    for (const JointSpec& s : chain_.joints) largest = std::max(largest, s.anchor.norm());
    return largest;
}

void Reference::set_drives(Eigen::VectorXd& q, const std::vector<double>& drive_values) const {
    for (size_t d = 0; d < chain_.drives.size(); ++d) {
        const int joint = chain_.drives[d];
        q(offset_[joint]) = chain_.joints[joint].type == Type::Revolute ? drive_values[d] * M_PI / 180.0 : drive_values[d];
    }
}

bool Reference::continue_to(Eigen::VectorXd& q, const std::vector<double>& drive_values, int substeps, double* smallest_sigma) const {
    std::vector<double> from(chain_.drives.size()), now(chain_.drives.size());
    for (size_t d = 0; d < chain_.drives.size(); ++d) {
        const int joint = chain_.drives[d];
        from[d] = chain_.joints[joint].type == Type::Revolute ? q(offset_[joint]) * 180.0 / M_PI : q(offset_[joint]);
    }
    for (int s = 1; s <= substeps; ++s) {
        for (size_t d = 0; d < now.size(); ++d) now[d] = from[d] + (drive_values[d] - from[d]) * s / substeps;
        Eigen::VectorXd next = q;
        set_drives(next, now);
        // 1e-11 mm, or what doubles resolve where a slider has run far out.
        const double tolerance = std::max(1e-11, 64 * std::numeric_limits<double>::epsilon() * (1000.0 + next.cwiseAbs().maxCoeff()));
        if (!close(next, free_, tolerance)) return false;
        q = next;
        if (smallest_sigma) *smallest_sigma = std::min(*smallest_sigma, smallest_singular_value(q));
    }
    return true;
}

}  // namespace kjrandom
