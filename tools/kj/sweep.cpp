#include "cli_support.hpp"
#include "commands.hpp"
#include "mechanism_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace kjcli {

namespace {

// One --drive: NAME=FROM:TO:STEP moves the joint each step; NAME=VALUE holds it there.
struct SweptDrive {
    std::string name;
    DriveTarget target;
    double from = 0.0, step = 0.0, direction = 1.0;
    long steps = 1;
    bool ranged = false;
    double at(long k) const { return ranged ? from + direction * step * static_cast<double>(k) : from; }
};

SweptDrive parse_drive(kj_mechanism_id m, const std::string& text) {
    const size_t eq = text.find('=');
    if (eq == std::string::npos) throw Failure(kUsage, "--drive " + text + ": expected NAME=FROM:TO:STEP or NAME=VALUE");
    SweptDrive d;
    d.name = text.substr(0, eq);
    d.target = drive_target_named(m, d.name);
    const size_t c1 = text.find(':', eq), c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
    if (c1 == std::string::npos) {
        d.from = number(text.substr(eq + 1), "--drive " + text);
        return d;
    }
    if (c2 == std::string::npos) throw Failure(kUsage, "--drive " + text + ": expected NAME=FROM:TO:STEP or NAME=VALUE");
    d.ranged = true;
    d.from = number(text.substr(eq + 1, c1 - eq - 1), "FROM");
    const double to = number(text.substr(c1 + 1, c2 - c1 - 1), "TO");
    d.step = std::abs(number(text.substr(c2 + 1), "STEP"));
    if (d.step == 0.0) throw Failure(kUsage, "--drive " + text + ": STEP must not be 0");
    const double count = std::floor(std::abs(to - d.from) / d.step + 1e-9) + 1.0;
    if (count > 1e8) throw Failure(kUsage, "--drive " + text + ": more than 1e8 steps");
    d.steps = static_cast<long>(count);
    d.direction = to >= d.from ? 1.0 : -1.0;
    return d;
}

// The ranged drives move together, so they must agree on the number of steps.
long common_steps(const std::vector<SweptDrive>& drives) {
    const SweptDrive* first = nullptr;
    for (const SweptDrive& d : drives) {
        if (!d.ranged) continue;
        if (first && d.steps != first->steps) {
            throw Failure(kUsage, "--drive " + first->name + " takes " + std::to_string(first->steps) + " steps and --drive " + d.name +
                                      " " + std::to_string(d.steps) + "; drives swept together need the same number");
        }
        if (!first) first = &d;
    }
    if (!first) throw Failure(kUsage, "sweep needs one --drive NAME=FROM:TO:STEP (NAME=VALUE only holds a joint)");
    return first->steps;
}

struct StepOutput {
    std::vector<double> joint_values;
    std::vector<kj_pose> poses;
    bool velocities_met = false;
    std::vector<double> joint_rates;  // per joint, deg/s or mm/s; NaN for a joint without a single value
    std::vector<kj_twist> twists;     // per body
    std::vector<std::string> clamps;  // "NAME=TARGET" of each drive clamped to its limits
};

void print_header(kj_mechanism_id m, const std::vector<SweptDrive>& drives, const SweepOutput& what) {
    const int32_t joints = count_of(m, true), bodies = count_of(m, false);
    if (what.format == "csv") {
        std::printf("step");
        for (const SweptDrive& d : drives) {
            if (d.ranged) std::printf(",%s", &d == &drives.front() || drives.size() == 1 ? "drive" : ("drive:" + d.name).c_str());
        }
        std::printf(
            ",clamped_to,converged,joint_error_mm,joint_error_deg,drive_error_mm,drive_error_deg,iterations,constraint_singularity");
        if (what.joints) {
            for (int32_t j = 0; j < joints; ++j) std::printf(",%s", name_of(m, j, true).c_str());
        }
        if (what.bodies) {
            for (int32_t b = 0; b < bodies; ++b) {
                const std::string n = name_of(m, b, false);
                for (const char* c : {"x", "y", "z", "qx", "qy", "qz", "qw"}) std::printf(",%s.%s", n.c_str(), c);
            }
        }
        if (what.velocities) {
            std::printf(",velocities_met");
            for (int32_t j = 0; j < joints; ++j) std::printf(",rate:%s", name_of(m, j, true).c_str());
            if (what.bodies) {
                for (int32_t b = 0; b < bodies; ++b) {
                    const std::string n = name_of(m, b, false);
                    for (const char* c : {"vx", "vy", "vz", "wx", "wy", "wz"}) std::printf(",%s.%s", n.c_str(), c);
                }
            }
        }
        std::printf("\n");
    } else if (what.format == "table") {
        std::printf("%8s %14s %12s %10s %10s %10s %10s %6s %10s\n", "step", "drive", "result", "joints_mm", "joints_deg", "drive_mm",
                    "drive_deg", "iters", "singular");
    } else if (what.format == "document") {
        std::printf("{\"steps\": [\n");
    }
}

void print_step(kj_mechanism_id m, const std::vector<SweptDrive>& drives, const SweepOutput& what, long k, const kj_solve_report& r,
                const StepOutput& out) {
    const int32_t joints = count_of(m, true);
    std::string clamp_list;
    for (const std::string& c : out.clamps) clamp_list += (clamp_list.empty() ? "" : ";") + c;
    if (what.format == "csv") {
        std::printf("%ld", k);
        for (const SweptDrive& d : drives) {
            if (d.ranged) std::printf(",%.17g", d.at(k));
        }
        std::printf(",%s,%d,%.6e,%.6e,%.6e,%.6e,%d,%.6e", clamp_list.c_str(), r.converged, r.structural_position_mm, r.structural_angle_deg,
                    r.drive_position_mm, r.drive_angle_deg, r.iterations, r.constraint_singularity);
        if (what.joints) {
            for (double v : out.joint_values) std::printf(",%.17g", v);
        }
        if (what.bodies) {
            for (const kj_pose& p : out.poses) {
                std::printf(",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", p.position.x, p.position.y, p.position.z, p.rotation.x,
                            p.rotation.y, p.rotation.z, p.rotation.w);
            }
        }
        if (what.velocities) {
            std::printf(",%d", out.velocities_met ? 1 : 0);
            for (double rate : out.joint_rates) std::printf(",%.17g", rate);
            if (what.bodies) {
                for (const kj_twist& t : out.twists) {
                    std::printf(",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y,
                                t.angular.z);
                }
            }
        }
        std::printf("\n");
        return;
    }
    if (what.format == "table") {
        std::printf("%8ld %14.6f %12s %10.2e %10.2e %10.2e %10.2e %6d %10.2e%s\n", k, drives.front().at(k),
                    kj_termination_string(r.termination), r.structural_position_mm, r.structural_angle_deg, r.drive_position_mm,
                    r.drive_angle_deg, r.iterations, r.constraint_singularity,
                    out.clamps.empty() ? "" : ("  clamped: " + clamp_list).c_str());
        if (what.joints) {
            for (int32_t j = 0; j < joints; ++j) std::printf("%10s %-24s %.9f\n", "", name_of(m, j, true).c_str(), out.joint_values[j]);
        }
        if (what.bodies) {
            for (size_t b = 0; b < out.poses.size(); ++b) {
                const kj_pose& p = out.poses[b];
                std::printf("%10s %-24s (%.6f, %.6f, %.6f) mm\n", "", name_of(m, static_cast<int32_t>(b), false).c_str(), p.position.x,
                            p.position.y, p.position.z);
            }
        }
        if (what.velocities) {
            for (int32_t j = 0; j < joints; ++j) {
                if (!std::isnan(out.joint_rates[j]))
                    std::printf("%10s rate:%-19s %.9f\n", "", name_of(m, j, true).c_str(), out.joint_rates[j]);
            }
            if (what.bodies) {
                for (size_t b = 0; b < out.twists.size(); ++b) {
                    const kj_twist& t = out.twists[b];
                    std::printf("%10s %-24s (%.6f, %.6f, %.6f) mm/s, (%.6f, %.6f, %.6f) deg/s\n", "",
                                name_of(m, static_cast<int32_t>(b), false).c_str(), t.linear.x, t.linear.y, t.linear.z, t.angular.x,
                                t.angular.y, t.angular.z);
                }
            }
            if (!out.velocities_met) std::printf("%10s velocities not met\n", "");
        }
        return;
    }
    // JSON: one object per line, or the elements of one document.
    std::printf("%s{\"step\": %ld, \"drive\": %.17g, \"drives\": {", what.format == "document" && k > 0 ? ",\n" : "", k,
                drives.front().at(k));
    for (size_t i = 0; i < drives.size(); ++i) std::printf("%s%s: %.17g", i ? ", " : "", quoted(drives[i].name).c_str(), drives[i].at(k));
    std::printf("}, ");
    if (!out.clamps.empty()) {
        std::printf("\"clamped_to\": {");
        for (size_t i = 0; i < out.clamps.size(); ++i) {
            const size_t eq = out.clamps[i].find('=');
            std::printf("%s%s: %s", i ? ", " : "", quoted(out.clamps[i].substr(0, eq)).c_str(), out.clamps[i].substr(eq + 1).c_str());
        }
        std::printf("}, ");
    }
    std::printf("\"report\": %s", report_json(r).c_str());
    if (what.joints) {
        std::printf(", \"joint_values\": [");
        for (int32_t j = 0; j < joints; ++j) std::printf("%s%.17g", j ? ", " : "", out.joint_values[j]);
        std::printf("]");
    }
    if (what.bodies) {
        std::printf(", \"bodies\": [");
        for (size_t b = 0; b < out.poses.size(); ++b) {
            const kj_pose& p = out.poses[b];
            std::printf("%s{\"name\": %s, \"position\": [%.17g, %.17g, %.17g], \"rotation\": [%.17g, %.17g, %.17g, %.17g]}", b ? ", " : "",
                        quoted(name_of(m, static_cast<int32_t>(b), false)).c_str(), p.position.x, p.position.y, p.position.z, p.rotation.x,
                        p.rotation.y, p.rotation.z, p.rotation.w);
        }
        std::printf("]");
    }
    if (what.velocities) {
        // JSON has no NaN: a joint without a single value's rate is null.
        std::printf(", \"velocities_met\": %s, \"joint_rates\": [", out.velocities_met ? "true" : "false");
        for (int32_t j = 0; j < joints; ++j) {
            if (std::isnan(out.joint_rates[j]))
                std::printf("%snull", j ? ", " : "");
            else
                std::printf("%s%.17g", j ? ", " : "", out.joint_rates[j]);
        }
        std::printf("]");
        if (what.bodies) {
            std::printf(", \"body_velocities\": [");
            for (size_t b = 0; b < out.twists.size(); ++b) {
                const kj_twist& t = out.twists[b];
                std::printf("%s{\"linear\": [%.17g, %.17g, %.17g], \"angular\": [%.17g, %.17g, %.17g]}", b ? ", " : "", t.linear.x,
                            t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z);
            }
            std::printf("]");
        }
    }
    std::printf(what.format == "document" ? "}" : "}\n");
}

// Per active coordinate (kj_mechanism_get_active_joints order): its rate when the swept drives move
// one STEP per second and the held ones stay.
std::vector<double> active_rates(kj_mechanism_id m, const std::vector<SweptDrive>& drives) {
    int32_t count = 0;
    check(kj_mechanism_active_joint_count(m, &count), "active joints");
    std::vector<int32_t> joints(count), coordinates(count);
    check(kj_mechanism_get_active_joints(m, joints.data(), count, &count), "active joints");
    check(kj_mechanism_get_active_coordinates(m, coordinates.data(), count, &count), "active coordinates");
    std::vector<double> rates(count, 0.0);
    for (int32_t k = 0; k < count; ++k) {
        for (const SweptDrive& d : drives) {
            if (d.ranged && d.target.joint == joints[k] && (d.target.coordinate < 0 || d.target.coordinate == coordinates[k]))
                rates[k] = d.direction * d.step;
        }
    }
    return rates;
}

// The velocities of the step's pose; not met (and NaN) where the library gives none (an open chain).
void read_velocities(kj_mechanism_id m, const std::vector<double>& rates, StepOutput& out) {
    kj_velocity_report report;
    report.struct_size = sizeof report;
    std::fill(out.joint_rates.begin(), out.joint_rates.end(), NAN);
    std::fill(out.twists.begin(), out.twists.end(), kj_twist{{NAN, NAN, NAN}, {NAN, NAN, NAN}});
    out.velocities_met = false;
    if (kj_mechanism_solve_velocities(m, rates.data(), static_cast<int32_t>(rates.size()), &report) != KJ_OK) return;
    out.velocities_met = report.met != 0;
    for (size_t j = 0; j < out.joint_rates.size(); ++j) {
        double rate = NAN;
        if (kj_joint_get_rate(m, static_cast<int32_t>(j), &rate) == KJ_OK) out.joint_rates[j] = rate;
    }
    int32_t n = 0;
    check(kj_mechanism_get_body_velocities(m, out.twists.data(), static_cast<int32_t>(out.twists.size()), &n), "body velocities");
}

}  // namespace

