// Mechanism ids: a destroyed id is refused for ever, even after its slot's generations run out.
#include "registry.hpp"

#include "guard.hpp"

#include <gtest/gtest.h>

#include <set>

namespace kj::api {
namespace {

bool refused(SlotTable& table, uint64_t id) {
    try {
        table.at(id);
        return false;
    } catch (const ApiError& e) {
        return e.status() == KJ_ERROR_INVALID_HANDLE;
    }
}

TEST(SlotTable, AStaleIdNeverComesBackWhenGenerationsRunOut) {
    constexpr uint32_t kLast = 5;  // the real table's is 2^32 - 1; the rule is the same
    SlotTable table(kLast);
    std::set<uint64_t> destroyed;
    for (int round = 0; round < 20; ++round) {
        const uint64_t id = table.insert(std::make_unique<Entry>());
        EXPECT_FALSE(destroyed.count(id)) << "a destroyed id was handed out again";
        for (uint64_t old : destroyed) EXPECT_TRUE(refused(table, old));
        table.erase(id);
        destroyed.insert(id);
    }
    for (uint64_t old : destroyed) EXPECT_TRUE(refused(table, old));
}

TEST(SlotTable, NullAndUnknownIdsAreRefused) {
    SlotTable table;
    EXPECT_TRUE(refused(table, 0));
    EXPECT_TRUE(refused(table, 12345));
    const uint64_t id = table.insert(std::make_unique<Entry>());
    EXPECT_NO_THROW(table.at(id));
    EXPECT_TRUE(refused(table, id + (uint64_t{1} << 32)));  // same slot, a generation it never had
}

}  // namespace
}  // namespace kj::api
