#include "mjcf_import.hpp"

#include "xml_import_support.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

namespace kj::formats {

namespace {

using namespace xml;
using Attributes = std::map<std::string, std::string>;

std::vector<double> numbers(const Element* e, const char* attribute, const std::string& text, size_t count) {
    std::istringstream in(text);
    std::vector<double> out;
    std::string word;
    while (in >> word) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (*end != '\0' || !std::isfinite(v)) fail(e, std::string(attribute) + "=\"" + text + "\": '" + word + "' is not a number");
        out.push_back(v);
    }
    if (count && out.size() != count) {
        fail(e,
             std::string(attribute) + "=\"" + text + "\" needs " + std::to_string(count) + " numbers, not " + std::to_string(out.size()));
    }
    return out;
}

class MjcfImporter {
public:
    MjcfImporter(kj_mechanism_id m) : m_(m) {}

    std::string run(std::string_view text, const char* keyframe) {
        tinyxml2::XMLDocument doc;
        const Element* root = parse(doc, text, "mujoco", "MJCF");
        for (const Element* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string name = e->Name();
            if (name == "compiler")
                read_compiler(e);
            else if (name == "include")
                fail(e, "<include> is not supported: merge the included file first");
        }
        for (const Element* e = root->FirstChildElement("default"); e; e = e->NextSiblingElement("default")) read_default(e, {}, true);
        for (const Element* w = root->FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody")) {
            for (const Element* b = w->FirstChildElement(); b; b = b->NextSiblingElement()) {
                const std::string name = b->Name();
                if (name == "body")
                    read_body(b, Placed{KJ_WORLD, Frame{}}, Frame{}, "main");
                else if (name == "frame" || name == "replicate")
                    fail(b, "is not supported yet");
            }
        }
        for (const Element* q = root->FirstChildElement("equality"); q; q = q->NextSiblingElement("equality")) {
            for (const Element* e = q->FirstChildElement(); e; e = e->NextSiblingElement()) read_equality(e);
        }
        // Joints freeze their geometry at qpos0; a keyframe then only moves the bodies (loops may open).
        if (keyframe) place_at_keyframe(root, keyframe);
        return notes_.str();
    }

private:
    struct Placed {    // where an MJCF body lives in the mechanism
        int32_t body;  // kj body, or KJ_WORLD
        Frame frame;   // that kj body's frame at assembly
    };
    // What forward kinematics needs to place the bodies at a keyframe, in MuJoCo's qpos order.
    enum class Motion { Hinge, Slide, Ball, Free };
    struct TreeJoint {
        Motion motion;
        Vec3 pos = Vec3::Zero(), axis = Vec3::UnitZ();  // in the body frame
        double ref = 0;                                 // rad or m
        int32_t body = -1;                              // the kj body this joint moves
    };
    struct TreeBody {
        int parent = -1;  // index in tree_, -1 for the world
        Frame local;
        std::vector<TreeJoint> joints;
    };

    void call(kj_status status, const Element* e) {
        if (status != KJ_OK) fail(e, kj_last_error_message());
    }
    void note(const Element* e, const std::string& sentence) { notes_ << "line " << e->GetLineNum() << ": " << sentence << "\n"; }

    void read_compiler(const Element* e) {
        if (const char* a = e->Attribute("angle")) {
            if (std::strcmp(a, "radian") == 0)
                degrees_ = false;
            else if (std::strcmp(a, "degree") == 0)
                degrees_ = true;
            else
                fail(e, std::string("angle=\"") + a + "\" is neither degree nor radian");
        }
        if (const char* s = e->Attribute("eulerseq")) {
            euler_sequence_ = s;
            if (euler_sequence_.size() != 3 || euler_sequence_.find_first_not_of("xyzXYZ") != std::string::npos)
                fail(e, "eulerseq must be three of xyzXYZ");
        }
        if (const char* a = e->Attribute("autolimits")) autolimits_ = std::strcmp(a, "true") == 0;
        if (const char* c = e->Attribute("coordinate"); c && std::strcmp(c, "local") != 0)
            fail(e, "coordinate=\"global\" is not supported");
    }