int sweep(const std::string& path, const std::string& keyframe, const std::vector<std::string>& drive_texts,
          const std::vector<std::string>& undrive, const StartOptions& start, const SweepOutput& what) {
    LoadedMechanism loaded(path, keyframe);
    const kj_mechanism_id m = loaded.id();
    apply_tolerance(m, start);
    clear_drives(m, undrive);
    std::vector<SweptDrive> drives;
    for (const std::string& text : drive_texts) drives.push_back(parse_drive(m, text));
    const long steps = common_steps(drives);
    // The first ranged drive leads the table and the "drive" column.
    for (size_t i = 0; i < drives.size(); ++i) {
        if (drives[i].ranged) {
            std::swap(drives[0], drives[i]);
            break;
        }
    }
    const bool progress = isatty(STDERR_FILENO) && steps > 200;
    StepOutput out;
    out.joint_values.resize(count_of(m, true));
    out.poses.resize(count_of(m, false));
    out.joint_rates.resize(out.joint_values.size());
    out.twists.resize(out.poses.size());
    const std::vector<double> rates = what.velocities ? active_rates(m, drives) : std::vector<double>();
    print_header(m, drives, what);
    long unconverged = 0, clamped_steps = 0;
    for (long k = 0; k < steps; ++k) {
        for (const SweptDrive& d : drives) set_drive(m, d.target, d.at(k), "--drive " + d.name);
        const kj_solve_report r = k == 0 ? first_solve(m, start) : solve(m);
        unconverged += r.converged ? 0 : 1;
        out.clamps.clear();
        for (const SweptDrive& d : drives) {
            double clamped_to = 0.0;
            if (drive_clamped(m, d.target, &clamped_to)) out.clamps.push_back(d.name + "=" + number_text(clamped_to));
        }
        clamped_steps += out.clamps.empty() ? 0 : 1;
        int32_t n = 0;
        check(kj_mechanism_get_joint_values(m, out.joint_values.data(), static_cast<int32_t>(out.joint_values.size()), &n), "joint values");
        check(kj_mechanism_get_body_poses(m, out.poses.data(), static_cast<int32_t>(out.poses.size()), &n), "body poses");
        if (what.velocities) read_velocities(m, rates, out);
        print_step(m, drives, what, k, r, out);
        if (progress && (k % 50 == 0 || k + 1 == steps)) {
            const int width = 40, done = static_cast<int>(width * (k + 1) / steps);
            std::fprintf(stderr, "\r[%s%s] %ld/%ld", std::string(done, '#').c_str(), std::string(width - done, ' ').c_str(), k + 1, steps);
            if (k + 1 == steps) std::fprintf(stderr, "\n");
        }
    }
    if (what.format == "document") std::printf("\n]}\n");
    if (unconverged > 0) std::fprintf(stderr, "kj: %ld of %ld steps did not converge\n", unconverged, steps);
    if (clamped_steps > 0) {
        std::fprintf(stderr, "kj: in %ld of %ld steps a drive lay beyond its joint's limits and was clamped to them\n", clamped_steps,
                     steps);
    }
    return unconverged > 0 ? kNotConverged : kOk;
}

}  // namespace kjcli
