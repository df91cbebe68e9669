// Decodes a fuzzer's bytes into choices. Past the end every read returns zero, so any input is a
// complete program and a shorter input is a prefix of a longer one (libFuzzer's mutations stay local).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace kj_fuzz {

class FuzzInput {
public:
    FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    bool exhausted() const { return position_ >= size_; }
    uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }
    int32_t small(int32_t count) { return count > 0 ? static_cast<int32_t>(byte() % count) : 0; }
    uint16_t u16() { return static_cast<uint16_t>(byte() | (byte() << 8)); }
    uint32_t u32() { return static_cast<uint32_t>(u16()) | (static_cast<uint32_t>(u16()) << 16); }

    // An index near the valid range [0, count): mostly valid, sometimes just outside or wild.
    int32_t index(int32_t count) {
        const uint8_t choice = byte();
        if (choice < 200) return count > 0 ? static_cast<int32_t>(choice % count) : 0;
        static constexpr int32_t kOutside[] = {-1, -2, INT32_MIN, INT32_MAX, 1 << 20};
        if (choice < 205) return kOutside[choice - 200];
        return count + (choice - 205) % 4;
    }

    // `index(count)` shifted by `offset`, in 64 bits and clamped: the wild values stay wild without overflowing.
    int32_t shifted_index(int32_t count, int32_t offset) {
        const int64_t shifted = static_cast<int64_t>(index(count)) + offset;
        return static_cast<int32_t>(std::clamp<int64_t>(shifted, INT32_MIN, INT32_MAX));
    }

    // A number from a table of hostile and ordinary values, or a small decimal.
    double number() {
        static constexpr double kValues[] = {0.0,   1.0,   -1.0,   0.5,      10.0, -10.0, 30.0,        -45.0, 90.0,  180.0, 360.0,  100.0,
                                             250.0, 1e-12, 1e-300, 4.9e-324, 1e9,  -1e9,  1.0000001e9, 1e10,  1e154, 1e200, -1e300, 1e308};
        const uint8_t choice = byte();
        constexpr size_t kCount = sizeof(kValues) / sizeof(kValues[0]);
        if (choice < kCount) return kValues[choice];
        if (choice == kCount) return std::numeric_limits<double>::quiet_NaN();
        if (choice == kCount + 1) return std::numeric_limits<double>::infinity();
        if (choice == kCount + 2) return -std::numeric_limits<double>::infinity();
        if (choice == kCount + 3) {
            double raw;
            const uint64_t bits = static_cast<uint64_t>(u32()) | (static_cast<uint64_t>(u32()) << 32);
            std::memcpy(&raw, &bits, sizeof raw);
            return raw;
        }
        return static_cast<int16_t>(u16()) / 64.0;
    }

    // A name: none, ordinary, repeated, long, or not UTF-8.
    std::string name() {
        static const char* const kNames[] = {"", "a", "b", "crank", "x\xff\xfe", "\xc3\xa9l\xc3\xa9ment", "\xe2\x82", "frame"};
        const uint8_t choice = byte();
        if (choice < 8) return kNames[choice];
        if (choice < 12) return std::string(static_cast<size_t>(u16()) % 5000, 'n');
        std::string numbered(1, 'n');
        numbered += std::to_string(choice);
        return numbered;
    }

private:
    const uint8_t* data_;
    size_t size_;
    size_t position_ = 0;
};

}  // namespace kj_fuzz
