#include "urdf_import.hpp"

#include "xml_import_support.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

namespace kj::formats {

namespace {

using namespace xml;

Vec3 triple(const Element* e, const char* attribute, const Vec3& fallback) {
    const char* text = e ? e->Attribute(attribute) : nullptr;
    if (!text) return fallback;
    std::istringstream in(text);
    Vec3 v;
    std::string extra;
    if (!(in >> v.x() >> v.y() >> v.z()) || (in >> extra) || !v.allFinite())
        fail(e, std::string(attribute) + "=\"" + text + "\" needs 3 numbers");
    return v;
}

// URDF's rpy: fixed-axis roll, pitch, yaw, so R = Rz(yaw) Ry(pitch) Rx(roll).
Quat from_rpy(const Vec3& rpy) {
    return axis_angle(rpy.z(), Vec3::UnitZ()) * axis_angle(rpy.y(), Vec3::UnitY()) * axis_angle(rpy.x(), Vec3::UnitX());
}

Frame origin_of(const Element* e) {
    const Element* origin = e->FirstChildElement("origin");
    return Frame{triple(origin, "xyz", Vec3::Zero()), from_rpy(triple(origin, "rpy", Vec3::Zero()))};
}

std::string link_of(const Element* e, const char* child) {
    const Element* c = e->FirstChildElement(child);
    const char* link = c ? c->Attribute("link") : nullptr;
    if (!link) fail(e, std::string("needs <") + child + " link=\"...\">");
    return link;
}

class UrdfImporter {
public:
    explicit UrdfImporter(kj_mechanism_id m) : m_(m) {}

    std::string run(std::string_view text) {
        tinyxml2::XMLDocument doc;
        const Element* robot = parse(doc, text, "robot", "URDF");
        for (const Element* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
            const char* name = l->Attribute("name");
            if (!name) fail(l, "a link needs a name");
            if (!links_.emplace(name, l).second) fail(l, std::string("a second link is named '") + name + "'");
        }
        std::map<std::string, const Element*> parent_joint;
        for (const Element* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
            const std::string child = link_of(j, "child"), parent = link_of(j, "parent");
            for (const std::string& l : {child, parent}) {
                if (!links_.count(l)) fail(j, "no link is named '" + l + "'");
            }
            if (child == parent) fail(j, "joins link '" + child + "' to itself");
            if (!parent_joint.emplace(child, j).second)
                fail(j, "link '" + child + "' has two parent joints: close loops with <loop_joint>");
            children_[parent].push_back(j);
        }
        int roots = 0;
        for (const auto& [name, link] : links_) {
            if (parent_joint.count(name)) continue;
            ++roots;
            // The world link is the world; any other root is the mechanism's fixed base.
            const Placed base = name == "world" ? Placed{KJ_WORLD, Frame{}} : Placed{add_body(name.c_str(), Frame{}, true, link), Frame{}};
            place_subtree(name, base, Frame{});
        }
        if (roots == 0 && !links_.empty()) fail(robot, "the joints form a cycle: every link has a parent");
        // A link no root reaches has a parent chain that closes on itself.
        for (const auto& [name, joint] : parent_joint) {
            if (!places_.count(name)) fail(joint, "link '" + name + "' is not connected to a root: its parent joints form a cycle");
        }
        for (const Element* j = robot->FirstChildElement("loop_joint"); j; j = j->NextSiblingElement("loop_joint")) add_loop_joint(j);
        // value = multiplier * leader + offset (rad or m), once every joint exists.
        for (const Element* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
            const Element* mimic = j->FirstChildElement("mimic");
            if (!mimic) continue;
            if (!mimic->Attribute("joint")) fail(mimic, "needs joint=\"...\", the joint it follows");
            add_si_coupling(m_, mimic, mimic->Attribute("joint"), j->Attribute("name"), mimic->DoubleAttribute("multiplier", 1.0),
                            mimic->DoubleAttribute("offset", 0.0), false);
        }
        if (robot->FirstChildElement("transmission")) notes_ << "transmissions carry no kinematics: drive their joints directly\n";
        return notes_.str();
    }

private:
    struct Placed {
        int32_t body;  // kj body or KJ_WORLD
        Frame frame;   // that body's world frame at assembly
    };
    struct LinkPlace {
        Placed placed;
        Frame world;  // the link's own frame
    };

