// Where MuJoCo is installed: every named body of an imported MJCF model sits, at the model's initial
// configuration, where MuJoCo's own forward kinematics puts it, to 1e-9 mm and 1e-12 rad.
// MuJoCo cannot load the models as shipped (their meshes are not copied, and Debian's 2.2.2 rejects
// implicitfast), so the oracle gets a copy without geoms, assets, actuators and integrator.
#include "kinematic_joints/kj.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <Eigen/Geometry>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void strip(tinyxml2::XMLElement* e) {
    for (tinyxml2::XMLElement* c = e->FirstChildElement(); c;) {
        tinyxml2::XMLElement* next = c->NextSiblingElement();
        const std::string name = c->Name();
        if (name == "geom" || name == "asset" || name == "actuator" || name == "tendon" || name == "contact" || name == "sensor" ||
            name == "keyframe") {
            e->DeleteChild(c);
        } else {
            strip(c);
        }
        c = next;
    }
    if (std::strcmp(e->Name(), "option") == 0) e->DeleteAttribute("integrator");
}

std::string for_mujoco(const std::string& text) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.Parse(text.c_str()), tinyxml2::XML_SUCCESS);
    strip(doc.RootElement());
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
}

mjModel* load_mujoco(const std::string& xml) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    EXPECT_EQ(mj_makeEmptyFileVFS(&vfs, "model.xml", static_cast<int>(xml.size())), 0);
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "model.xml")], xml.data(), xml.size());
    char error[1000] = "";
    mjModel* model = mj_loadXML("model.xml", &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    EXPECT_NE(model, nullptr) << error;
    return model;
}

class AgainstMujoco : public ::testing::TestWithParam<const char*> {};

TEST_P(AgainstMujoco, BodyPosesAtTheInitialConfiguration) {
    const std::string text = read(std::string(KJ_MODELS_DIR) + "/" + GetParam());
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[4096];
    ASSERT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), nullptr, &m, notes, sizeof notes), KJ_OK) << notes;
    mjModel* model = load_mujoco(for_mujoco(text));
    ASSERT_NE(model, nullptr);
    mjData* data = mj_makeData(model);
    mj_kinematics(model, data);  // qpos = qpos0
    int compared = 0;
    for (int b = 1; b < model->nbody; ++b) {
        const char* name = mj_id2name(model, mjOBJ_BODY, b);
        int32_t body = -1;
        if (!name || kj_mechanism_find_body(m, name, &body) != KJ_OK) continue;  // welded bodies merge into their parent
        kj_pose pose;
        ASSERT_EQ(kj_body_get_pose(m, body, &pose), KJ_OK);
        const Eigen::Vector3d ours(pose.position.x, pose.position.y, pose.position.z);
        const Eigen::Vector3d theirs = 1000.0 * Eigen::Vector3d(data->xpos[3 * b], data->xpos[3 * b + 1], data->xpos[3 * b + 2]);
        EXPECT_LT((ours - theirs).norm(), 1e-9) << name;
        const Eigen::Quaterniond q_ours(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
        const Eigen::Quaterniond q_theirs(data->xquat[4 * b], data->xquat[4 * b + 1], data->xquat[4 * b + 2], data->xquat[4 * b + 3]);
        EXPECT_LT(q_ours.angularDistance(q_theirs), 1e-12) << name;
        ++compared;
    }
    EXPECT_GE(compared, model->nbody / 2);
    mj_deleteData(data);
    mj_deleteModel(model);
    kj_mechanism_destroy(m);
}

// A joint held at an angle (rad from qpos0).
struct HeldJoint {
    const char* name;
    double angle;
};

