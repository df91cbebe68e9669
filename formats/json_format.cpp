#include "json_format.hpp"

#include "format_error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

namespace kj::formats {

namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;  // the writer keeps the format's own key order

constexpr int kFormatVersion = 1;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr const char* kFormatName = "kinematic-joints";

[[noreturn]] void fail(const std::string& where, const std::string& sentence) {
    throw FormatError(KJ_ERROR_PARSE, "at " + (where.empty() ? std::string("/") : where) + ": " + sentence);
}

// A kj_* call made while loading: its failure becomes a file error at the value that caused it.
void call(kj_status status, const std::string& where) {
    if (status != KJ_OK) fail(where, kj_last_error_message());
}

ordered vec(const kj_vec3& v) { return ordered::array({v.x, v.y, v.z}); }

// The file's names of KJ_LINEAR_BACKEND_*, in value order.
constexpr const char* kLinearBackendNames[] = {"block_cholesky", "cholmod", "dense"};

int32_t linear_backend_from(const std::string& name, const std::string& where) {
    for (int32_t k = 0; k < 3; ++k) {
        if (name == kLinearBackendNames[k]) return k;
    }
    fail(where, "linear backend '" + name + "' is not one of \"block_cholesky\", \"cholmod\" or \"dense\"");
}

// Objects one key per line, arrays of numbers on one line: a file a person can read and diff.
void write(const ordered& value, int indent, std::string& out) {
    const std::string pad(indent + 2, ' ');
    if (value.is_object() && !value.empty()) {
        out += "{\n";
        size_t k = 0;
        for (auto it = value.begin(); it != value.end(); ++it, ++k) {
            out += pad + ordered(it.key()).dump() + ": ";
            write(it.value(), indent + 2, out);
            out += k + 1 < value.size() ? ",\n" : "\n";
        }
        out += std::string(indent, ' ') + "}";
    } else if (value.is_array() && !value.empty() && value.front().is_structured()) {
        out += "[\n";
        for (size_t k = 0; k < value.size(); ++k) {
            out += pad;
            write(value[k], indent + 2, out);
            out += k + 1 < value.size() ? ",\n" : "\n";
        }
        out += std::string(indent, ' ') + "]";
    } else if (value.is_array()) {
        out += "[";
        for (size_t k = 0; k < value.size(); ++k) out += (k ? ", " : "") + value[k].dump();
        out += "]";
    } else {
        out += value.dump();
    }
}

// An integer field as int32: out-of-range values are errors naming the field, never truncated.
int32_t checked_int32(const json& v, const std::string& where) {
    if (!v.is_number_integer()) fail(where, "expected an integer");
    const bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= static_cast<uint64_t>(INT32_MAX)
                                             : v.get<int64_t>() >= INT32_MIN && v.get<int64_t>() <= INT32_MAX;
    if (!fits) fail(where, v.dump() + " is out of range (-2147483648 .. 2147483647)");
    return static_cast<int32_t>(v.get<int64_t>());
}

// The reader's view of one JSON object: typed fields, every key accounted for, errors with a pointer.
class Reader {
public:
    Reader(const json& value, std::string where, double mm, double deg) : value_(value), where_(std::move(where)), mm_(mm), deg_(deg) {
        if (!value_.is_object()) fail(where_, "expected an object");
    }

    void allow_only(std::initializer_list<const char*> keys) const {
        for (auto it = value_.begin(); it != value_.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            if (!known) fail(where_, "unknown key '" + it.key() + "'");
        }
    }
    bool has(const char* key) const { return value_.contains(key) && !value_.at(key).is_null(); }
    std::string at(const char* key) const { return where_ + "/" + key; }
    const json& raw(const char* key) const { return value_.at(key); }

