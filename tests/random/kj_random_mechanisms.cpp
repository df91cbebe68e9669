// Differential test on random closed chains: the library, driven along a smooth sweep, against the
// minimal-coordinate reference continued in fine sub-steps. Per step: every body's pose agrees, the
// solve is converged exactly where the reference closes (and, where it cannot, says so with the chain
// intact), inverse queries for points of the path are reachable with the path's drive values, and
// two fresh mechanisms give the same bits.
//
// Usage: kj_random_mechanisms [--seeds FIRST:END] [--steps N] [--sweeps mixed|accelerating|swinging]
// [--known FILE] [--verbose]. Exit 1 on any
// disagreement not listed in the known-findings file (seed and step per line).
#include "chain_mechanism.hpp"
#include "kinematic_joints/kj.h"
#include "random_chain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace kjrandom;

namespace {

constexpr double kPoseTolerance = 1e-8;     // mm, and deg for rotations, where the pose is well conditioned
constexpr double kNearSingular = 0.03;      // the reference's smallest singular value (mm per mm) called near singular
constexpr double kSingularPoint = 1e-3;     // ... and where two branches meet, so that either continues the path
constexpr double kMaxGrowth = 20.0;         // a sweep ends where the chain spans this many times its size
constexpr double kDriveTolerance = 1e-9;    // deg or mm, inverse answers where the point moves regularly
constexpr double kRegularPointSpeed = 2.0;  // mm per deg (or per mm): the smallest singular value called regular
// ... and below which the target sits at a fold of the point's workspace: reaching it to 1e-10 mm
// there is as ill-posed as following a drive through a singular pose.
constexpr double kFoldPointSpeed = 1e-3;
constexpr double kReferenceSubstep = 0.05;  // deg or mm per reference sub-step

struct Figures {
    int mechanisms = 0, planar = 0, swinging = 0, steps = 0, unreachable_steps = 0, inverse_queries = 0, inverse_regular = 0;
    int relaxed_steps = 0, left_scale = 0, singular_refusals = 0, inverse_other_answers = 0, inverse_local_minima = 0, inverse_at_folds = 0,
        singular_branch_choices = 0;
    int mobility_mismatches = 0, pose_disagreements = 0, branch_changes = 0, converged_mismatches = 0;
    int broken_chains = 0, inverse_unreachable = 0, inverse_value_disagreements = 0, nondeterministic = 0;
    int floating_disagreements = 0;
    long iterations = 0, substeps = 0;
    std::vector<int> step_iterations;
    double worst_position = 0, worst_rotation = 0, worst_inverse = 0, solve_ms = 0;
    int disagreements() const {
        return mobility_mismatches + pose_disagreements + branch_changes + converged_mismatches + broken_chains + inverse_unreachable +
               inverse_value_disagreements + nondeterministic + floating_disagreements;
    }
};

bool verbose = false, trace = false;
// --sweeps: every sweep accelerating (the only kind before seed-for-seed), every one swinging, or
// either, drawn per seed (the default).
enum class SweepKind { Mixed, Accelerating, Swinging };
SweepKind sweep_kind = SweepKind::Mixed;
// Findings already filed (seed step), read from --known FILE: reported, but they do not fail the run.
std::set<std::pair<uint64_t, int>> known;
int new_findings = 0;
double sigma_now = 0;  // the reference's conditioning at the current step, for the messages

void say(const Chain& c, int step, const char* what, double value) {
    const bool is_known = known.count({c.seed, step}) != 0;
    new_findings += is_known ? 0 : 1;
    if (verbose || !is_known) {
        std::printf("seed %llu step %d: %s (%.3g; sigma_min %.2g)%s\n", static_cast<unsigned long long>(c.seed), step, what, value,
                    sigma_now, is_known ? " [known]" : "");
    }
}

void read_known(const char* path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        unsigned long long seed = 0;
        int step = 0;
        if (fields >> seed >> step) known.insert({seed, step});
    }
}