    // Default classes: each inherits its parent's joint attributes and overrides them.
    void read_default(const Element* e, const Attributes& inherited, bool top) {
        const char* cls = e->Attribute("class");
        const std::string name = cls ? cls : top ? "main" : "";
        if (name.empty()) fail(e, "a nested <default> needs a class name");
        Attributes joint = inherited;
        if (const Element* j = e->FirstChildElement("joint")) {
            for (const tinyxml2::XMLAttribute* a = j->FirstAttribute(); a; a = a->Next()) joint[a->Name()] = a->Value();
        }
        joint_defaults_[name] = joint;
        for (const Element* child = e->FirstChildElement("default"); child; child = child->NextSiblingElement("default")) {
            read_default(child, joint, false);
        }
    }

    double angle(double value) const { return degrees_ ? value * std::numbers::pi / 180.0 : value; }

    Quat orientation(const Element* e) {
        int given = 0;
        Quat q = Quat::Identity();
        if (const char* t = e->Attribute("quat")) {
            const auto v = numbers(e, "quat", t, 4);
            q = Quat(v[0], v[1], v[2], v[3]);
            if (q.norm() == 0) fail(e, "quat is zero");
            q.normalize();
            ++given;
        }
        if (const char* t = e->Attribute("axisangle")) {
            const auto v = numbers(e, "axisangle", t, 4);
            const Vec3 axis(v[0], v[1], v[2]);
            if (axis.norm() == 0) fail(e, "axisangle has a zero axis");
            q = axis_angle(angle(v[3]), axis.normalized());
            ++given;
        }
        if (const char* t = e->Attribute("euler")) {
            const auto v = numbers(e, "euler", t, 3);
            q = Quat::Identity();
            for (int k = 0; k < 3; ++k) {
                const char c = euler_sequence_[k];
                const int index = std::tolower(c) - 'x';
                const Quat r = axis_angle(angle(v[k]), Vec3::Unit(index));
                q = std::islower(c) ? Quat(q * r) : Quat(r * q);  // lower case: rotating axes; upper: fixed
            }
            ++given;
        }
        if (const char* t = e->Attribute("xyaxes")) {
            const auto v = numbers(e, "xyaxes", t, 6);
            const Vec3 x = Vec3(v[0], v[1], v[2]).normalized();
            Vec3 y(v[3], v[4], v[5]);
            y = (y - x * x.dot(y)).normalized();
            if (!x.allFinite() || !y.allFinite()) fail(e, "xyaxes are zero or parallel");
            Eigen::Matrix3d r;
            r << x, y, x.cross(y);
            q = Quat(r);
            ++given;
        }
        if (const char* t = e->Attribute("zaxis")) {
            const auto v = numbers(e, "zaxis", t, 3);
            const Vec3 z(v[0], v[1], v[2]);
            if (z.norm() == 0) fail(e, "zaxis is zero");
            q = Quat::FromTwoVectors(Vec3::UnitZ(), z.normalized());
            ++given;
        }
        if (given > 1) fail(e, "gives more than one of quat, axisangle, euler, xyaxes, zaxis");
        return q;
    }

    Vec3 vector(const Element* e, const char* attribute, const std::string& text) {
        const auto v = numbers(e, attribute, text, 3);
        return Vec3(v[0], v[1], v[2]);
    }

    int32_t add_body(const char* name, const Frame& world, bool fixed, const Element* e) {
        const kj_body_def def = body_def(name, world, fixed);
        int32_t body = -1;
        call(kj_mechanism_add_body(m_, &def, &body), e);
        return body;
    }

    void add_joint(const kj_joint_def& def, const Element* e) { call(kj_mechanism_add_joint(m_, &def, nullptr), e); }

    // A joint between two placed bodies through a world point and a world axis (metres, unit).
    static kj_joint_def joint_between(int32_t type, const Placed& a, const Placed& b, const Vec3& point, const Vec3& axis) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        def.type = type;
        def.body_a = a.body;
        def.body_b = b.body;
        const Vec3 pa = kMmPerM * a.frame.to_local(point), pb = kMmPerM * b.frame.to_local(point);
        const Vec3 xa = a.frame.rotation.conjugate() * axis, xb = b.frame.rotation.conjugate() * axis;
        def.anchor_a = {pa.x(), pa.y(), pa.z()};
        def.anchor_b = {pb.x(), pb.y(), pb.z()};
        def.axis_a = {xa.x(), xa.y(), xa.z()};
        def.axis_b = {xb.x(), xb.y(), xb.z()};
        return def;
    }

