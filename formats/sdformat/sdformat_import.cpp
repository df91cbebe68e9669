// The SDFormat plugin (libkinematic_joints_sdformat.so): libsdformat and its dependencies cost
// engines 25-45 ms at every load of the main library, so they live here, loaded on first use.
// It builds the mechanism through the public C ABI alone.
#include "kinematic_joints/kj.h"

#include <console_bridge/console.h>
#include <sdf/Console.hh>
#include <sdf/Joint.hh>
#include <sdf/JointAxis.hh>
#include <sdf/Link.hh>
#include <sdf/Model.hh>
#include <sdf/Root.hh>
#include <sdf/SDFImpl.hh>
#include <sdf/parser.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using Pose = ignition::math::Pose3d;
using Vector = ignition::math::Vector3d;

constexpr double kMmPerM = 1000.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kUnlimited = 1e15;  // libsdformat's default limits are +-1e16

std::string describe(const sdf::Errors& errors) {
    std::ostringstream out;
    for (size_t k = 0; k < errors.size() && k < 3; ++k) {
        if (k) out << "; ";
        if (const auto line = errors[k].LineNumber()) out << "line " << *line << ": ";
        out << errors[k].Message();
    }
    return out.str();
}

struct ImportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& sentence) { throw ImportError(sentence); }

void check(const sdf::Errors& errors, const std::string& what) {
    if (!errors.empty()) fail(what + ": " + describe(errors));
}

