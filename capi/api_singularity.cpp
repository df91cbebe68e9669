// Singularity measures through the C ABI (docs/motion.md, "Singularities").
#include "convert.hpp"
#include "output.hpp"

#include "../src/analysis/singularity.hpp"
#include "../src/model/input_checks.hpp"

#include <algorithm>

using namespace kj;
using namespace kj::api;

namespace {

// The first KJ_SINGULARITY_LISTED indices into `listed`; returns how many there are in all.
int32_t list_participants(const std::vector<Participant>& participants, int32_t* listed) {
    const size_t count = std::min<size_t>(participants.size(), KJ_SINGULARITY_LISTED);
    for (size_t k = 0; k < KJ_SINGULARITY_LISTED; ++k) listed[k] = k < count ? participants[k].index : -1;
    return static_cast<int32_t>(participants.size());
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_get_singularity(kj_mechanism_id mechanism, int32_t body, kj_vec3 local_point, int32_t with_orientation,
                                              kj_singularity_report* out_report) {
    return guarded(__func__, [&] {
        require_pointer(out_report, "out_report");
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        require_body_index(m, body);
        const Vec3 point = to_core(local_point);
        require_finite(point, "local_point");
        const SingularityQuery query = query_singularity(m.model(), m.mutable_state(), e.workspaces, body, point, with_orientation != 0);
        kj_singularity_report r{};
        r.factorized = query.factorized ? 1 : 0;
        r.constraint_measure = query.constraint_measure;
        r.inverse_measure = query.inverse.measure;
        r.constraint_joint_count = list_participants(query.constraint_joints, r.constraint_joints);
        r.constraint_body_count = list_participants(query.constraint_bodies, r.constraint_bodies);
        r.inverse_drive_count = list_participants(query.inverse.drives, r.inverse_drives);
        write_output(out_report, r);
    });
}

}  // extern "C"