std::vector<kj_pose> poses_of(kj_mechanism_id m) {
    int32_t n = 0;
    kj_mechanism_get_body_poses(m, nullptr, 0, &n);
    std::vector<kj_pose> out(n);
    kj_mechanism_get_body_poses(m, out.data(), n, &n);
    return out;
}

// Every pose in the frame of the first body (the floating chain's base).
std::vector<kj_pose> relative_to_first(const std::vector<kj_pose>& poses) {
    const auto isometry = [](const kj_pose& p) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
        t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
        return t;
    };
    const Eigen::Isometry3d base_inverse = isometry(poses.front()).inverse();
    std::vector<kj_pose> out(poses.size());
    for (size_t b = 0; b < poses.size(); ++b) {
        const Eigen::Isometry3d t = base_inverse * isometry(poses[b]);
        const Quat q(t.linear());
        out[b] = kj_pose{v3(t.translation()), kj_quat{q.x(), q.y(), q.z(), q.w()}};
    }
    return out;
}

// Largest position (mm) and rotation (deg) gaps between the library's and the reference's bodies.
std::pair<double, double> pose_gap(const std::vector<kj_pose>& lib, const std::vector<Eigen::Isometry3d>& ref) {
    double position = 0, rotation = 0;
    for (size_t b = 1; b < ref.size(); ++b) {
        const Vec3 p(lib[b].position.x, lib[b].position.y, lib[b].position.z);
        const Quat q(lib[b].rotation.w, lib[b].rotation.x, lib[b].rotation.y, lib[b].rotation.z);
        position = std::max(position, (p - ref[b].translation()).norm());
        rotation = std::max(rotation, q.angularDistance(Quat(ref[b].linear())) * 180.0 / M_PI);
    }
    return {position, rotation};
}

// The drive values of the sweep at step k, per drive one of two motions at its own rate:
// - smooth and accelerating: speed k + acceleration k^2;
// - swinging: an offset sine that turns back and forth, so that the steps shrink towards each
//   turning point, linger there and grow again after it (the drive path on which a prediction
//   through two nearly coincident solves once carried a step to another branch).
struct Sweep {
    std::vector<double> speed, acceleration;          // accelerating drives
    std::vector<double> amplitude, frequency, phase;  // swinging drives (amplitude 0: accelerating)
    std::vector<double> at(int k) const {
        std::vector<double> v(speed.size());
        for (size_t d = 0; d < v.size(); ++d) {
            v[d] = amplitude[d] != 0.0 ? amplitude[d] * (std::sin(frequency[d] * k + phase[d]) - std::sin(phase[d]))
                                       : speed[d] * k + acceleration[d] * k * k;
        }
        return v;
    }
    bool swings() const {
        return std::any_of(amplitude.begin(), amplitude.end(), [](double a) { return a != 0.0; });
    }
};

Sweep draw_sweep(const Chain& c) {
    Random rng(c.seed ^ 0x5EEDull);
    Sweep s;
    for (size_t d = 0; d < c.drives.size(); ++d) {
        s.speed.push_back((rng.below(2) ? 1 : -1) * rng.uniform(0.5, 3.0));
        s.acceleration.push_back(rng.uniform(-0.06, 0.06));
    }
    // Drawn from a stream of their own, so that an accelerating sweep keeps the draws it always had.
    Random swing(c.seed ^ 0x5A1Dull);
    const bool swinging = sweep_kind == SweepKind::Swinging || (sweep_kind == SweepKind::Mixed && swing.below(2) == 0);
    for (size_t d = 0; d < c.drives.size(); ++d) {
        const double amplitude = (swing.below(2) ? 1 : -1) * swing.uniform(2.0, 15.0);
        const double period = swing.uniform(8.0, 30.0);  // steps per swing: each drive at its own rate
        const double phase = swing.uniform(-M_PI, M_PI);
        s.amplitude.push_back(swinging ? amplitude : 0.0);
        s.frequency.push_back(2.0 * M_PI / period);
        s.phase.push_back(phase);
    }
    return s;
}

