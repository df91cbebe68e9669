// Mechanism ids: slot + generation, so a stale or destroyed id is caught, never dereferenced.
#pragma once

#include "../src/analysis/validation.hpp"
#include "../src/model/mechanism.hpp"
#include "../src/solve/workspaces.hpp"

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace kj::api {

struct Entry {
    std::atomic<int> users{0};  // calls in flight that looked it up (see lookup)
    Mechanism mechanism;
    Workspaces workspaces;                    // the solver's caches for it
    std::vector<ValidationMessage> messages;  // from the last validation
};

// Slots with generations: an id is (generation << 32) | (slot + 1). Not thread-safe by itself; the
// functions below lock around the process's one table.
class SlotTable {
public:
    explicit SlotTable(uint32_t last_generation = 0xffffffffu) : last_generation_(last_generation) {}
    uint64_t insert(std::unique_ptr<Entry> entry);
    Entry& at(uint64_t id);                     // throws ApiError(KJ_ERROR_INVALID_HANDLE)
    std::unique_ptr<Entry> erase(uint64_t id);  // the slot is reused, or retired at its last generation

private:
    struct Slot {
        std::unique_ptr<Entry> entry;
        uint32_t generation = 1;
    };
    Slot& slot_of(uint64_t id);
    std::deque<Slot> slots_;
    std::vector<uint32_t> free_slots_;
    uint32_t last_generation_;
};

uint64_t register_entry(std::unique_ptr<Entry> entry);
// Throws ApiError(KJ_ERROR_INVALID_HANDLE) for a null, stale or destroyed id. The entry counts as in
// use until the outermost guarded() call on this thread returns (release_lookups).
Entry& lookup(uint64_t id);
// Returns the entry so that it is destroyed outside the registry's lock. Throws
// ApiError(KJ_ERROR_INVALID_STATE) while another thread's call is using it.
std::unique_ptr<Entry> unregister_entry(uint64_t id);

}  // namespace kj::api
