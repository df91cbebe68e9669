// Mechanism ids: slot + generation, so a stale or destroyed id is caught, never dereferenced.
#pragma once

#include "../src/mechanism.hpp"
#include "../src/validation.hpp"
#include "definition.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace kj::api {

struct Entry {
    Mechanism mechanism;
    std::vector<ValidationMessage> messages;  // from the last validation
    Definition definition;                    // the values as given, for saving
};

uint64_t register_entry(std::unique_ptr<Entry> entry);
// Throws ApiError(KJ_ERROR_INVALID_HANDLE) for a null, stale or destroyed id.
Entry& lookup(uint64_t id);
// Returns the entry so that it is destroyed outside the registry's lock.
std::unique_ptr<Entry> unregister_entry(uint64_t id);

}  // namespace kj::api