// MuJoCo's settled pose of a model with joints held at their angles by one more joint equality each:
// gravity and friction removed (and the passive springs, unless kept), velocities zeroed every step,
// so that only the constraints (MuJoCo's soft ones), and the springs kept, decide where the bodies go.
mjData* settle_with_held(mjModel*& model, const std::string& text, const std::vector<HeldJoint>& held, bool keep_springs = false) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.Parse(for_mujoco(text).c_str()), tinyxml2::XML_SUCCESS);
    tinyxml2::XMLElement* root = doc.RootElement();
    tinyxml2::XMLElement* option = root->FirstChildElement("option");
    if (!option) option = root->InsertNewChildElement("option");
    option->SetAttribute("gravity", "0 0 0");
    std::vector<tinyxml2::XMLElement*> stack{root};
    while (!stack.empty()) {
        tinyxml2::XMLElement* e = stack.back();
        stack.pop_back();
        e->DeleteAttribute("frictionloss");
        if (!keep_springs) {
            e->DeleteAttribute("stiffness");
            e->DeleteAttribute("springref");
        }
        for (tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
    }
    for (const HeldJoint& joint : held) {
        tinyxml2::XMLElement* hold = root->FirstChildElement("equality")->InsertNewChildElement("joint");
        hold->SetAttribute("joint1", joint.name);
        hold->SetAttribute("polycoef", (std::to_string(joint.angle) + " 0 0 0 0").c_str());
        hold->SetAttribute("solref", "0.002 1");
    }
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    model = load_mujoco(printer.CStr());
    if (!model) return nullptr;
    mjData* data = mj_makeData(model);
    for (int step = 0; step < 20000; ++step) {
        mj_step(model, data);
        mju_zero(data->qvel, model->nv);
    }
    mj_kinematics(model, data);
    return data;
}

// A model's driver driven here and held in MuJoCo: every body goes where MuJoCo settles it, and our
// loops close to 1e-9 mm. The xArm hand's fingers are one freedom once its drivers are coupled. The
// Robotiq 2F-85's are three: its adaptive fingertips' spring links turn until their springs press the
// couplers against their stops (range upper 0), where MuJoCo settles them a few thousandths of a
// degree into its soft limits. A kinematic solver has no springs: here the couplers are driven to
// where MuJoCo's springs leave them (their limits lifted, as MuJoCo's are soft), and the rest (the
// coupled left driver, both five-bar loops) must follow.
struct DrivenModel {
    const char* file;
    const char* driver;
    std::vector<const char*> sprung;  // held by MuJoCo's springs: driven to where MuJoCo leaves them
    std::vector<double> angles;       // of the driver, rad; the 2F-85's stay below its spring links' stops
};

// A bound on any body's distance from a joint axis in the two hands (the 2F-85 is 150 mm tall): the lever
// of an angular miss.
constexpr double kFingerReachMm = 150.0;

// How far MuJoCo's soft constraints let its bodies stray at its settled pose: its connect rows' miss
// (m, as mm) plus the largest angular miss (joint equalities, joint limits; rad) times `reach_mm`.
double mujoco_slack_mm(const mjModel* model, mjData* data, double reach_mm) {
    mj_forward(model, data);
    double position = 0.0, angle = 0.0;
    for (int r = 0; r < data->nefc; ++r) {
        const bool connect = data->efc_type[r] == mjCNSTR_EQUALITY && model->eq_type[data->efc_id[r]] == mjEQ_CONNECT;
        double& miss = connect ? position : angle;
        miss = std::max(miss, std::abs(data->efc_pos[r]));
    }
    return 1000.0 * position * std::sqrt(3.0) + reach_mm * angle;
}

class AgainstMujocoDriven : public ::testing::TestWithParam<DrivenModel> {};

