// MuJoCo on delta19 as a competent user models it (docs/reference-mechanisms.md, "How the peers are modelled"): a kinematic tree with the
// six rod ends closed by <equality><connect>, PD position + velocity actuators on the driven joints, ten 2 ms Euler steps per 20 ms
// FixedUpdate, the stiffest safe constraint settings.
#include "delta19_geometry.hpp"
#include "peer_result.hpp"
#include "timing.hpp"

#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kjbench {
namespace {

using namespace delta19;

constexpr double kTimestep = 0.002;
constexpr int kSubsteps = 10;
constexpr double kBandwidth = 150.0;  // rad/s of the PD drives

std::string v(V3 a) {
    std::ostringstream s;
    s.precision(17);
    s << a.x << ' ' << a.y << ' ' << a.z;
    return s.str();
}

std::string model_xml(const Geometry& g) {
    std::ostringstream x;
    x.precision(17);
    x << "<mujoco model='delta19'><compiler angle='radian' autolimits='true'/>"
         "<option timestep='"
      << kTimestep
      << "' gravity='0 0 0' integrator='Euler'><flag contact='disable'/></option>"
         "<default><geom contype='0' conaffinity='0' size='0.01'/>"
         "<equality solref='0.004 1' solimp='0.99 0.999 0.001'/></default><worldbody>";
    for (int i = 0; i < 3; ++i) {
        const Arm& a = g.arms[i];
        x << "<body name='arm" << i << "' pos='" << v(a.motor) << "'>"
          << "<joint name='motor" << i << "' type='hinge' axis='" << v(a.tangential) << "'/>"
          << "<geom type='capsule' fromto='0 0 0 " << v(a.elbow - a.motor) << "' mass='1.0'/>";
        for (int s = 0; s < 2; ++s) {
            x << "<body name='rod" << i << s << "' pos='" << v(a.rod_top[s] - a.motor) << "'>"
              << "<joint type='hinge' axis='" << v(a.tangential) << "'/>"
              << "<joint type='hinge' axis='" << v(a.universal_second_axis) << "'/>"
              << "<geom type='capsule' fromto='0 0 0 " << v(a.rod_bottom[s] - a.rod_top[s]) << "' mass='0.15'/></body>";
        }
        x << "</body>";
    }
    x << "<body name='tele_outer'><joint type='hinge' axis='1 0 0'/><joint type='hinge' axis='0 1 0'/>"
         "<geom type='capsule' fromto='0 0 0 0 0 -0.4' mass='0.4'/>"
         "<body name='tele_inner' pos='0 0 "
      << g.platform_z
      << "'><joint type='slide' axis='0 0 -1'/>"
         "<geom type='capsule' fromto='0 0 0 0 0 0.4' mass='0.3'/>"
         "<body name='platform'><joint type='ball'/><geom type='cylinder' size='0.06 0.01' mass='0.5'/>"
         "<body name='tcp'><joint name='tcp_rot' type='hinge' axis='0 0 1'/><geom type='cylinder' size='0.03 0.01' pos='0 0 -0.02' "
         "mass='0.2'/>"
         "</body></body></body></body></worldbody><equality>";
    for (int i = 0; i < 3; ++i) {
        for (int s = 0; s < 2; ++s) {
            x << "<connect body1='rod" << i << s << "' body2='platform' anchor='" << v(g.arms[i].rod_bottom[s] - g.arms[i].rod_top[s])
              << "'/>";
        }
    }
    x << "</equality><actuator>";
    const char* driven[4] = {"motor0", "motor1", "motor2", "tcp_rot"};
    for (const char* joint : driven) {
        x << "<position name='" << joint << "_p' joint='" << joint << "' kp='1'/>"
          << "<velocity name='" << joint << "_v' joint='" << joint << "' kv='1'/>";
    }
    x << "</actuator></mujoco>";
    return x.str();
}

mjModel* load(const std::string& xml) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const char* file = "delta19.xml";
    if (mj_makeEmptyFileVFS(&vfs, file, static_cast<int>(xml.size())) != 0) throw std::runtime_error("mujoco VFS");
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, file)], xml.data(), xml.size());
    char error[1000] = "";
    mjModel* model = mj_loadXML(file, &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!model) throw std::runtime_error(std::string("mujoco: ") + error);
    return model;
}

