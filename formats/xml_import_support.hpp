// What the MJCF and URDF importers share: frames in metres, errors that name the XML line, and
// bodies in the ABI's mm.
#pragma once

#include "../capi/guard.hpp"
#include "../src/model/math.hpp"

#include <tinyxml2.h>
#include <Eigen/Geometry>

#include <string>
#include <string_view>

namespace kj::api::xml {

static_assert(TINYXML2_MAX_ELEMENT_DEPTH == KJ_MAX_XML_DEPTH, "the XML nesting limit is tinyxml2's");

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Element = tinyxml2::XMLElement;

constexpr double kMmPerM = 1000.0;

struct Frame {  // a world frame at the model's initial configuration, metres
    Vec3 position = Vec3::Zero();
    Quat rotation = Quat::Identity();
    Vec3 to_world(const Vec3& local) const { return position + rotation * local; }
    Vec3 to_local(const Vec3& world) const { return rotation.conjugate() * (world - position); }
    Frame operator*(const Frame& child) const { return Frame{to_world(child.position), (rotation * child.rotation).normalized()}; }
    Frame inverse() const { return Frame{-(rotation.conjugate() * position), rotation.conjugate()}; }
};

[[noreturn]] inline void fail(const Element* e, const std::string& sentence) {
    const std::string where = e ? "line " + std::to_string(e->GetLineNum()) + ": <" + e->Name() + "> " : "";
    throw ApiError(KJ_ERROR_PARSE, where + sentence);
}

// The document's root element, which must be `root_name`.
inline const Element* parse(tinyxml2::XMLDocument& doc, std::string_view text, const char* root_name, const char* format) {
    const tinyxml2::XMLError parsed = doc.Parse(text.data(), text.size());
    if (parsed == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
        throw ApiError(KJ_ERROR_PARSE, "line " + std::to_string(doc.ErrorLineNum()) + ": elements nest deeper than " +
                                           std::to_string(KJ_MAX_XML_DEPTH) + " levels (KJ_MAX_XML_DEPTH)");
    }
    if (parsed != tinyxml2::XML_SUCCESS) {
        throw ApiError(KJ_ERROR_PARSE, "malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr());
    }
    const Element* root = doc.RootElement();
    if (!root || std::string(root->Name()) != root_name)
        fail(root, std::string("a ") + format + " file has <" + root_name + "> at its root");
    return root;
}

// A body at a frame in metres, as the ABI takes it (mm).
inline kj_body_def body_def(const char* name, const Frame& world, bool fixed) {
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    def.name = name;
    def.fixed = fixed ? 1 : 0;
    def.pose.position = {kMmPerM * world.position.x(), kMmPerM * world.position.y(), kMmPerM * world.position.z()};
    def.pose.rotation = {world.rotation.x(), world.rotation.y(), world.rotation.z(), world.rotation.w()};
    return def;
}

}  // namespace kj::api::xml
