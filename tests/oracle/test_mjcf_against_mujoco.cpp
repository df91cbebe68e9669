// Where MuJoCo is installed: every named body of an imported MJCF model sits, at the model's initial
// configuration, where MuJoCo's own forward kinematics puts it, to 1e-9 mm and 1e-12 rad.
// MuJoCo cannot load the models as shipped (their meshes are not copied, and Debian's 2.2.2 rejects
// implicitfast), so the oracle gets a copy without geoms, assets, actuators and integrator.
#include "kinematic_joints/kj.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <Eigen/Geometry>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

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

INSTANTIATE_TEST_SUITE_P(Menagerie, AgainstMujoco,
                         ::testing::Values("mujoco_menagerie/ufactory_xarm7_hand/hand.xml", "mujoco_menagerie/robotiq_2f85/2f85.xml",
                                           "mujoco_menagerie/agility_cassie/cassie.xml"));

}  // namespace
