// Couplings: an exact linear equation between two joints' values (src/model/coupling.hpp).
#include "convert.hpp"

static_assert(static_cast<int>(kj::CouplingType::Linear) == KJ_COUPLING_LINEAR &&
                  static_cast<int>(kj::CouplingType::Gear) == KJ_COUPLING_GEAR &&
                  static_cast<int>(kj::CouplingType::RackAndPinion) == KJ_COUPLING_RACK_AND_PINION && kj::kCouplingTypeCount == 3,
              "kj.h's coupling types are the core's");

namespace kj::api {

namespace {

CouplingSpec coupling_spec_from(const kj_coupling_def& def) {
    if (!coupling_type_name(static_cast<CouplingType>(def.type))) {
        throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "type = " + std::to_string(def.type) + " is not a KJ_COUPLING_* type");
    }
    CouplingSpec spec;
    spec.name = name_of(def.name);
    spec.type = static_cast<CouplingType>(def.type);
    spec.joint_a = def.joint_a;
    spec.joint_b = def.joint_b;
    spec.ratio = def.ratio;
    spec.offset = def.offset;
    spec.coordinate_a = def.coordinate_a;
    spec.coordinate_b = def.coordinate_b;
    return spec;
}

}  // namespace

}  // namespace kj::api

using namespace kj;
using namespace kj::api;

KJ_API kj_status kj_coupling_def_init(kj_coupling_def* def, uint32_t struct_size) {
    return guarded(__func__, [&] {
        require_struct_size(def, struct_size, "def");
        std::memset(def, 0, sizeof *def);
        def->struct_size = sizeof *def;
        def->internal_cookie = kCouplingDefCookie;
        def->type = KJ_COUPLING_LINEAR;
        def->ratio = 1.0;
        def->coordinate_a = -1;  // the joints' values
        def->coordinate_b = -1;
    });
}

KJ_API kj_status kj_mechanism_add_coupling(kj_mechanism_id mechanism, const kj_coupling_def* def, int32_t* out_coupling) {
    return guarded(__func__, [&] {
        require_initialised(def, kCouplingDefCookie, "def");
        const CouplingSpec spec = coupling_spec_from(*def);
        const int coupling = lookup(mechanism).mechanism.add_coupling(spec);
        if (out_coupling) *out_coupling = coupling;
    });
}

KJ_API kj_status kj_mechanism_coupling_count(kj_mechanism_id mechanism, int32_t* out_count) {
    return guarded(__func__, [&] {
        require_pointer(out_count, "out_count");
        *out_count = static_cast<int32_t>(lookup(mechanism).mechanism.model().couplings().size());
    });
}

KJ_API kj_status kj_mechanism_get_coupling_def(kj_mechanism_id mechanism, int32_t coupling, kj_coupling_def* out_def) {
    return guarded(__func__, [&] {
        require_initialised(out_def, kCouplingDefCookie, "out_def");
        const Mechanism& m = lookup(mechanism).mechanism;
        m.model().require_coupling(coupling);
        const CouplingSpec& spec = m.model().couplings()[coupling].spec;
        out_def->name = spec.name.c_str();
        out_def->type = static_cast<int32_t>(spec.type);
        out_def->joint_a = spec.joint_a;
        out_def->joint_b = spec.joint_b;
        out_def->ratio = spec.ratio;
        out_def->offset = spec.offset;
        out_def->coordinate_a = spec.coordinate_a;
        out_def->coordinate_b = spec.coordinate_b;
    });
}

KJ_API kj_status kj_coupling_type_name(int32_t type, const char** out_name) {
    return guarded(__func__, [&] {
        require_pointer(out_name, "out_name");
        const char* name = type >= 0 ? coupling_type_name(static_cast<CouplingType>(type)) : nullptr;
        if (!name) {
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "coupling type " + std::to_string(type) + " is not a known coupling type (0 to " +
                                                          std::to_string(kCouplingTypeCount - 1) + ")");
        }
        *out_name = name;
    });
}