    double number(const char* key, double fallback, double unit = 1.0) const {
        if (!has(key)) return fallback;
        const json& v = value_.at(key);
        if (!v.is_number()) fail(at(key), "expected a number");
        const double x = v.get<double>();
        if (!std::isfinite(x)) fail(at(key), "the number is not finite");
        return unit == 1.0 ? x : x * unit;
    }
    int32_t integer(const char* key, int32_t fallback) const {
        if (!has(key)) return fallback;
        return checked_int32(value_.at(key), at(key));
    }
    bool boolean(const char* key, bool fallback) const {
        if (!has(key)) return fallback;
        if (!value_.at(key).is_boolean()) fail(at(key), "expected true or false");
        return value_.at(key).get<bool>();
    }
    std::string text(const char* key, const std::string& fallback) const {
        if (!has(key)) return fallback;
        if (!value_.at(key).is_string()) fail(at(key), "expected a string");
        return value_.at(key).get<std::string>();
    }
    void numbers(const char* key, double* out, size_t count, double unit) const {
        if (!has(key)) return;
        const json& v = value_.at(key);
        if (!v.is_array() || v.size() != count) fail(at(key), "expected an array of " + std::to_string(count) + " numbers");
        for (size_t i = 0; i < count; ++i) {
            if (!v[i].is_number()) fail(at(key) + "/" + std::to_string(i), "expected a number");
            out[i] = v[i].get<double>() * unit;
        }
    }
    double mm() const { return mm_; }
    double deg() const { return deg_; }

private:
    const json& value_;
    std::string where_;
    double mm_, deg_;  // file units to ABI units
};

// "a, b, ... or z"
std::string listed(const std::vector<std::string>& names) {
    std::string text;
    for (size_t index = 0; index < names.size(); ++index) {
        if (index > 0) text += index + 1 == names.size() ? " or " : ", ";
        text += names[index];
    }
    return text;
}

// The KJ_JOINT_* or KJ_COUPLING_* type the library names `name`: `name_of(type, &out)` is its naming
// call, which refuses the first number past the last type.
template <class NameOf>
int32_t type_named(const std::string& name, const std::string& where, const char* what, NameOf name_of) {
    std::vector<std::string> names;
    const char* known = nullptr;
    for (int32_t type = 0; name_of(type, &known) == KJ_OK; ++type) {
        if (name == known) return type;
        names.emplace_back(known);
    }
    fail(where, "unknown " + std::string(what) + " '" + name + "' (" + listed(names) + ")");
}

int32_t joint_type_from(const std::string& name, const std::string& where) {
    return type_named(name, where, "joint type", kj_joint_type_name);
}

// A body reference: a name, an index, or null / "world" for the world frame.
int32_t body_from(const Reader& r, const char* key, kj_mechanism_id m, int32_t body_count) {
    if (!r.has(key)) return KJ_WORLD;
    const json& v = r.raw(key);
    if (v.is_number_integer()) {
        const int32_t index = checked_int32(v, r.at(key));
        if (index < -1 || index >= body_count) fail(r.at(key), "no body has index " + std::to_string(index));
        return index;
    }
    if (!v.is_string()) fail(r.at(key), "expected a body name, a body index or null for the world");
    const std::string name = v.get<std::string>();
    int32_t body = KJ_WORLD;
    if (kj_mechanism_find_body(m, name.c_str(), &body) == KJ_OK) return body;
    if (name == "world") return KJ_WORLD;
    fail(r.at(key), "no body is named '" + name + "'");
}

void read_units(const json& root, double& mm, double& deg) {
    mm = 1.0;
    deg = 1.0;
    if (!root.contains("units")) return;
    const Reader units(root.at("units"), "/units", 1.0, 1.0);
    units.allow_only({"length", "angle"});
    const std::string length = units.text("length", "mm"), angle = units.text("angle", "deg");
    if (length == "m")
        mm = 1000.0;
    else if (length != "mm")
        fail(units.at("length"), "length unit '" + length + "' is neither \"mm\" nor \"m\"");
    if (angle == "rad")
        deg = kDegPerRad;
    else if (angle != "deg")
        fail(units.at("angle"), "angle unit '" + angle + "' is neither \"deg\" nor \"rad\"");
}

void read_settings(const json& root, kj_mechanism_id m, double mm, double deg) {
    if (!root.contains("solver")) return;
    const Reader r(root.at("solver"), "/solver", mm, deg);
    r.allow_only({"max_iterations", "max_substeps", "damping", "tolerance_mm", "length_scale_mm", "max_drive_step_deg", "max_drive_step_mm",
                  "use_dense_backend", "linear_backend"});
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    s.max_iterations = r.integer("max_iterations", s.max_iterations);
    s.max_substeps = r.integer("max_substeps", s.max_substeps);
    s.damping = r.number("damping", s.damping);
    // Named for the ABI's units: these are mm and degrees whatever the file's units say.
    s.tolerance_mm = r.number("tolerance_mm", s.tolerance_mm);
    s.length_scale_mm = r.number("length_scale_mm", s.length_scale_mm);
    s.max_drive_step_deg = r.number("max_drive_step_deg", s.max_drive_step_deg);
    s.max_drive_step_mm = r.number("max_drive_step_mm", s.max_drive_step_mm);
    s.use_dense_backend = r.boolean("use_dense_backend", false) ? 1 : 0;  // files of format 1 before linear_backend
    if (r.has("linear_backend")) s.linear_backend = linear_backend_from(r.text("linear_backend", ""), r.at("linear_backend"));
    call(kj_mechanism_set_solver_settings(m, &s), "/solver");
}

void read_bodies(const json& root, kj_mechanism_id m, double mm) {
    if (!root.contains("bodies")) return;
    const json& bodies = root.at("bodies");
    if (!bodies.is_array()) fail("/bodies", "expected an array of bodies");
    for (size_t b = 0; b < bodies.size(); ++b) {
        const std::string where = "/bodies/" + std::to_string(b);
        const Reader r(bodies[b], where, mm, 1.0);
        r.allow_only({"name", "fixed", "position", "rotation"});
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        const std::string name = r.text("name", "");
        def.name = name.c_str();
        def.fixed = r.boolean("fixed", false) ? 1 : 0;
        r.numbers("position", &def.pose.position.x, 3, mm);
        r.numbers("rotation", &def.pose.rotation.x, 4, 1.0);  // x, y, z, w as in kj_quat
        call(kj_mechanism_add_body(m, &def, nullptr), where);
    }
}

// A joint with several scalar coordinates gives its drives and limits per coordinate, by name:
// "drive": {"slide": 12}, "limits": {"x": [-10, 10]}. `apply` gets each named one with its unit.
// The index of the scalar coordinate (one drives and limits take) that `name` names; else a failure at `where`.
int scalar_coordinate_named(const kj_joint_type_info& info, const std::string& name, const std::string& where) {
    std::vector<std::string> names;
    for (int c = 0; c < info.scalar_coordinate_count; ++c) {
        if (name == info.coordinate_names[c]) return c;
        names.emplace_back(info.coordinate_names[c]);
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(where, "a " + std::string(info.name) + " joint has no coordinate '" + name + "' (" + (list.empty() ? "none" : list) + ")");
}

double file_unit_of(int32_t unit, double mm, double deg) { return unit == KJ_UNIT_DEG ? deg : mm; }

template <typename Apply>
void read_coordinate_values(const Reader& joint, const char* key, const kj_joint_type_info& info, Apply apply) {
    if (!joint.has(key)) return;
    if (!joint.raw(key).is_object())
        fail(joint.at(key), std::string("a ") + info.name + " joint's \"" + key + "\" is an object keyed by coordinate name");
    const Reader values(joint.raw(key), joint.at(key), joint.mm(), joint.deg());
    for (auto it = joint.raw(key).begin(); it != joint.raw(key).end(); ++it) {
        const int c = scalar_coordinate_named(info, it.key(), values.at(it.key().c_str()));
        apply(c, values, info.coordinate_names[c], file_unit_of(info.coordinate_units[c], joint.mm(), joint.deg()));
    }
}

void read_joints(const json& root, kj_mechanism_id m, double mm, double deg) {
    if (!root.contains("joints")) return;
    const json& joints = root.at("joints");
    if (!joints.is_array()) fail("/joints", "expected an array of joints");
    int32_t body_count = 0;
    kj_mechanism_body_count(m, &body_count);
    for (size_t j = 0; j < joints.size(); ++j) {
        const std::string where = "/joints/" + std::to_string(j);
        const Reader r(joints[j], where, mm, deg);
        r.allow_only({"name", "type", "body_a", "body_b", "anchor_a", "anchor_b", "axis_a", "axis_b", "limits", "value_at_assembly",
                      "drive", "lead", "distance"});
        if (!r.has("type")) fail(where, "a joint needs a \"type\"");
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        const std::string name = r.text("name", "");
        def.name = name.c_str();
        def.type = joint_type_from(r.text("type", ""), r.at("type"));
        def.body_a = body_from(r, "body_a", m, body_count);
        def.body_b = body_from(r, "body_b", m, body_count);
        r.numbers("anchor_a", &def.anchor_a.x, 3, mm);
        r.numbers("anchor_b", &def.anchor_b.x, 3, mm);
        r.numbers("axis_a", &def.axis_a.x, 3, 1.0);
        r.numbers("axis_b", &def.axis_b.x, 3, 1.0);
        const kj_joint_type_info info = joint_type_info(def.type);
        const double file_unit = file_unit_of(info.value_unit, mm, deg);  // file unit to the ABI's
        const bool per_coordinate = info.scalar_coordinate_count > 1;     // cylindrical, planar
        if (r.has("limits") && !per_coordinate) {
            double limits[2] = {0, 0};
            r.numbers("limits", limits, 2, file_unit);
            def.use_limits = 1;
            def.lower_limit = limits[0];
            def.upper_limit = limits[1];
        }
        def.value_at_assembly = r.number("value_at_assembly", 0.0, file_unit);
        def.lead = r.number("lead", 0.0, mm);  // per turn, whatever the angle unit
        def.distance = r.number("distance", 0.0, mm);
        int32_t joint = -1;
        call(kj_mechanism_add_joint(m, &def, &joint), where);
        if (per_coordinate) {
            read_coordinate_values(r, "limits", info, [&](int c, const Reader& values, const char* name, double unit) {
                double limits[2] = {0, 0};
                values.numbers(name, limits, 2, unit);
                call(kj_joint_set_coordinate_limits(m, joint, c, 1, limits[0], limits[1]), values.at(name));
            });
            read_coordinate_values(r, "drive", info, [&](int c, const Reader& values, const char* name, double unit) {
                call(kj_joint_set_coordinate_drive(m, joint, c, values.number(name, 0.0, unit)), values.at(name));
            });
        } else if (r.has("drive")) {
            call(kj_joint_set_drive(m, joint, r.number("drive", 0.0, file_unit)), r.at("drive"));
        }
    }
}

// A joint reference: a name or an index.
int32_t joint_from(const Reader& r, const char* key, kj_mechanism_id m) {
    if (!r.has(key)) fail(r.at(key), std::string("a coupling needs \"") + key + "\"");
    const json& v = r.raw(key);
    int32_t count = 0;
    kj_mechanism_joint_count(m, &count);
    if (v.is_number_integer()) {
        const int32_t index = checked_int32(v, r.at(key));
        if (index < 0 || index >= count) fail(r.at(key), "no joint has index " + std::to_string(index));
        return index;
    }
    if (!v.is_string()) fail(r.at(key), "expected a joint name or a joint index");
    int32_t joint = -1;
    if (kj_mechanism_find_joint(m, v.get<std::string>().c_str(), &joint) != KJ_OK)
        fail(r.at(key), "no joint is named '" + v.get<std::string>() + "'");
    return joint;
}

// The type of a mechanism's joint, from the library's table.
kj_joint_type_info type_of(kj_mechanism_id m, int32_t joint) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    kj_mechanism_get_joint_def(m, joint, &def);
    return joint_type_info(def.type);
}

// The file unit of a joint's value, or of its coordinate `coordinate` (-1: the value).
double value_file_unit(kj_mechanism_id m, int32_t joint, int32_t coordinate, double mm, double deg) {
    const kj_joint_type_info info = type_of(m, joint);
    return file_unit_of(coordinate < 0 ? info.value_unit : info.coordinate_units[coordinate], mm, deg);
}

// "coordinate_a": "slide" names a scalar coordinate of a cylindrical or planar joint; absent, the value.
int32_t coordinate_from(const Reader& r, const char* key, kj_mechanism_id m, int32_t joint) {
    if (!r.has(key)) return -1;
    return scalar_coordinate_named(type_of(m, joint), r.text(key, ""), r.at(key));
}

void read_couplings(const json& root, kj_mechanism_id m, double mm, double deg) {
    if (!root.contains("couplings")) return;
    const json& couplings = root.at("couplings");
    if (!couplings.is_array()) fail("/couplings", "expected an array of couplings");
    for (size_t c = 0; c < couplings.size(); ++c) {
        const std::string where = "/couplings/" + std::to_string(c);
        const Reader r(couplings[c], where, mm, deg);
        r.allow_only({"name", "type", "joint_a", "joint_b", "coordinate_a", "coordinate_b", "ratio", "offset"});
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        const std::string name = r.text("name", "");
        def.name = name.c_str();
        const std::string type = r.text("type", "linear");
        def.type = type_named(type, r.at("type"), "coupling type", kj_coupling_type_name);
        def.joint_a = joint_from(r, "joint_a", m);
        def.joint_b = joint_from(r, "joint_b", m);
        def.coordinate_a = coordinate_from(r, "coordinate_a", m, def.joint_a);
        def.coordinate_b = coordinate_from(r, "coordinate_b", m, def.joint_b);
        const double unit_a = value_file_unit(m, def.joint_a, def.coordinate_a, mm, deg);
        const double unit_b = value_file_unit(m, def.joint_b, def.coordinate_b, mm, deg);
        // A linear ratio is b's file unit per a's; a gear's turns per turn; a rack's length per turn.
        const double ratio_unit = def.type == KJ_COUPLING_LINEAR ? unit_b / unit_a : def.type == KJ_COUPLING_RACK_AND_PINION ? mm : 1.0;
        def.ratio = r.number("ratio", 1.0, ratio_unit);
        def.offset = r.number("offset", 0.0, unit_b);
        call(kj_mechanism_add_coupling(m, &def, nullptr), where);
    }
}

std::string line_and_column(std::string_view text, size_t byte) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

void load_json(std::string_view text, kj_mechanism_id m) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::out_of_range& e) {
        // A number beyond double's range (1e400): nlohmann quotes the number but not where it is, so
        // the position is that of the number's first appearance in the text.
        const std::string what = e.what();
        const size_t open = what.find('\''), close = what.rfind('\'');
        const std::string number = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
        const size_t at = number.empty() ? std::string_view::npos : text.find(number);
        throw FormatError(KJ_ERROR_PARSE, "malformed JSON" +
                                              (at == std::string_view::npos ? std::string() : " at " + line_and_column(text, at + 1)) +
                                              ": the number " + number + " is beyond the range of a double");
    } catch (const json::parse_error& e) {
        // nlohmann's message names the byte; the sentence after its prefix says what was wrong.
        std::string what = e.what();
        const size_t colon = what.find(": ", what.find("parse error"));
        what = colon == std::string::npos ? what : what.substr(colon + 2);
        throw FormatError(KJ_ERROR_PARSE, "malformed JSON at " + line_and_column(text, e.byte) + ": " + what);
    }
    const Reader file(root, "", 1.0, 1.0);
    file.allow_only({"format", "version", "units", "bodies", "joints", "couplings", "solver", "comment"});
    if (file.text("format", kFormatName) != kFormatName) fail("/format", "this is not a kinematic-joints file");
    const int32_t version = file.integer("version", kFormatVersion);
    if (version != kFormatVersion) fail("/version", "format version " + std::to_string(version) + " is not supported (1 is)");
    double mm = 1.0, deg = 1.0;
    read_units(root, mm, deg);
    read_settings(root, m, mm, deg);
    read_bodies(root, m, mm);
    read_joints(root, m, mm, deg);
    read_couplings(root, m, mm, deg);
}