// Where the point `local` on `body` is once the reference, from q, is closed at the drive values
// `drives` (close to q's: one Levenberg-Marquardt solve, no continuation). False if it cannot close.
bool point_closed_at(const Reference& ref, const Eigen::VectorXd& q, const std::vector<double>& drives, int body, const Vec3& local,
                     Vec3& point) {
    Eigen::VectorXd p = q;
    ref.set_drives(p, drives);
    if (!ref.close(p, ref.free(), 1e-12)) return false;
    std::vector<Eigen::Isometry3d> poses;
    ref.place(p, poses);
    point = poses[body] * local;
    return true;
}

// The point's rate per unit drive along the reference path, by central differences.
double smallest_point_speed(const Reference& ref, const Eigen::VectorXd& q, const std::vector<double>& drives, int body,
                            const Vec3& local) {
    Eigen::MatrixXd rate(3, static_cast<Eigen::Index>(drives.size()));
    constexpr double h = 1e-4;
    for (size_t d = 0; d < drives.size(); ++d) {
        Vec3 ends[2];
        for (int side = 0; side < 2; ++side) {
            std::vector<double> moved = drives;
            moved[d] += side == 0 ? h : -h;
            if (!point_closed_at(ref, q, moved, body, local, ends[side])) return 0.0;
        }
        rate.col(static_cast<Eigen::Index>(d)) = (ends[0] - ends[1]) / (2 * h);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rate);
    return svd.singularValues()(svd.singularValues().size() - 1);
}

// Whether the reference, continued from q along the straight drive path to `values`, puts the point
// on the target: an inverse answer away from the path's drive values (a big step, a second
// preimage of the point) is then exact all the same.
bool reaches_target(const Reference& ref, Eigen::VectorXd q, const std::vector<double>& values, int body, const Vec3& local,
                    const Vec3& target) {
    Vec3 point;
    return ref.continue_to(q, values, 400) && point_closed_at(ref, q, values, body, local, point) && (point - target).norm() < 1e-7;
}

// Whether the reference shows an "unreachable" answer to be a strict local minimum of the point's
// distance to its target over the drive values (continued from q to `values`, then every drive moved
// by +-h alone and in pairs): a target reachable only across a rise of the distance is out of reach
// of a local solver started from the last pose, and the answer is then the closest pose near it.
bool is_local_minimum_of_distance(const Reference& ref, Eigen::VectorXd q, const std::vector<double>& values, int body, const Vec3& local,
                                  const Vec3& target) {
    constexpr double h = 1e-4;  // deg or mm: the curvature term (~h^2) far above the answer's own error (~1e-7 h)
    if (!ref.continue_to(q, values, 400)) return false;
    const auto distance_at = [&](const std::vector<double>& v, double& out) {
        Vec3 point;
        if (!point_closed_at(ref, q, v, body, local, point)) return false;
        out = (point - target).norm();
        return true;
    };
    double at_answer = 0;
    if (!distance_at(values, at_answer) || at_answer < 1e-7) return false;
    const int n = static_cast<int>(values.size());
    for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
            for (int signs = 0; signs < (i == j ? 2 : 4); ++signs) {
                std::vector<double> v = values;
                v[i] += (signs & 1) ? -h : h;
                if (j != i) v[j] += (signs & 2) ? -h : h;
                double d = 0;
                if (!distance_at(v, d) || d <= at_answer) return false;
            }
        }
    }
    return true;
}