    std::string joint_attribute(const Element* j, const std::string& cls, const char* name) const {
        if (const char* v = j->Attribute(name)) return v;
        const auto it = joint_defaults_.find(cls);
        if (it == joint_defaults_.end()) return "";
        const auto a = it->second.find(name);
        return a == it->second.end() ? "" : a->second;
    }

    void read_body(const Element* e, const Placed& parent, const Frame& parent_world, const std::string& inherited_class) {
        const char* name = e->Attribute("name");
        const std::string child_class = e->Attribute("childclass") ? e->Attribute("childclass") : inherited_class;
        if (!joint_defaults_.count(child_class) && child_class != "main") fail(e, "childclass '" + child_class + "' is not defined");
        Frame local;
        if (const char* p = e->Attribute("pos")) local.position = vector(e, "pos", p);
        local.rotation = orientation(e);
        const Frame world = parent_world * local;

        std::vector<const Element*> joints;
        bool free = false;
        for (const Element* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string kind = c->Name();
            if (kind == "freejoint") free = true;
            if (kind == "joint") {
                const std::string cls = c->Attribute("class") ? c->Attribute("class") : child_class;
                if (!joint_defaults_.count(cls) && cls != "main") fail(c, "class '" + cls + "' is not defined");
                if (joint_attribute(c, cls, "type") == "free")
                    free = true;
                else
                    joints.push_back(c);
            }
        }
        if (free && !joints.empty()) fail(e, "a free body cannot have other joints");

        const int tree_index = static_cast<int>(tree_.size());
        tree_.push_back(TreeBody{current_parent_, local, {}});
        Placed placed;
        if (free) {
            placed = Placed{add_body(name, world, false, e), world};  // floating: nothing joins it to its parent
            tree_[tree_index].joints.push_back(TreeJoint{Motion::Free, Vec3::Zero(), Vec3::UnitZ(), 0.0, placed.body});
        } else if (joints.empty()) {
            // Welded to its parent: the same rigid body. Welded to the world: a fixed body of its own.
            placed = parent.body == KJ_WORLD ? Placed{add_body(name, world, true, e), world} : parent;
        } else {
            // Joints in one body act in sequence from the parent: each but the last gets a body of its own.
            Placed previous = parent;
            for (size_t k = 0; k < joints.size(); ++k) {
                const bool last = k + 1 == joints.size();
                const std::string link_name = last || !name ? std::string(name ? name : "") : std::string(name) + "#" + std::to_string(k);
                const Placed next{add_body(link_name.empty() ? nullptr : link_name.c_str(), world, false, e), world};
                tree_[tree_index].joints.push_back(add_body_joint(
                    joints[k], joints[k]->Attribute("class") ? joints[k]->Attribute("class") : child_class, previous, next, world));
                previous = next;
            }
            placed = previous;
        }
        if (name) bodies_[name] = {placed, world};
        const int outer = current_parent_;
        current_parent_ = tree_index;
        for (const Element* c = e->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
            read_body(c, placed, world, child_class);
        current_parent_ = outer;
    }

    TreeJoint add_body_joint(const Element* j, const std::string& cls, const Placed& parent, const Placed& child, const Frame& world) {
        const std::string type = joint_attribute(j, cls, "type").empty() ? "hinge" : joint_attribute(j, cls, "type");
        Vec3 pos = Vec3::Zero(), axis = Vec3::UnitZ();
        if (const std::string p = joint_attribute(j, cls, "pos"); !p.empty()) pos = vector(j, "pos", p);
        if (const std::string a = joint_attribute(j, cls, "axis"); !a.empty()) axis = vector(j, "axis", a);
        if (axis.norm() == 0) fail(j, "axis is zero");
        const Vec3 point = world.to_world(pos), world_axis = world.rotation * axis.normalized();
        int32_t kind = KJ_JOINT_REVOLUTE;
        if (type == "slide")
            kind = KJ_JOINT_PRISMATIC;
        else if (type == "ball")
            kind = KJ_JOINT_SPHERICAL;
        else if (type != "hinge")
            fail(j, "type=\"" + type + "\" is not a joint type kinematic-joints knows (hinge, slide, ball, free)");
        kj_joint_def def = joint_between(kind, parent, child, point, world_axis);
        const char* joint_name = j->Attribute("name");
        def.name = joint_name;
        if (kind == KJ_JOINT_SPHERICAL) def.axis_b = {0, 0, 0};
        // Values in the ABI's units: hinges in degrees, slides in mm.
        const auto value = [&](double v) { return kind == KJ_JOINT_REVOLUTE ? angle(v) * 180.0 / std::numbers::pi : kMmPerM * v; };
        if (const std::string r = joint_attribute(j, cls, "ref"); !r.empty() && kind != KJ_JOINT_SPHERICAL) {
            def.value_at_assembly = value(numbers(j, "ref", r, 1)[0]);
        }
        const std::string range = joint_attribute(j, cls, "range"), limited = joint_attribute(j, cls, "limited");
        const bool use_range = !range.empty() && (limited == "true" || ((limited.empty() || limited == "auto") && autolimits_));
        if (use_range && kind == KJ_JOINT_SPHERICAL) {
            note(j, std::string("the ball joint ") + (joint_name ? joint_name : "") +
                        "'s cone limit (range) is not supported yet: imported without it");
        } else if (use_range) {
            const auto r = numbers(j, "range", range, 2);
            def.use_limits = 1;
            def.lower_limit = value(r[0]);
            def.upper_limit = value(r[1]);
        }
        add_joint(def, j);
        TreeJoint tree_joint{kind == KJ_JOINT_REVOLUTE    ? Motion::Hinge
                             : kind == KJ_JOINT_PRISMATIC ? Motion::Slide
                                                          : Motion::Ball,
                             pos, axis.normalized(), 0.0, child.body};
        if (const std::string r = joint_attribute(j, cls, "ref"); !r.empty() && kind != KJ_JOINT_SPHERICAL) {
            tree_joint.ref = kind == KJ_JOINT_REVOLUTE ? angle(numbers(j, "ref", r, 1)[0]) : numbers(j, "ref", r, 1)[0];
        }
        return tree_joint;
    }

    // MuJoCo's forward kinematics at the key's qpos (radians and metres, quaternions w first):
    // each joint turns its body about the joint's anchor, in the body's order.
    void place_at_keyframe(const Element* root, const char* keyframe) {
        const Element* key = nullptr;
        for (const Element* k = root->FirstChildElement("keyframe"); k && !key; k = k->NextSiblingElement("keyframe")) {
            for (const Element* c = k->FirstChildElement("key"); c && !key; c = c->NextSiblingElement("key")) {
                if (c->Attribute("name") && std::strcmp(c->Attribute("name"), keyframe) == 0) key = c;
            }
        }
        if (!key) fail(root, std::string("has no <keyframe><key name=\"") + keyframe + "\">");
        const std::vector<double> qpos = key->Attribute("qpos") ? numbers(key, "qpos", key->Attribute("qpos"), 0) : std::vector<double>{};
        size_t next = 0;
        auto take = [&](size_t count, const std::vector<double>& fallback) {
            std::vector<double> out(fallback);
            for (size_t i = 0; i < count && next < qpos.size(); ++i) out[i] = qpos[next++];  // a short qpos keeps qpos0 for the rest
            return out;
        };
        std::vector<Frame> world(tree_.size());
        for (size_t b = 0; b < tree_.size(); ++b) {
            const TreeBody& body = tree_[b];
            Frame f = (body.parent < 0 ? Frame{} : world[body.parent]) * body.local;
            for (const TreeJoint& j : body.joints) {
                if (j.motion == Motion::Free) {
                    const auto v = take(7, {f.position.x(), f.position.y(), f.position.z(), f.rotation.w(), f.rotation.x(), f.rotation.y(),
                                            f.rotation.z()});
                    f = Frame{Vec3(v[0], v[1], v[2]), Quat(v[3], v[4], v[5], v[6]).normalized()};
                } else if (j.motion == Motion::Slide) {
                    f.position += f.rotation * j.axis * (take(1, {j.ref})[0] - j.ref);
                } else {
                    Quat turn;
                    if (j.motion == Motion::Hinge) {
                        turn = axis_angle(take(1, {j.ref})[0] - j.ref, j.axis);
                    } else {
                        const auto v = take(4, {1, 0, 0, 0});
                        turn = Quat(v[0], v[1], v[2], v[3]).normalized();
                    }
                    const Vec3 anchor = f.to_world(j.pos);
                    f.rotation = (f.rotation * turn).normalized();
                    f.position = anchor - f.rotation * j.pos;
                }
                kj_pose pose{{kMmPerM * f.position.x(), kMmPerM * f.position.y(), kMmPerM * f.position.z()},
                             {f.rotation.x(), f.rotation.y(), f.rotation.z(), f.rotation.w()}};
                call(kj_body_set_pose(m_, j.body, &pose), key);
            }
            world[b] = f;
        }
        if (next < qpos.size())
            fail(key, "qpos has " + std::to_string(qpos.size()) + " numbers, more than the model's " + std::to_string(next));
    }

    void read_equality(const Element* e) {
        const std::string kind = e->Name();
        if (const char* active = e->Attribute("active"); active && std::strcmp(active, "false") == 0) {
            note(e, "an inactive <" + kind + "> is left out");
            return;
        }
        if (kind == "connect") {
            if (e->Attribute("site1") || e->Attribute("site2")) fail(e, "site-based connect is not supported yet");
            const char* body1 = e->Attribute("body1");
            const char* anchor = e->Attribute("anchor");
            if (!body1 || !anchor) fail(e, "a connect needs body1 and anchor");
            const auto& [a, a_world] = body_named(e, body1);
            const char* body2 = e->Attribute("body2");
            const auto& [b, b_world] = body2 ? body_named(e, body2) : world_;
            (void)b_world;
            // The closure holds at the initial configuration (MuJoCo derives body2's anchor there).
            const Vec3 point = a_world.to_world(vector(e, "anchor", anchor));
            kj_joint_def def = joint_between(KJ_JOINT_SPHERICAL, a, b, point, Vec3::UnitZ());
            def.axis_b = {0, 0, 0};
            const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
            def.name = name.empty() ? nullptr : name.c_str();
            add_joint(def, e);
        } else if (kind == "joint") {
            read_joint_equality(e);
        } else {
            note(e, "<" + kind + "> equality constraints are not supported yet: imported without it");
        }
    }

    // joint1 - qpos0 = a0 + a1 (joint2 - qpos0) + a2 (...)^2 + ...: a coupling when a2 .. a4 are zero.
    void read_joint_equality(const Element* e) {
        const char* follower = e->Attribute("joint1");
        const char* leader = e->Attribute("joint2");
        if (!follower) fail(e, "a joint equality needs joint1");
        const char* text = e->Attribute("polycoef");
        const std::vector<double> c = text ? numbers(e, "polycoef", text, 5) : std::vector<double>{0, 1, 0, 0, 0};
        if (c[2] != 0.0 || c[3] != 0.0 || c[4] != 0.0) {
            fail(e, std::string("polycoef=\"") + text +
                        "\" couples the joints by a polynomial; kinematic-joints couples them linearly "
                        "(only the first two coefficients may be non-zero)");
        }
        if (!leader) {
            note(e, std::string("the joint equality holding ") + follower + " at a constant is not supported yet: drive the joint instead");
            return;
        }
        add_si_coupling(m_, e, leader, follower, c[1], c[0], true);
    }

    const std::pair<Placed, Frame>& body_named(const Element* e, const char* name) const {
        const auto it = bodies_.find(name);
        if (it == bodies_.end()) fail(e, std::string("no body is named '") + name + "'");
        return it->second;
    }

    kj_mechanism_id m_;
    bool degrees_ = true;
    bool autolimits_ = true;
    std::string euler_sequence_ = "xyz";
    std::map<std::string, Attributes> joint_defaults_{{"main", {}}};
    std::map<std::string, std::pair<Placed, Frame>> bodies_;  // MJCF body name: where it lives, its own frame
    const std::pair<Placed, Frame> world_{Placed{KJ_WORLD, Frame{}}, Frame{}};
    std::ostringstream notes_;
    std::vector<TreeBody> tree_;
    int current_parent_ = -1;
};

}  // namespace

std::string import_mjcf(std::string_view text, const char* keyframe, kj_mechanism_id mechanism) {
    return MjcfImporter(mechanism).run(text, keyframe);
}

}  // namespace kj::formats
