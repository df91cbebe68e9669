// Simbody on delta19 as its users model it (docs/reference-mechanisms.md, "How the peers are modelled"): a spanning tree of Pin, Universal,
// Slider and Ball mobilizers, six Constraint::Ball closures, SI units. Two ways to place it per step:
// the drives prescribed (Motion::Sinusoid is the reference trajectory exactly) and System::projectQ,
// or the driven mobilizers locked at their targets and Assembler::assemble.
// Built without NDEBUG: Debian's Simbody crashes in realizeTopology() when callers define it.
#include "delta19_geometry.hpp"
#include "peer_result.hpp"
#include "timing.hpp"

#include <Simbody.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace kjbench {
namespace {

using namespace delta19;
using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

Vec3 s(V3 a) { return Vec3(a.x, a.y, a.z); }

// A rotation whose x and y axes are the given (orthonormal) directions.
Rotation frame_xy(V3 x, V3 y) {
    const V3 z = cross(x, y);
    return Rotation(SimTK::Mat33(x.x, y.x, z.x, x.y, y.y, z.y, x.z, y.z, z.z), true);
}
// A rotation whose z axis is the given direction (pin axes).
Rotation frame_z(V3 z) {
    const V3 helper = std::abs(z.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
    const V3 x = normalized(cross(helper, z));
    return frame_xy(x, cross(z, x));
}

SimTK::Body::Rigid rod_body(double mass, V3 from, V3 to) {
    // A slender rod's inertia about its centre, as SimTK's helpers build it.
    const V3 mid = 0.5 * (from + to);
    const double length = norm(to - from);
    const SimTK::Inertia central =
        SimTK::Inertia(SimTK::UnitInertia::cylinderAlongZ(0.01, 0.5 * length) * mass).reexpress(~frame_z(normalized(to - from)));
    return SimTK::Body::Rigid(SimTK::MassProperties(mass, s(mid), central.shiftFromMassCenter(-s(mid), mass)));
}

struct Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    std::vector<MobilizedBody> driven;  // motor0..2, tcp_rot
    std::vector<MobilizedBody> rods;
    MobilizedBody platform;
    std::vector<Vec3> rod_points, platform_points;  // closure points in rod and platform frames

    Model(const Geometry& g, bool prescribed) {
        matter.setShowDefaultGeometry(false);
        MobilizedBody& ground = matter.updGround();
        for (int i = 0; i < 3; ++i) {
            const Arm& a = g.arms[i];
            const Rotation pin = frame_z(a.tangential);
            MobilizedBody::Pin arm(ground, Transform(pin, s(a.motor)), rod_body(1.0, {0, 0, 0}, a.elbow - a.motor), Transform(pin));
            driven.push_back(arm);
            const Rotation universal = frame_xy(a.tangential, a.universal_second_axis);
            for (int k = 0; k < 2; ++k) {
                const V3 length = a.rod_bottom[k] - a.rod_top[k];
                MobilizedBody::Universal rod(arm, Transform(universal, s(a.rod_top[k] - a.motor)), rod_body(0.15, {0, 0, 0}, length),
                                             Transform(universal));
                rods.push_back(rod);
                rod_points.push_back(s(length));
                platform_points.push_back(s(a.rod_bottom[k] - V3{0, 0, g.platform_z}));
            }
        }
        MobilizedBody::Universal outer(ground, Transform(), rod_body(0.4, {0, 0, 0}, {0, 0, -0.4}), Transform());
        const Rotation down = frame_xy(V3{0, 0, -1}, V3{0, 1, 0});  // the slide axis (x) along -z
        MobilizedBody::Slider inner(outer, Transform(down, Vec3(0, 0, g.platform_z)), rod_body(0.3, {0, 0, 0}, {0, 0, 0.4}),
                                    Transform(down));
        platform = MobilizedBody::Ball(inner, Transform(), SimTK::Body::Rigid(SimTK::MassProperties(0.5, Vec3(0), SimTK::Inertia(0.001))),
                                       Transform());
        MobilizedBody::Pin tcp(platform, Transform(), SimTK::Body::Rigid(SimTK::MassProperties(0.2, Vec3(0), SimTK::Inertia(0.0001))),
                               Transform());
        driven.push_back(tcp);
        for (size_t k = 0; k < rods.size(); ++k) SimTK::Constraint::Ball(rods[k], rod_points[k], platform, platform_points[k]);
        if (prescribed) {
            // The reference trajectory is sinusoidal in time (one step = 20 ms): prescribe it exactly.
            const double motor_rate = 2 * M_PI / (200 * kFixedUpdate), tcp_rate = 2 * M_PI / (400 * kFixedUpdate);
            for (int i = 0; i < 3; ++i)
                SimTK::Motion::Sinusoid(driven[i], SimTK::Motion::Position, 20.0 * M_PI / 180.0, motor_rate, 2 * M_PI * i / 3.0);
            SimTK::Motion::Sinusoid(driven[3], SimTK::Motion::Position, M_PI / 2, tcp_rate, 0.0);
        }
        system.realizeTopology();
    }

    double closure_residual_mm(const SimTK::State& state) const {
        double worst = 0;
        for (size_t k = 0; k < rods.size(); ++k) {
            const Vec3 a = rods[k].findStationLocationInGround(state, rod_points[k]);
            const Vec3 b = platform.findStationLocationInGround(state, platform_points[k]);
            worst = std::fmax(worst, 1000.0 * (a - b).norm());
        }
        return worst;
    }
};

template <class Place>
PeerResult run(const char* name, bool prescribed, int warmup, int steps, Place place) {
    const Geometry g = geometry();
    Model model(g, prescribed);
    SimTK::State state = model.system.getDefaultState();
    PeerResult r;
    r.name = name;
    r.steps = steps;
    std::vector<double> times;
    for (int k = 1; k <= warmup + steps; ++k) {
        double target[4];
        forward_targets(k, target, target + 3);
        const auto start = std::chrono::steady_clock::now();
        place(model, state, k, target);
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        if (k <= warmup) continue;
        times.push_back(us);
        model.system.realize(state, SimTK::Stage::Position);
        r.max_residual_mm = std::fmax(r.max_residual_mm, model.closure_residual_mm(state));
        for (int j = 0; j < 4; ++j) {
            r.max_motor_error_deg =
                std::fmax(r.max_motor_error_deg, std::abs(model.driven[j].getOneQ(state, 0) - target[j]) * 180.0 / M_PI);
        }
    }
    percentiles(times, r.median_us, r.p99_us);
    return r;
}

}  // namespace

