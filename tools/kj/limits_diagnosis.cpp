#include "limits_diagnosis.hpp"

#include "cli_support.hpp"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kjcli {

namespace {

// A copy through the JSON format, which keeps every number (save-then-load solves bit-identically).
class Copy {
public:
    explicit Copy(kj_mechanism_id m) {
        size_t needed = 0;
        kj_mechanism_save_json(m, nullptr, 0, &needed);
        std::string text(needed, '\0');
        check(kj_mechanism_save_json(m, text.data(), text.size(), &needed), "copy");
        check(kj_mechanism_load_json(text.data(), needed - 1, &id_, nullptr, 0), "copy");
    }
    ~Copy() { kj_mechanism_destroy(id_); }
    Copy(const Copy&) = delete;
    Copy& operator=(const Copy&) = delete;
    kj_mechanism_id id() const { return id_; }

private:
    kj_mechanism_id id_ = KJ_NULL_MECHANISM;
};

}  // namespace

std::vector<JointOutsideLimits> joints_outside_limits(kj_mechanism_id m) {
    std::vector<JointOutsideLimits> outside;
    for (int32_t j = 0; j < count_of(m, true); ++j) {
        kj_joint_def def;
        check(kj_joint_def_init(&def, sizeof def), "joint definition");
        check(kj_mechanism_get_joint_def(m, j, &def), "joint definition");
        double value = 0.0;
        if (!def.use_limits || kj_joint_get_value(m, j, &value) != KJ_OK) continue;
        if (value >= def.lower_limit && value <= def.upper_limit) continue;
        char text[512];
        const double shown = std::abs(value) < 1e-9 ? 0.0 : value;  // roundoff around a zero pose reads as 0
        std::snprintf(text, sizeof text, "%s (at %g %s, limits %g .. %g %s)", name_of(m, j, true).c_str(), shown, value_unit_name(def.type),
                      def.lower_limit, def.upper_limit, value_unit_name(def.type));
        outside.push_back({j, text});
    }
    return outside;
}

void explain_limits_assembly_cannot_meet(kj_mechanism_id m, const std::vector<JointOutsideLimits>& outside) {
    if (outside.empty()) return;
    if (isatty(STDERR_FILENO)) {
        std::fprintf(stderr, "kj: %zu joints start outside their limits; assembling once for each of them alone ...\n", outside.size());
    }
    std::string can, cannot;
    int starts = 0;
    for (const JointOutsideLimits& tried : outside) {
        Copy copy(m);
        for (const JointOutsideLimits& other : outside) {
            if (other.joint != tried.joint) check(kj_joint_set_limits(copy.id(), other.joint, 0, 0.0, 0.0), "lift limits");
        }
        kj_assembly_report a;
        a.struct_size = sizeof a;
        check(kj_mechanism_assemble(copy.id(), &a), "assemble");
        // Every group closed inside the limits: the finishing solve's own outcome is the report's.
        const bool inside = a.open_group_count == 0;
        if (!inside) starts = std::max(starts, a.starts);
        std::string& list = inside ? can : cannot;
        list += (list.empty() ? "" : ", ") + (inside ? name_of(m, tried.joint, true) : tried.text);
    }
    // A search that found nothing is not a proof that nothing exists: said as what was tried.
    if (!cannot.empty()) {
        std::fprintf(stderr, "kj: assembly found no closed pose with these inside their limits, each tried alone (%d starts): %s\n", starts,
                     cannot.c_str());
    }
    if (!can.empty()) std::fprintf(stderr, "kj: with each of these alone inside its limits, the loops close: %s\n", can.c_str());
}

}  // namespace kjcli