    void call(kj_status status, const Element* e) {
        if (status != KJ_OK) fail(e, kj_last_error_message());
    }

    int32_t add_body(const char* name, const Frame& world, bool fixed, const Element* e) {
        const kj_body_def def = body_def(name, world, fixed);
        int32_t body = -1;
        call(kj_mechanism_add_body(m_, &def, &body), e);
        return body;
    }

    // A revolute or prismatic joint between two placed bodies; point and axis given in each link's frame.
    kj_joint_def joint_def(int32_t type, const LinkPlace& a, const Vec3& point_a, const Vec3& axis_a, const LinkPlace& b,
                           const Vec3& point_b, const Vec3& axis_b) const {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        def.type = type;
        def.body_a = a.placed.body;
        def.body_b = b.placed.body;
        // Link frame to its body's frame (a welded link sits somewhere inside its body).
        const Frame in_a = a.placed.frame.inverse() * a.world, in_b = b.placed.frame.inverse() * b.world;
        const Vec3 pa = kMmPerM * in_a.to_world(point_a), pb = kMmPerM * in_b.to_world(point_b);
        const Vec3 xa = in_a.rotation * axis_a, xb = in_b.rotation * axis_b;
        def.anchor_a = {pa.x(), pa.y(), pa.z()};
        def.anchor_b = {pb.x(), pb.y(), pb.z()};
        def.axis_a = {xa.x(), xa.y(), xa.z()};
        def.axis_b = {xb.x(), xb.y(), xb.z()};
        return def;
    }

    // A link to place, and how far through its child joints the walk has come.
    struct Visit {
        std::string link;
        Placed placed;
        Frame world;
        size_t next_child = 0;
    };

    // Depth first in document order, on an explicit stack: a file's depth must not be the thread's.
    void place_subtree(const std::string& root, const Placed& placed, const Frame& world) {
        std::vector<Visit> stack{Visit{root, placed, world}};
        places_[root] = LinkPlace{placed, world};
        while (!stack.empty()) {
            const std::vector<const Element*>& children = children_[stack.back().link];
            if (stack.back().next_child == children.size()) {
                stack.pop_back();
                continue;
            }
            const Element* j = children[stack.back().next_child++];
            const Visit parent = stack.back();  // a copy: the push below may move the stack
            stack.push_back(place_child(j, parent));
        }
    }

