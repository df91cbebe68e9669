// Debug-draw data through the C ABI (docs/editor.md): counted first, then written whole or not at all.
#include "convert.hpp"

#include "../src/analysis/debug_draw.hpp"
#include "../src/model/input_checks.hpp"

#include <cstring>
#include <string>

using namespace kj;
using namespace kj::api;

static_assert(static_cast<int>(DrawKind::Axis) == KJ_DRAW_AXIS && static_cast<int>(DrawKind::Value) == KJ_DRAW_VALUE);
static_assert(kStyleBodyA == KJ_STYLE_BODY_A && kStyleOpen == KJ_STYLE_OPEN && kStyleDriven == KJ_STYLE_DRIVEN);

namespace {

// Counts what the mechanism draws, and, once `write` is set, writes it into the caller's buffers.
class BufferSink : public DrawSink {
public:
    BufferSink(kj_draw_segment* segments, kj_draw_point* points, kj_draw_label* labels)
        : segments_(segments), points_(points), labels_(labels) {}
    bool write = false;
    int32_t segment_count = 0, point_count = 0, label_count = 0;

    void segment(const Vec3& from, const Vec3& to, DrawKind kind, int style, int joint, int body) override {
        if (write && segments_)
            segments_[segment_count] = kj_draw_segment{to_abi(from), to_abi(to), static_cast<int32_t>(kind), style, joint, body};
        ++segment_count;
    }
    void point(const Vec3& at, DrawKind kind, int style, int joint, int body) override {
        if (write && points_) points_[point_count] = kj_draw_point{to_abi(at), static_cast<int32_t>(kind), style, joint, body};
        ++point_count;
    }
    void label(const Vec3& at, DrawKind kind, int style, int joint, int body, const char* text) override {
        if (write && labels_) {
            kj_draw_label& l = labels_[label_count];
            l = kj_draw_label{to_abi(at), static_cast<int32_t>(kind), style, joint, body, {}};
            std::strncpy(l.text, text, KJ_DRAW_LABEL_BYTES - 1);
        }
        ++label_count;
    }

private:
    kj_draw_segment* segments_;
    kj_draw_point* points_;
    kj_draw_label* labels_;
};

template <class T>
void require_room(const T* buffer, int32_t capacity, int32_t needed, const char* name) {
    if (buffer != nullptr) require_capacity(capacity, static_cast<size_t>(needed), name);
}

}  // namespace

extern "C" {

KJ_API kj_status kj_mechanism_debug_draw(kj_mechanism_id mechanism, int32_t flags, double symbol_mm, kj_draw_segment* segments,
                                         int32_t segment_capacity, int32_t* out_segment_count, kj_draw_point* points,
                                         int32_t point_capacity, int32_t* out_point_count, kj_draw_label* labels, int32_t label_capacity,
                                         int32_t* out_label_count) {
    return guarded(__func__, [&] {
        require_pointer(out_segment_count, "out_segment_count");
        require_pointer(out_point_count, "out_point_count");
        require_pointer(out_label_count, "out_label_count");
        if (!std::isfinite(symbol_mm) || symbol_mm < 0.0 || symbol_mm > kMaxMagnitude)
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT,
                           "symbol_mm = " + std::to_string(symbol_mm) + ": 0 (the default) or a finite size in mm");
        if ((flags & ~(KJ_DRAW_NO_CONNECTORS | KJ_DRAW_NO_LABELS)) != 0)
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT,
                           "flags = " + std::to_string(flags) + ": only KJ_DRAW_NO_CONNECTORS and KJ_DRAW_NO_LABELS");
        const Mechanism& m = lookup(mechanism).mechanism;
        DrawOptions options;
        options.symbol_mm = symbol_mm;
        options.near_share = KJ_DRAW_NEAR_SHARE;
        options.connectors = (flags & KJ_DRAW_NO_CONNECTORS) == 0;
        options.labels = (flags & KJ_DRAW_NO_LABELS) == 0;
        BufferSink sink(segments, points, labels);
        debug_draw(m.model(), m.state(), options, sink);
        *out_segment_count = sink.segment_count;
        *out_point_count = sink.point_count;
        *out_label_count = sink.label_count;
        require_room(segments, segment_capacity, sink.segment_count, "segments");
        require_room(points, point_capacity, sink.point_count, "points");
        require_room(labels, label_capacity, sink.label_count, "labels");
        BufferSink writer(segments, points, labels);
        writer.write = true;
        debug_draw(m.model(), m.state(), options, writer);
    });
}

}  // extern "C"