// Gains from the closed-loop inertia each driven joint sees at rest: a unit generalized force, I = 1/qacc.
void set_gains(mjModel* model, mjData* data, const int dof[4]) {
    for (int k = 0; k < 4; ++k) {
        mj_resetData(model, data);
        data->qfrc_applied[dof[k]] = 1.0;
        mj_forward(model, data);
        const double inertia = 1.0 / data->qacc[dof[k]];
        const int position = 2 * k, velocity = 2 * k + 1;
        model->actuator_gainprm[position * mjNGAIN] = inertia * kBandwidth * kBandwidth;
        model->actuator_biasprm[position * mjNBIAS + 1] = -inertia * kBandwidth * kBandwidth;
        model->actuator_gainprm[velocity * mjNGAIN] = 2.0 * inertia * kBandwidth;
        model->actuator_biasprm[velocity * mjNBIAS + 2] = -2.0 * inertia * kBandwidth;
    }
    mj_resetData(model, data);
}

// Largest distance between each rod end and its platform point, from the current body poses.
double closure_residual_mm(const mjModel* model, const mjData* data) {
    double worst = 0;
    for (int e = 0; e < model->neq; ++e) {
        const int b1 = model->eq_obj1id[e], b2 = model->eq_obj2id[e];
        const mjtNum* anchor1 = model->eq_data + mjNEQDATA * e;
        mjtNum p1[3], p2[3], anchor2[3], world[3];
        mju_rotVecMat(p1, anchor1, data->xmat + 9 * b1);
        mju_addTo3(p1, data->xpos + 3 * b1);
        // The platform point: the anchor expressed in body2's frame at assembly (MuJoCo keeps it in eq_data too).
        mju_copy3(anchor2, anchor1 + 3);
        mju_rotVecMat(world, anchor2, data->xmat + 9 * b2);
        mju_add3(p2, world, data->xpos + 3 * b2);
        double d[3];
        mju_sub3(d, p1, p2);
        worst = std::fmax(worst, 1000.0 * mju_norm3(d));
    }
    return worst;
}

}  // namespace

PeerResult mujoco_delta19(int warmup, int steps) {
    const Geometry g = geometry();
    mjModel* model = load(model_xml(g));
    mjData* data = mj_makeData(model);
    const char* driven[4] = {"motor0", "motor1", "motor2", "tcp_rot"};
    int dof[4], qpos[4];
    for (int k = 0; k < 4; ++k) {
        const int joint = mj_name2id(model, mjOBJ_JOINT, driven[k]);
        dof[k] = model->jnt_dofadr[joint];
        qpos[k] = model->jnt_qposadr[joint];
    }
    set_gains(model, data, dof);

    PeerResult r;
    r.name = "mujoco_delta19";
    r.steps = steps;
    std::vector<double> times;
    double previous[4];
    forward_targets(0, previous, previous + 3);
    for (int k = 1; k <= warmup + steps; ++k) {
        double target[4];
        forward_targets(k, target, target + 3);
        const auto start = std::chrono::steady_clock::now();
        for (int s = 1; s <= kSubsteps; ++s) {
            // The PD acts on the state at the substep's start, so its target is the one for that
            // time: the target at the substep's end lagged every joint by one substep (0.14 deg on
            // tcp_rot at 70 deg/s), this tracks to 0.002 deg.
            const double t = static_cast<double>(s - 1) / kSubsteps;
            for (int j = 0; j < 4; ++j) {
                data->ctrl[2 * j] = previous[j] + t * (target[j] - previous[j]);
                data->ctrl[2 * j + 1] = (target[j] - previous[j]) / kFixedUpdate;
            }
            mj_step(model, data);
        }
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        for (int j = 0; j < 4; ++j) previous[j] = target[j];
        if (k <= warmup) continue;
        times.push_back(us);
        mj_kinematics(model, data);  // mj_step leaves the poses at its last substep's start
        r.max_residual_mm = std::fmax(r.max_residual_mm, closure_residual_mm(model, data));
        for (int j = 0; j < 4; ++j) {
            r.max_motor_error_deg = std::fmax(r.max_motor_error_deg, std::abs(data->qpos[qpos[j]] - target[j]) * 180.0 / M_PI);
        }
    }
    percentiles(times, r.median_us, r.p99_us);
    mj_deleteData(data);
    mj_deleteModel(model);
    return r;
}

}  // namespace kjbench