PeerResult simbody_delta19_project(int warmup, int steps) {
    SimTK::ProjectOptions options(1e-9);
    options.setOption(SimTK::ProjectOptions::UseInfinityNorm);
    return run("simbody_delta19", true, warmup, steps, [&](Model& model, SimTK::State& state, int k, const double*) {
        state.setTime(k * kFixedUpdate);
        model.system.realize(state, SimTK::Stage::Time);
        model.system.prescribeQ(state);
        model.system.realize(state, SimTK::Stage::Position);
        SimTK::Vector no_error_estimate;
        SimTK::ProjectResults results;
        model.system.projectQ(state, no_error_estimate, options, results);
    });
}

PeerResult simbody_delta19_assembler(int warmup, int steps) {
    std::unique_ptr<SimTK::Assembler> assembler;  // made once, on the first step's model
    return run("simbody_delta19_assembler", false, warmup, steps, [&](Model& model, SimTK::State& state, int, const double* target) {
        if (!assembler) {
            assembler = std::make_unique<SimTK::Assembler>(model.system);
            assembler->setErrorTolerance(1e-9);
            for (const MobilizedBody& driven : model.driven) assembler->lockMobilizer(driven.getMobilizedBodyIndex());
        }
        for (size_t j = 0; j < model.driven.size(); ++j) model.driven[j].setOneQ(state, 0, target[j]);
        assembler->assemble(state);
    });
}

}  // namespace kjbench