TEST_P(AgainstMujocoDriven, EveryBodyFollowsTheCoupledDriversAsMujocoSettlesThem) {
    const DrivenModel& model_case = GetParam();
    const std::string text = read(std::string(KJ_MODELS_DIR) + "/" + model_case.file);
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[4096];
    ASSERT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), nullptr, &m, notes, sizeof notes), KJ_OK) << notes;
    int32_t couplings = 0;
    kj_mechanism_coupling_count(m, &couplings);
    EXPECT_EQ(couplings, 1);
    kj_validation_report validation{};
    validation.struct_size = sizeof validation;
    ASSERT_EQ(kj_mechanism_validate(m, &validation), KJ_OK);
    EXPECT_EQ(validation.mobility, 1 + static_cast<int32_t>(model_case.sprung.size()));
    const auto joint_named = [&](const char* name) {
        int32_t joint = -1;
        EXPECT_EQ(kj_mechanism_find_joint(m, name, &joint), KJ_OK) << name;
        return joint;
    };
    double worst = 0.0, moved = 0.0, worst_slack = 0.0;
    int compared = 0;
    for (double angle : model_case.angles) {
        mjModel* model = nullptr;
        mjData* data = settle_with_held(model, text, {{model_case.driver, angle}}, !model_case.sprung.empty());
        ASSERT_NE(data, nullptr);
        ASSERT_EQ(kj_joint_set_drive(m, joint_named(model_case.driver), angle * 180.0 / M_PI), KJ_OK);
        for (const char* name : model_case.sprung) {
            const int address = model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, name)];
            ASSERT_EQ(kj_joint_set_limits(m, joint_named(name), 0, 0.0, 0.0), KJ_OK);
            ASSERT_EQ(kj_joint_set_drive(m, joint_named(name), (data->qpos[address] - model->qpos0[address]) * 180.0 / M_PI), KJ_OK);
        }
        kj_solve_report report{};
        report.struct_size = sizeof report;
        ASSERT_EQ(kj_mechanism_solve(m, &report), KJ_OK);
        EXPECT_TRUE(report.converged) << angle;
        const double slack = mujoco_slack_mm(model, data, kFingerReachMm);
        worst_slack = std::max(worst_slack, slack);
        EXPECT_LT(report.structural_residual_mm, 1e-9);
        for (int b = 1; b < model->nbody; ++b) {
            const char* name = mj_id2name(model, mjOBJ_BODY, b);
            int32_t body = -1;
            if (!name || kj_mechanism_find_body(m, name, &body) != KJ_OK) continue;
            kj_pose pose;
            ASSERT_EQ(kj_body_get_pose(m, body, &pose), KJ_OK);
            const Eigen::Vector3d ours(pose.position.x, pose.position.y, pose.position.z);
            const Eigen::Vector3d theirs = 1000.0 * Eigen::Vector3d(data->xpos[3 * b], data->xpos[3 * b + 1], data->xpos[3 * b + 2]);
            kj_body_def def;
            kj_body_def_init(&def, sizeof def);
            kj_mechanism_get_body_def(m, body, &def);
            moved = std::max(moved, (ours - Eigen::Vector3d(def.pose.position.x, def.pose.position.y, def.pose.position.z)).norm());
            worst = std::max(worst, (ours - theirs).norm());
            ++compared;
            EXPECT_LT((ours - theirs).norm(), 1e-6 + slack) << name << " at " << angle;
        }
        mj_deleteData(data);
        mj_deleteModel(model);
    }
    std::printf(
        "%s: %d body poses compared; the bodies moved up to %.3g mm; worst gap to MuJoCo: %.3g mm (its soft constraints' slack: %.3g mm)\n",
        model_case.file, compared, moved, worst, worst_slack);
    EXPECT_GT(moved, 5.0);  // the fingers did close
    EXPECT_GE(compared, 3 * 6);
    kj_mechanism_destroy(m);
}

INSTANTIATE_TEST_SUITE_P(
    Menagerie, AgainstMujocoDriven,
    ::testing::Values(DrivenModel{"mujoco_menagerie/ufactory_xarm7_hand/hand.xml", "right_driver_joint", {}, {0.2, 0.5, 0.8}},
                      DrivenModel{"mujoco_menagerie/robotiq_2f85/2f85.xml",
                                  "right_driver_joint",
                                  {"right_coupler_joint", "left_coupler_joint"},
                                  {0.2, 0.4, 0.6}}));

INSTANTIATE_TEST_SUITE_P(Menagerie, AgainstMujoco,
                         ::testing::Values("mujoco_menagerie/ufactory_xarm7_hand/hand.xml", "mujoco_menagerie/robotiq_2f85/2f85.xml",
                                           "mujoco_menagerie/agility_cassie/cassie.xml"));

}  // namespace
