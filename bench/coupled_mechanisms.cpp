#include "coupled_mechanisms.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace kjbench {

namespace {

void require(kj_status status, const char* what) {
    if (status == KJ_OK) return;
    std::fprintf(stderr, "%s failed: %s\n", what, kj_last_error_message());
    std::exit(1);
}

int32_t body(kj_mechanism_id m, double x, double y, double z) {
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    def.pose.position = kj_vec3{x, y, z};
    int32_t b = -1;
    require(kj_mechanism_add_body(m, &def, &b), "add body");
    return b;
}

int32_t joint(kj_mechanism_id m, int32_t type, int32_t a, int32_t b, kj_vec3 anchor_a, kj_vec3 axis, double lead = 0.0) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = type;
    def.body_a = a;
    def.body_b = b;
    def.anchor_a = anchor_a;
    def.axis_a = axis;
    def.lead = lead;
    int32_t j = -1;
    require(kj_mechanism_add_joint(m, &def, &j), "add joint");
    return j;
}

void couple(kj_mechanism_id m, int32_t type, int32_t a, int32_t b, double ratio) {
    kj_coupling_def def;
    kj_coupling_def_init(&def, sizeof def);
    def.type = type;
    def.joint_a = a;
    def.joint_b = b;
    def.ratio = ratio;
    require(kj_mechanism_add_coupling(m, &def, nullptr), "add coupling");
}

}  // namespace

int32_t build_screw_jack(kj_mechanism_id m) {
    const kj_vec3 z{0, 0, 1};
    const int32_t shaft = body(m, 0, 0, 0), platform = body(m, 0, 0, 50);
    const int32_t crank = joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, shaft, kj_vec3{0, 0, 0}, z);
    joint(m, KJ_JOINT_PRISMATIC, KJ_WORLD, platform, kj_vec3{0, 0, 50}, z);
    joint(m, KJ_JOINT_SCREW, shaft, platform, kj_vec3{0, 0, 50}, z, 5.0);
    return crank;
}

int32_t build_gear_train(kj_mechanism_id m) {
    const kj_vec3 z{0, 0, 1};
    const int32_t w1 = body(m, 0, 0, 0), w2 = body(m, 30, 0, 0), w3 = body(m, 55, 0, 0), rack = body(m, 55, -5, 0);
    const int32_t motor = joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, w1, kj_vec3{0, 0, 0}, z);
    const int32_t j2 = joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, w2, kj_vec3{30, 0, 0}, z);
    const int32_t j3 = joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, w3, kj_vec3{55, 0, 0}, z);
    const int32_t slide = joint(m, KJ_JOINT_PRISMATIC, KJ_WORLD, rack, kj_vec3{55, -5, 0}, kj_vec3{1, 0, 0});
    couple(m, KJ_COUPLING_GEAR, motor, j2, -0.5);
    couple(m, KJ_COUPLING_GEAR, j2, j3, -4.0);
    couple(m, KJ_COUPLING_RACK_AND_PINION, j3, slide, 2.0 * M_PI * 5.0);
    return motor;
}

int32_t build_robotiq_2f85(kj_mechanism_id m, const std::string& models_dir) {
    std::ifstream file(models_dir + "/mujoco_menagerie/robotiq_2f85/2f85.xml");
    std::stringstream text;
    text << file.rdbuf();
    const std::string xml = text.str();
    kj_mechanism_id imported = KJ_NULL_MECHANISM;
    char notes[4096] = "";
    if (kj_mechanism_import_mjcf(xml.data(), xml.size(), nullptr, &imported, notes, sizeof notes) != KJ_OK) {
        std::fprintf(stderr, "importing the 2F-85 failed: %s\n", notes);
        std::exit(1);
    }
    // An import makes a mechanism of its own; its definitions are copied into the case's.
    int32_t bodies = 0, joints = 0, couplings = 0;
    kj_mechanism_body_count(imported, &bodies);
    kj_mechanism_joint_count(imported, &joints);
    kj_mechanism_coupling_count(imported, &couplings);
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        require(kj_mechanism_get_body_def(imported, b, &def), "read body");
        require(kj_mechanism_add_body(m, &def, nullptr), "copy body");
    }
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        require(kj_mechanism_get_joint_def(imported, j, &def), "read joint");
        require(kj_mechanism_add_joint(m, &def, nullptr), "copy joint");
    }
    for (int32_t c = 0; c < couplings; ++c) {
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        require(kj_mechanism_get_coupling_def(imported, c, &def), "read coupling");
        require(kj_mechanism_add_coupling(m, &def, nullptr), "copy coupling");
    }
    kj_mechanism_destroy(imported);
    int32_t driver = -1;
    require(kj_mechanism_find_joint(m, "right_driver_joint", &driver), "find the right driver");
    return driver;
}

}  // namespace kjbench