void run_mechanism(const Chain& c, int steps, Figures& f) {
    // The floating copy must follow the same path relative to its base: nothing but the choice of
    // frame differs, since no row of a chain that floats depends on where it is.
    const kj_mechanism_id m = build_mechanism(c), twin = build_mechanism(c), floating = build_mechanism(c, true);
    if (m == KJ_NULL_MECHANISM || twin == KJ_NULL_MECHANISM || floating == KJ_NULL_MECHANISM) {
        ++f.broken_chains;
        return;
    }
    ++f.mechanisms;
    f.planar += c.planar ? 1 : 0;
    kj_validation_report v{};
    kj_mechanism_validate(m, &v);
    if (v.mobility != c.mobility) {
        ++f.mobility_mismatches;
        say(c, 0, "mobility differs from the generator's count", v.mobility);
    }
    const Reference ref(c);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(ref.coordinate_count());
    const Sweep sweep = draw_sweep(c);
    // A swinging sweep runs twice as long: through several turns, each drive at its own rate.
    const int path_steps = sweep.swings() ? 2 * steps : steps;
    f.swinging += sweep.swings() ? 1 : 0;
    Random rng(c.seed ^ 0x1A9Eull);
    std::vector<Eigen::Isometry3d> ref_poses, initial_poses;
    ref.place(q, initial_poses);
    std::vector<double> previous = sweep.at(0);
    for (int k = 1; k <= path_steps; ++k) {
        const std::vector<double> drives = sweep.at(k);
        double change = 0;
        for (size_t d = 0; d < drives.size(); ++d) change = std::max(change, std::abs(drives[d] - previous[d]));
        const int substeps = std::max(8, static_cast<int>(std::ceil(change / kReferenceSubstep)));
        const Eigen::VectorXd q_previous = q;
        double sigma_along = ref.smallest_singular_value(q);
        const bool closes = ref.continue_to(q, drives, substeps, &sigma_along);
        ref.place(q, ref_poses);
        sigma_now = ref.smallest_singular_value(q);
        if (ref.extent(ref_poses) > kMaxGrowth * ref.extent(initial_poses)) {
            ++f.left_scale;  // the library's tolerance follows the size at build time: the sweep ends here
            break;
        }

        // Near a singular pose (at the step's start, end or any reference sub-step between) the
        // continuation itself is ill-posed: there the library may also say it cannot follow (chain
        // intact), and inverse queries are not asked; a converged answer must still agree, but where
        // the branches meet (kSingularPoint) either one continues the path.
        const bool near_singular = sigma_along < kNearSingular;
        // Inverse query from the last step's pose for a point of this step's pose.
        if (closes && !near_singular && k % 3 == 0) {
            const int body = 1 + rng.below(static_cast<int>(c.assembly.size()) - 1);
            const Vec3 local = rng.vector3(-100, 100);
            const Vec3 target = ref_poses[body] * local;
            std::vector<double> values(drives.size());
            int32_t reachable = 0;
            ++f.inverse_queries;
            kj_mechanism_solve_inverse(m, body, v3(local), v3(target), values.data(), static_cast<int32_t>(values.size()), &reachable);
            const double speed = smallest_point_speed(ref, q, drives, body, local);
            if (!reachable && is_local_minimum_of_distance(ref, q_previous, values, body, local, target)) {
                ++f.inverse_local_minima;  // the inverse is a local method: a documented limit, checked here
            } else if (!reachable && speed < kFoldPointSpeed) {
                ++f.inverse_at_folds;  // the target at a fold of the point's workspace: ill-posed, as at a singular pose
            } else if (!reachable) {
                ++f.inverse_unreachable;
                say(c, k, "inverse: a point of the path reported unreachable", speed);
            }
            if (speed >= kRegularPointSpeed) {
                ++f.inverse_regular;
                double worst = 0;
                for (size_t d = 0; d < drives.size(); ++d) worst = std::max(worst, std::abs(values[d] - drives[d]));
                // The point within tolerance of its target and the chain within tolerance of closed
                // bound the drive error by about (1 + 1 / sigma_min) tolerances over the point's speed.
                const double allowed = std::max(kDriveTolerance, 10.0 * 1e-10 * (1.0 + 1.0 / ref.smallest_singular_value(q)) / speed);
                if (worst > allowed && reaches_target(ref, q_previous, values, body, local, target)) {
                    ++f.inverse_other_answers;  // another exact answer, continued to by the reference
                } else if (worst > allowed) {
                    ++f.inverse_value_disagreements;
                    say(c, k, "inverse: drive values differ from the path's", worst);
                } else {
                    f.worst_inverse = std::max(f.worst_inverse, worst);
                }
            }
        }

        for (kj_mechanism_id id : {m, twin, floating}) {
            for (size_t d = 0; d < drives.size(); ++d) kj_joint_set_drive(id, c.drives[d], drives[d]);
        }
        kj_solve_report r{}, r_twin{}, r_floating{};
        kj_mechanism_solve(m, &r);
        kj_mechanism_solve(twin, &r_twin);
        kj_mechanism_solve(floating, &r_floating);
        ++f.steps;
        f.iterations += r.iterations;
        f.step_iterations.push_back(r.iterations);
        f.substeps += r.substeps;
        f.solve_ms += r.solve_time_ms;
        if (trace) {
            std::printf(
                "seed %llu step %d: converged %d, %d iterations, %d factorizations, %d sub-steps, residual %.2e mm; reference sigma_min "
                "%.2g along the step\n",
                static_cast<unsigned long long>(c.seed), k, r.converged, r.iterations, r.factorizations, r.substeps, r.residual_mm,
                sigma_along);
        }
        const std::vector<kj_pose> lib = poses_of(m), lib_twin = poses_of(twin);
        if (std::memcmp(lib.data(), lib_twin.data(), lib.size() * sizeof(kj_pose)) != 0 || r.iterations != r_twin.iterations) {
            ++f.nondeterministic;
            say(c, k, "two fresh mechanisms differ", 0);
        }
        if (!closes) {
            // The reference cannot follow: the library must say so and keep its chain closed.
            ++f.unreachable_steps;
            if (r.converged) {
                ++f.converged_mismatches;
                say(c, k, "converged where the continued branch cannot close", r.residual_mm);
            }
            if (r.structural_residual_mm > 1e-9) {
                ++f.broken_chains;
                say(c, k, "chain left open", r.structural_residual_mm);
            }
            break;
        }
        if (!r.converged) {
            if (near_singular && r.structural_residual_mm <= 1e-9) {
                ++f.singular_refusals;
            } else {
                ++f.converged_mismatches;
                say(c, k, "not converged where the reference closes", r.residual_mm);
            }
            break;
        }
        const auto [position, rotation] = pose_gap(lib, ref_poses);
        if (position > 1e-3 && sigma_along < kSingularPoint) {
            ++f.singular_branch_choices;  // the branches meet on this step: either is its continuation
            break;
        }
        if (position > 1e-3) {
            ++f.branch_changes;
            say(c, k, "on another branch than the continuation, mm", position);
            break;
        }
        f.worst_position = std::max(f.worst_position, position);  // on the same branch
        f.worst_rotation = std::max(f.worst_rotation, rotation);
        // Where the pose is ill-conditioned, a residual r within tolerance moves it by up to about
        // r / sigma_min: that much (times 30, for the rows and the lever arms) is agreement too.
        const double allowed = std::max(kPoseTolerance, 30.0 * (r.residual_mm + 1e-11) / ref.smallest_singular_value(q));
        f.relaxed_steps += allowed > kPoseTolerance ? 1 : 0;
        if (position > allowed || rotation > allowed) {
            ++f.pose_disagreements;
            say(c, k, "pose differs from the reference, mm", position);
        }
        const auto [floating_position, floating_rotation] = pose_gap(relative_to_first(poses_of(floating)), ref_poses);
        if (!r_floating.converged && near_singular && r_floating.structural_residual_mm <= 1e-9) {
            ++f.singular_refusals;
            break;
        }
        if (!r_floating.converged || floating_position > allowed || floating_rotation > allowed) {
            ++f.floating_disagreements;
            say(c, k, r_floating.converged ? "floating: pose relative to its base differs, mm" : "floating: not converged",
                floating_position);
            break;
        }

        previous = drives;
    }
    kj_mechanism_destroy(m);
    kj_mechanism_destroy(twin);
    kj_mechanism_destroy(floating);
}

}  // namespace