namespace {

// A kj_* call made while saving: it cannot fail on a live mechanism, and says why if it does.
void require_ok(kj_status status) {
    if (status != KJ_OK) throw FormatError(status, kj_last_error_message());
}

ordered saved_settings(kj_mechanism_id m) {
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    require_ok(kj_mechanism_get_solver_settings(m, &s));
    return {{"max_iterations", s.max_iterations},
            {"max_substeps", s.max_substeps},
            {"damping", s.damping},
            {"tolerance_mm", s.tolerance_mm},
            {"length_scale_mm", s.length_scale_mm},
            {"max_drive_step_deg", s.max_drive_step_deg},
            {"max_drive_step_mm", s.max_drive_step_mm},
            {"linear_backend", kLinearBackendNames[s.linear_backend]}};
}

// Bodies are referred to by name where they have one, else by index.
ordered saved_bodies(kj_mechanism_id m, std::vector<ordered>& references) {
    int32_t count = 0;
    require_ok(kj_mechanism_body_count(m, &count));
    ordered bodies = ordered::array();
    for (int32_t b = 0; b < count; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        require_ok(kj_mechanism_get_body_def(m, b, &def));
        const std::string name = def.name;
        references.push_back(name.empty() ? ordered(b) : ordered(name));
        ordered out;
        if (!name.empty()) out["name"] = name;
        if (def.fixed) out["fixed"] = true;
        out["position"] = vec(def.pose.position);
        out["rotation"] = ordered::array({def.pose.rotation.x, def.pose.rotation.y, def.pose.rotation.z, def.pose.rotation.w});
        bodies.push_back(out);
    }
    return bodies;
}

ordered saved_joints(kj_mechanism_id m, const std::vector<ordered>& references) {
    auto body_ref = [&](int32_t body) -> ordered { return body == KJ_WORLD ? ordered(nullptr) : references[body]; };
    int32_t count = 0;
    require_ok(kj_mechanism_joint_count(m, &count));
    ordered joints = ordered::array();
    for (int32_t j = 0; j < count; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        require_ok(kj_mechanism_get_joint_def(m, j, &def));
        kj_joint_state state;
        require_ok(kj_joint_get_state(m, j, &state));
        const char* type_name = "";
        require_ok(kj_joint_type_name(def.type, &type_name));
        ordered out;
        if (def.name[0] != '\0') out["name"] = def.name;
        out["type"] = type_name;
        out["body_a"] = body_ref(def.body_a);
        out["body_b"] = body_ref(def.body_b);
        out["anchor_a"] = vec(def.anchor_a);
        out["anchor_b"] = vec(def.anchor_b);
        const kj_joint_type_info info = joint_type_info(def.type);
        if (info.axis_a_use != KJ_AXIS_UNUSED) out["axis_a"] = vec(def.axis_a);
        if (def.axis_b.x != 0.0 || def.axis_b.y != 0.0 || def.axis_b.z != 0.0) out["axis_b"] = vec(def.axis_b);
        if (def.use_limits) out["limits"] = ordered::array({def.lower_limit, def.upper_limit});
        if (def.value_at_assembly != 0.0) out["value_at_assembly"] = def.value_at_assembly;
        if (def.lead != 0.0) out["lead"] = def.lead;
        if (def.distance != 0.0) out["distance"] = def.distance;
        if (info.scalar_coordinate_count > 1) {
            ordered drives = ordered::object(), limits = ordered::object();
            for (int c = 0; c < info.scalar_coordinate_count; ++c) {
                kj_coordinate_state coordinate;
                coordinate.struct_size = sizeof coordinate;
                require_ok(kj_joint_get_coordinate_state(m, j, c, &coordinate));
                if (coordinate.driven) drives[info.coordinate_names[c]] = coordinate.drive_request;
                if (coordinate.use_limits)
                    limits[info.coordinate_names[c]] = ordered::array({coordinate.lower_limit, coordinate.upper_limit});
            }
            if (!limits.empty()) out["limits"] = limits;
            if (!drives.empty()) out["drive"] = drives;
        } else if (state.driven) {
            out["drive"] = state.drive_request;
        }
        joints.push_back(out);
    }
    return joints;
}

// Joints are referred to by name where they have one, else by index.
ordered saved_couplings(kj_mechanism_id m) {
    int32_t count = 0;
    require_ok(kj_mechanism_coupling_count(m, &count));
    ordered couplings = ordered::array();
    const auto joint_ref = [&](int32_t joint) -> ordered {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        require_ok(kj_mechanism_get_joint_def(m, joint, &def));
        return def.name[0] != '\0' ? ordered(std::string(def.name)) : ordered(joint);
    };
    for (int32_t c = 0; c < count; ++c) {
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        require_ok(kj_mechanism_get_coupling_def(m, c, &def));
        const char* type_name = "";
        require_ok(kj_coupling_type_name(def.type, &type_name));
        ordered out;
        if (def.name[0] != '\0') out["name"] = def.name;
        out["type"] = type_name;
        out["joint_a"] = joint_ref(def.joint_a);
        out["joint_b"] = joint_ref(def.joint_b);
        if (def.coordinate_a >= 0) out["coordinate_a"] = type_of(m, def.joint_a).coordinate_names[def.coordinate_a];
        if (def.coordinate_b >= 0) out["coordinate_b"] = type_of(m, def.joint_b).coordinate_names[def.coordinate_b];
        out["ratio"] = def.ratio;
        if (def.offset != 0.0) out["offset"] = def.offset;
        couplings.push_back(out);
    }
    return couplings;
}

}  // namespace

std::string save_json(kj_mechanism_id m) {
    ordered root;
    root["format"] = kFormatName;
    root["version"] = kFormatVersion;
    root["units"] = {{"length", "mm"}, {"angle", "deg"}};
    root["solver"] = saved_settings(m);
    std::vector<ordered> references;
    root["bodies"] = saved_bodies(m, references);
    root["joints"] = saved_joints(m, references);
    ordered couplings = saved_couplings(m);
    if (!couplings.empty()) root["couplings"] = couplings;
    std::string text;
    write(root, 0, text);
    return text;
}

}  // namespace kj::formats