// Fixed joints make links one rigid body: a union-find over the links.
struct Groups {
    std::vector<size_t> parent;
    explicit Groups(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    size_t find(size_t i) {  // path halving: no recursion on the length of a chain of fixed joints
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void join(size_t a, size_t b) { parent[find(b)] = find(a); }
};

kj_vec3 mm(const Vector& v) { return {kMmPerM * v.X(), kMmPerM * v.Y(), kMmPerM * v.Z()}; }
kj_vec3 unit(const Vector& v) { return {v.X(), v.Y(), v.Z()}; }

// sdf::Root::LoadSdfString parses libsdformat's whole format description before every file (about
// 150 ms, most of an import). The description is parsed once here and each file reads into a copy:
// the same three steps LoadSdfString takes (initialise, read the string, load the document).
const sdf::ElementPtr& format_description() {
    static const sdf::ElementPtr description = [] {
        auto sdf = std::make_shared<sdf::SDF>();
        sdf::init(sdf);
        return sdf->Root();
    }();  // thread-safe initialisation; Clone only reads it
    return description;
}

sdf::Errors read_sdformat(const std::string& text, sdf::Root& root) {
    auto document = std::make_shared<sdf::SDF>();
    document->Root(format_description()->Clone());
    sdf::Errors errors;
    if (!sdf::readString(text, sdf::ParserConfig::GlobalConfig(), document, errors)) {
        if (errors.empty()) errors.emplace_back(sdf::ErrorCode::STRING_READ, "the text is not SDFormat");
        return errors;
    }
    sdf::Errors load_errors = root.Load(document, sdf::ParserConfig::GlobalConfig());
    errors.insert(errors.end(), load_errors.begin(), load_errors.end());
    return errors;
}

std::string import_sdformat(std::string_view text, kj_mechanism_id m) {
    // libsdformat (and urdfdom, which it tries when a file is not SDFormat) print errors to the host's
    // console; they reach the caller in the message instead.
    sdf::Console::Instance()->SetQuiet(true);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    sdf::Root root;
    check(read_sdformat(std::string(text), root), "libsdformat could not read the file");
    const sdf::Model* model = root.Model();
    if (!model) fail("the file holds no <model>");
    std::ostringstream notes;
    if (root.WorldCount() > 0 || model->ModelCount() > 0) notes << "only the first top-level model is imported, without nested models\n";

    const size_t links = model->LinkCount();
    std::map<std::string, size_t> index;
    std::vector<Pose> link_pose(links);
    for (size_t l = 0; l < links; ++l) {
        const sdf::Link* link = model->LinkByIndex(l);
        index[link->Name()] = l;
        check(link->SemanticPose().Resolve(link_pose[l], "__model__"), "link '" + link->Name() + "'");
    }
    auto link_of = [&](const std::string& name, const sdf::Joint* joint) -> long {
        if (name == "world") return -1;
        const auto it = index.find(name);
        if (it == index.end()) fail("joint '" + joint->Name() + "' names no link '" + name + "'");
        return static_cast<long>(it->second);
    };

    Groups groups(links);
    std::vector<char> fixed_to_world(links, 0);
    for (size_t j = 0; j < model->JointCount(); ++j) {
        const sdf::Joint* joint = model->JointByIndex(j);
        if (joint->Type() != sdf::JointType::FIXED) continue;
        const long parent = link_of(joint->ParentLinkName(), joint), child = link_of(joint->ChildLinkName(), joint);
        if (parent < 0 || child < 0)
            fixed_to_world[parent < 0 ? child : parent] = 1;
        else
            groups.join(parent, child);
    }
    // One body per group, in the frame of its first link.
    std::vector<int32_t> body_of(links, -1);
    std::vector<Pose> body_pose(links);
    for (size_t l = 0; l < links; ++l) {
        const size_t g = groups.find(l);
        if (body_of[g] < 0) {
            bool fixed = false;
            for (size_t k = 0; k < links; ++k) fixed = fixed || (groups.find(k) == g && fixed_to_world[k]);
            kj_body_def def;
            kj_body_def_init(&def, sizeof def);
            const std::string name = model->LinkByIndex(g)->Name();
            def.name = name.c_str();
            def.fixed = fixed ? 1 : 0;
            def.pose.position = mm(link_pose[g].Pos());
            const auto& q = link_pose[g].Rot();
            def.pose.rotation = {q.X(), q.Y(), q.Z(), q.W()};
            if (kj_mechanism_add_body(m, &def, &body_of[g]) != KJ_OK) fail("link '" + name + "': " + kj_last_error_message());
            body_pose[g] = link_pose[g];
        }
        body_of[l] = body_of[g];
        body_pose[l] = body_pose[g];
    }

    for (size_t j = 0; j < model->JointCount(); ++j) {
        const sdf::Joint* joint = model->JointByIndex(j);
        const sdf::JointType type = joint->Type();
        if (type == sdf::JointType::FIXED) continue;
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        const std::string name = joint->Name();
        def.name = name.c_str();
        switch (type) {
            case sdf::JointType::REVOLUTE:
            case sdf::JointType::CONTINUOUS:
                def.type = KJ_JOINT_REVOLUTE;
                break;
            case sdf::JointType::PRISMATIC:
                def.type = KJ_JOINT_PRISMATIC;
                break;
            case sdf::JointType::BALL:
                def.type = KJ_JOINT_SPHERICAL;
                break;
            case sdf::JointType::UNIVERSAL:
                def.type = KJ_JOINT_UNIVERSAL;
                break;
            default:
                fail("joint '" + name + "': its type is not supported (revolute, continuous, prismatic, ball, universal, fixed)");
        }
        const long parent = link_of(joint->ParentLinkName(), joint), child = link_of(joint->ChildLinkName(), joint);
        if (child < 0) fail("joint '" + name + "' has the world as its child");
        Pose frame;
        check(joint->SemanticPose().Resolve(frame, "__model__"), "joint '" + name + "'");
        const Pose parent_pose = parent < 0 ? Pose() : body_pose[parent], child_pose = body_pose[child];
        def.body_a = parent < 0 ? KJ_WORLD : body_of[parent];
        def.body_b = body_of[child];
        def.anchor_a = mm(parent_pose.Rot().Inverse() * (frame.Pos() - parent_pose.Pos()));
        def.anchor_b = mm(child_pose.Rot().Inverse() * (frame.Pos() - child_pose.Pos()));
        if (def.type != KJ_JOINT_SPHERICAL) {  // a ball joint's <axis> means nothing
            const sdf::JointAxis* axis = joint->Axis(0);
            if (!axis) fail("joint '" + name + "' needs an <axis>");
            Vector xyz;
            check(axis->ResolveXyz(xyz, "__model__"), "joint '" + name + "' axis");
            def.axis_a = unit(parent_pose.Rot().Inverse() * xyz);
            def.axis_b = unit(child_pose.Rot().Inverse() * xyz);
            if (def.type == KJ_JOINT_UNIVERSAL) {
                const sdf::JointAxis* second = joint->Axis(1);
                if (!second) fail("universal joint '" + name + "' needs <axis2>");
                Vector xyz2;
                check(second->ResolveXyz(xyz2, "__model__"), "joint '" + name + "' axis2");
                def.axis_b = unit(child_pose.Rot().Inverse() * xyz2);
            }
            const double lower = axis->Lower(), upper = axis->Upper();
            if (type != sdf::JointType::CONTINUOUS && def.type != KJ_JOINT_UNIVERSAL && std::abs(lower) < kUnlimited &&
                std::abs(upper) < kUnlimited) {
                const double scale = def.type == KJ_JOINT_REVOLUTE ? kDegPerRad : kMmPerM;
                def.use_limits = 1;
                def.lower_limit = lower * scale;
                def.upper_limit = upper * scale;
            }
        }
        if (kj_mechanism_add_joint(m, &def, nullptr) != KJ_OK) fail("joint '" + name + "': " + kj_last_error_message());
    }
    return notes.str();
}

}  // namespace

// The plugin's one entry point: builds `text` into the fresh mechanism `m`. Returns KJ_OK with the
// notes in `message`, or KJ_ERROR_PARSE with the error; never throws.
extern "C" __attribute__((visibility("default"))) kj_status kj_sdformat_plugin_import(const char* text, size_t length, kj_mechanism_id m,
                                                                                      char* message, size_t capacity) {
    std::string out;
    kj_status status = KJ_OK;
    try {
        out = import_sdformat(std::string_view(text, length), m);
    } catch (const std::exception& e) {
        out = e.what();
        status = KJ_ERROR_PARSE;
    } catch (...) {
        out = "libsdformat failed in an unknown way";
        status = KJ_ERROR_PARSE;
    }
    if (message && capacity > 0) {
        const size_t n = std::min(out.size(), capacity - 1);
        std::memcpy(message, out.data(), n);
        message[n] = '\0';
    }
    return status;
}