int main(int argc, char** argv) {
    uint64_t first = 0, end = 300;
    int steps = 24;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--seeds" && i + 1 < argc) {
            const std::string range = argv[++i];
            const size_t colon = range.find(':');
            first = std::strtoull(range.substr(0, colon).c_str(), nullptr, 10);
            end = colon == std::string::npos ? first + 1 : std::strtoull(range.substr(colon + 1).c_str(), nullptr, 10);
        } else if (arg == "--steps" && i + 1 < argc) {
            steps = std::atoi(argv[++i]);
        } else if (arg == "--known" && i + 1 < argc) {
            read_known(argv[++i]);
        } else if (arg == "--sweeps" && i + 1 < argc) {
            const std::string kind = argv[++i];
            sweep_kind = kind == "accelerating" ? SweepKind::Accelerating : kind == "swinging" ? SweepKind::Swinging : SweepKind::Mixed;
        } else if (arg == "--trace") {
            trace = verbose = true;
        } else if (arg == "--verbose") {
            verbose = true;
        } else {
            std::fprintf(stderr,
                         "usage: kj_random_mechanisms [--seeds FIRST:END] [--steps N] [--sweeps mixed|accelerating|swinging] [--known "
                         "FILE] [--verbose]\n");
            return 2;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    Figures f;
    for (uint64_t seed = first; seed < end; ++seed) run_mechanism(generate_chain(seed), steps, f);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "seeds %llu:%llu: %d mechanisms (%d planar, %d on swinging sweeps), %d steps (%d where the branch cannot close), %d inverse "
        "queries (%d regular)\n",
        static_cast<unsigned long long>(first), static_cast<unsigned long long>(end), f.mechanisms, f.planar, f.swinging, f.steps,
        f.unreachable_steps, f.inverse_queries, f.inverse_regular);
    std::printf(
        "inverse answers away from the path's drive values that the reference confirms exact: %d; \"unreachable\" answers it "
        "confirms a local minimum of the distance: %d; at a fold of the point's workspace (speed below %g mm per unit): %d\n",
        f.inverse_other_answers, f.inverse_local_minima, kFoldPointSpeed, f.inverse_at_folds);
    std::printf(
        "steps compared at the conditioning's bound (above 1e-8): %d; sweeps ended where the chain outgrew %gx its size: %d, "
        "where the library stopped near a singular pose (chain intact): %d, where the path met a singular pose and the "
        "library took the other branch: %d\n",
        f.relaxed_steps, kMaxGrowth, f.left_scale, f.singular_refusals, f.singular_branch_choices);
    std::printf(
        "disagreements: %d (mobility %d, pose %d, branch %d, converged %d, open chain %d, inverse unreachable %d, inverse values %d, "
        "nondeterministic %d, floating %d)\n",
        f.disagreements(), f.mobility_mismatches, f.pose_disagreements, f.branch_changes, f.converged_mismatches, f.broken_chains,
        f.inverse_unreachable, f.inverse_value_disagreements, f.nondeterministic, f.floating_disagreements);
    std::printf(
        "worst gaps: pose %.2e mm, %.2e deg; inverse %.2e; library per step: %.2f iterations, %.2f sub-steps, %.1f us; %.1f s in all\n",
        f.worst_position, f.worst_rotation, f.worst_inverse, f.steps ? double(f.iterations) / f.steps : 0.0,
        f.steps ? double(f.substeps) / f.steps : 0.0, f.steps ? 1000.0 * f.solve_ms / f.steps : 0.0, seconds);
    if (!f.step_iterations.empty()) {
        std::sort(f.step_iterations.begin(), f.step_iterations.end());
        const auto at = [&](double share) { return f.step_iterations[static_cast<size_t>(share * (f.step_iterations.size() - 1))]; };
        std::printf("iterations per step: median %d, 90th percentile %d, 99th %d, largest %d\n", at(0.5), at(0.9), at(0.99), at(1.0));
    }
    std::printf("findings not in the known list: %d\n", new_findings);
    return new_findings == 0 ? 0 : 1;
}