    // Tree joints place each child link at the middle of its joint's range (value_at_assembly says so):
    // loops are open there anyway, and the middle of the limits picks the branch the model means.
    Visit place_child(const Element* j, const Visit& parent) {
        const std::string child = link_of(j, "child");
        const char* type_text = j->Attribute("type");
        const std::string type = type_text ? type_text : "";
        const Frame joint_frame = parent.world * origin_of(j);
        Vec3 axis = triple(j->FirstChildElement("axis"), "xyz", Vec3::UnitX());
        if (axis.norm() == 0) fail(j, "axis is zero");
        axis.normalize();
        if (type == "fixed") {
            places_[child] = LinkPlace{parent.placed, joint_frame};  // welded into the parent's body
            return Visit{child, parent.placed, joint_frame};
        }
        int32_t kind = KJ_JOINT_REVOLUTE;
        if (type == "prismatic")
            kind = KJ_JOINT_PRISMATIC;
        else if (type == "planar")
            kind = KJ_JOINT_PLANAR;  // the axis is the plane's normal
        else if (type == "floating")
            kind = -1;
        else if (type != "revolute" && type != "continuous")
            fail(j, "type=\"" + type + "\" is not supported (revolute, continuous, prismatic, planar, fixed, floating)");
        double lower = 0, upper = 0, start = 0;
        const Element* limit = j->FirstChildElement("limit");
        const bool limited = (kind == KJ_JOINT_REVOLUTE || kind == KJ_JOINT_PRISMATIC) && type != "continuous" && limit &&
                             limit->Attribute("lower") && limit->Attribute("upper");
        if (limited) {
            lower = limit->DoubleAttribute("lower");
            upper = limit->DoubleAttribute("upper");
            if (!(lower <= upper)) fail(limit, "lower is above upper");
            start = 0.5 * (lower + upper);
        }
        Frame motion;
        if (kind == KJ_JOINT_REVOLUTE) motion.rotation = axis_angle(start, axis);
        if (kind == KJ_JOINT_PRISMATIC) motion.position = start * axis;
        const Frame child_world = joint_frame * motion;
        const char* child_name = links_.at(child)->Attribute("name");
        const Placed child_placed{add_body(child_name, child_world, false, j), child_world};
        places_[child] = LinkPlace{child_placed, child_world};
        if (kind >= 0) {
            kj_joint_def def = joint_def(kind, places_[parent.link], origin_of(j).position, origin_of(j).rotation * axis, places_[child],
                                         Vec3::Zero(), axis);
            def.name = j->Attribute("name");
            const double unit = joint_type_info(kind).value_unit == KJ_UNIT_MM ? kMmPerM : kDegPerRad;  // the file's SI units to the ABI's
            def.value_at_assembly = start * unit;
            def.use_limits = limited ? 1 : 0;
            def.lower_limit = lower * unit;
            def.upper_limit = upper * unit;
            call(kj_mechanism_add_joint(m_, &def, nullptr), j);
        }
        return Visit{child, child_placed, child_world};
    }

    // Drake's loop joint: a revolute about `axis`, expressed in frame F1 (xyz, rpy on link1) and in
    // frame F2 (on link2), whose origins coincide.
    void add_loop_joint(const Element* j) {
        const char* type = j->Attribute("type");
        if (!type || (std::strcmp(type, "continuous") != 0 && std::strcmp(type, "revolute") != 0))
            fail(j, "a loop joint must be continuous");
        Vec3 axis = triple(j->FirstChildElement("axis"), "xyz", Vec3::UnitX());
        if (axis.norm() == 0) fail(j, "axis is zero");
        axis.normalize();
        const Element* l1 = j->FirstChildElement("link1");
        const Element* l2 = j->FirstChildElement("link2");
        if (!l1 || !l2) fail(j, "needs <link1> and <link2>");
        const LinkPlace& a = place(l1);
        const LinkPlace& b = place(l2);
        const Quat r1 = from_rpy(triple(l1, "rpy", Vec3::Zero())), r2 = from_rpy(triple(l2, "rpy", Vec3::Zero()));
        kj_joint_def def =
            joint_def(KJ_JOINT_REVOLUTE, a, triple(l1, "xyz", Vec3::Zero()), r1 * axis, b, triple(l2, "xyz", Vec3::Zero()), r2 * axis);
        def.name = j->Attribute("name");
        call(kj_mechanism_add_joint(m_, &def, nullptr), j);
    }

    const LinkPlace& place(const Element* ref) const {
        const char* link = ref->Attribute("link");
        if (!link) fail(ref, "needs link=\"...\"");
        const auto it = places_.find(link);
        if (it == places_.end()) fail(ref, std::string("no link is named '") + link + "'");
        return it->second;
    }

    kj_mechanism_id m_;
    std::map<std::string, const Element*> links_;
    std::map<std::string, std::vector<const Element*>> children_;
    std::map<std::string, LinkPlace> places_;
    std::ostringstream notes_;
};

}  // namespace

std::string import_urdf(std::string_view text, kj_mechanism_id mechanism) { return UrdfImporter(mechanism).run(text); }

}  // namespace kj::formats
