#include "registry.hpp"

#include "guard.hpp"

#include <deque>
#include <mutex>

namespace kj::api {

namespace {

struct Slot {
    std::unique_ptr<Entry> entry;
    uint32_t generation = 1;
};

struct Registry {
    std::mutex mutex;
    std::deque<Slot> slots;
    std::vector<uint32_t> free_slots;
};

Registry& registry() {
    static Registry instance;
    return instance;
}

uint64_t make_id(uint32_t slot, uint32_t generation) { return (static_cast<uint64_t>(generation) << 32) | (slot + 1u); }

Slot& slot_of(Registry& r, uint64_t id) {
    const uint32_t index = static_cast<uint32_t>(id & 0xffffffffu);
    const uint32_t generation = static_cast<uint32_t>(id >> 32);
    if (id == 0 || index == 0 || index > r.slots.size()) {
        throw ApiError(KJ_ERROR_INVALID_HANDLE, "mechanism id " + std::to_string(id) + " is not a mechanism (null or never created)");
    }
    Slot& slot = r.slots[index - 1];
    if (slot.generation != generation || !slot.entry) {
        throw ApiError(KJ_ERROR_INVALID_HANDLE, "mechanism id " + std::to_string(id) + " is stale: that mechanism was destroyed");
    }
    return slot;
}

}  // namespace

uint64_t register_entry(std::unique_ptr<Entry> entry) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    uint32_t index;
    if (!r.free_slots.empty()) {
        index = r.free_slots.back();
        r.free_slots.pop_back();
    } else {
        r.slots.emplace_back();
        index = static_cast<uint32_t>(r.slots.size() - 1);
    }
    r.slots[index].entry = std::move(entry);
    return make_id(index, r.slots[index].generation);
}

Entry& lookup(uint64_t id) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    return *slot_of(r, id).entry;
}

std::unique_ptr<Entry> unregister_entry(uint64_t id) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    Slot& slot = slot_of(r, id);
    std::unique_ptr<Entry> entry = std::move(slot.entry);
    ++slot.generation;
    if (slot.generation == 0) slot.generation = 1;
    r.free_slots.push_back(static_cast<uint32_t>(id & 0xffffffffu) - 1u);  // deque slots are not contiguous: use the id
    return entry;
}

}  // namespace kj::api
