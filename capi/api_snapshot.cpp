// State snapshots through the C ABI (docs/snapshots.md): the whole variable state into a caller
// buffer and back.
#include "convert.hpp"

#include "../src/model/state_snapshot.hpp"
#include "../src/solve/constraint_singularity.hpp"

#include <string>

using namespace kj;
using namespace kj::api;

extern "C" {

KJ_API kj_status kj_mechanism_save_state(kj_mechanism_id mechanism, void* buffer, size_t capacity, size_t* out_needed) {
    return guarded(__func__, [&] {
        require_pointer(out_needed, "out_needed");
        Entry& e = lookup(mechanism);
        Mechanism& m = e.mechanism;
        // The report's constraint estimate needs this state's factorization, which the bytes do not
        // carry: made now, as reading the report would make it.
        solve_report_singularity(m.model(), m.mutable_state(), e.workspaces);
        const size_t needed = state_snapshot_size(m.model(), m.state());
        *out_needed = needed;
        if (capacity < needed) {
            throw ApiError(KJ_ERROR_CAPACITY,
                           "the buffer holds " + std::to_string(capacity) + " bytes, the snapshot needs " + std::to_string(needed));
        }
        require_pointer(buffer, "buffer");
        write_state_snapshot(m.model(), m.state(), static_cast<unsigned char*>(buffer));
    });
}

KJ_API kj_status kj_mechanism_restore_state(kj_mechanism_id mechanism, const void* buffer, size_t size) {
    return guarded(__func__, [&] {
        require_pointer(buffer, "buffer");
        Mechanism& m = lookup(mechanism).mechanism;
        restore_state_snapshot(m.model(), m.mutable_state(), static_cast<const unsigned char*>(buffer), size);
    });
}

}  // extern "C"
