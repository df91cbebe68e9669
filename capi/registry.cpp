#include "registry.hpp"

#include "guard.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace kj::api {

namespace {

uint64_t make_id(uint32_t slot, uint32_t generation) { return (static_cast<uint64_t>(generation) << 32) | (slot + 1u); }

struct Registry {
    std::mutex mutex;
    SlotTable table;
};

Registry& registry() {
    static Registry instance;
    return instance;
}

thread_local std::vector<Entry*> held;  // this thread's lookups, until its outermost call returns

}  // namespace

void release_lookups() noexcept {
    for (Entry* entry : held) entry->users.fetch_sub(1, std::memory_order_release);
    held.clear();
}

SlotTable::Slot& SlotTable::slot_of(uint64_t id) {
    const uint32_t index = static_cast<uint32_t>(id & 0xffffffffu);
    const uint32_t generation = static_cast<uint32_t>(id >> 32);
    if (id == 0 || index == 0 || index > slots_.size()) {
        throw ApiError(KJ_ERROR_INVALID_HANDLE, "mechanism id " + std::to_string(id) + " is not a mechanism (null or never created)");
    }
    Slot& slot = slots_[index - 1];
    if (slot.generation != generation || !slot.entry) {
        throw ApiError(KJ_ERROR_INVALID_HANDLE, "mechanism id " + std::to_string(id) + " is stale: that mechanism was destroyed");
    }
    return slot;
}

uint64_t SlotTable::insert(std::unique_ptr<Entry> entry) {
    uint32_t index;
    if (!free_slots_.empty()) {
        index = free_slots_.back();
        free_slots_.pop_back();
    } else {
        if (slots_.size() >= 0xffffffffu) throw ApiError(KJ_ERROR_OUT_OF_MEMORY, "every mechanism id is in use or retired");
        slots_.emplace_back();
        index = static_cast<uint32_t>(slots_.size() - 1);
    }
    slots_[index].entry = std::move(entry);
    return make_id(index, slots_[index].generation);
}

Entry& SlotTable::at(uint64_t id) { return *slot_of(id).entry; }

std::unique_ptr<Entry> SlotTable::erase(uint64_t id) {
    Slot& slot = slot_of(id);
    std::unique_ptr<Entry> entry = std::move(slot.entry);
    // A slot whose generations are used up is retired, never reused: a stale id can never be valid
    // again (one slot per 2^32 - 1 create/destroy pairs on it).
    if (slot.generation == last_generation_) return entry;
    ++slot.generation;
    free_slots_.push_back(static_cast<uint32_t>(id & 0xffffffffu) - 1u);  // deque slots are not contiguous: use the id
    return entry;
}

uint64_t register_entry(std::unique_ptr<Entry> entry) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    return r.table.insert(std::move(entry));
}

Entry& lookup(uint64_t id) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    Entry& entry = r.table.at(id);
    held.push_back(&entry);  // may throw bad_alloc before the count moves: nothing to undo
    entry.users.fetch_add(1, std::memory_order_acquire);
    return entry;
}

std::unique_ptr<Entry> unregister_entry(uint64_t id) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    Entry& entry = r.table.at(id);
    const auto own = std::count(held.begin(), held.end(), &entry);
    if (entry.users.load(std::memory_order_acquire) > own) {
        throw ApiError(KJ_ERROR_INVALID_STATE,
                       "mechanism id " + std::to_string(id) +
                           " is in use by a call on another thread (a solve or a batch); destroy it after that call returns");
    }
    for (auto it = held.begin(); it != held.end();) {
        if (*it == &entry) {
            entry.users.fetch_sub(1, std::memory_order_release);
            it = held.erase(it);
        } else {
            ++it;
        }
    }
    return r.table.erase(id);
}

}  // namespace kj::api
