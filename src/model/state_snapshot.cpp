#include "state_snapshot.hpp"

#include "error.hpp"
#include "joint_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

namespace kj {

namespace {

constexpr std::uint32_t kSnapshotMark = 0x54534A4B;  // "KJST" in the file's byte order
// mark, format, fingerprint, payload bytes, checksum
constexpr size_t kHeaderBytes = 4 + 4 + 8 + 8 + 8;

// FNV-1a: catches a damaged or cut buffer; not a defence against a crafted one (the reader checks
// every value's domain besides).
class Fnv1a {
public:
    void add(const void* data, size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (size_t k = 0; k < size; ++k) hash_ = (hash_ ^ bytes[k]) * 0x100000001B3ull;
    }
    template <class T>
    void add_value(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        add(&value, sizeof value);
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

[[noreturn]] void refuse(const std::string& why) { throw Error(ErrorCode::InvalidArgument, "not restored: " + why); }

// Writes (or, with no buffer, only counts) the fields in the order the reader takes them.
class Writer {
public:
    explicit Writer(unsigned char* out) : out_(out) {}
    size_t size() const { return size_; }

    template <class T>
    void raw(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (out_) std::memcpy(out_ + size_, &value, sizeof value);
        size_ += sizeof value;
    }
    void number(const double& value, const char*) { raw(value); }
    void any_number(const double& value, const char*) { raw(value); }
    void flag(const bool& value, const char*) { raw(static_cast<std::uint8_t>(value ? 1 : 0)); }
    void integer(const int& value, int, int, const char*) { raw(static_cast<std::int32_t>(value)); }
    void vec3(const Vec3& v, const char* what) {
        for (int k = 0; k < 3; ++k) number(v(k), what);
    }
    void rotation(const Quat& q, const char*) {
        raw(q.w());
        raw(q.x());
        raw(q.y());
        raw(q.z());
    }
    // A vector whose length the reader checks against `allowed` (exactly, or 0 when `or_empty`).
    template <class T, class Each>
    void sequence(const std::vector<T>& items, size_t, bool, const char*, Each&& each) {
        raw(static_cast<std::uint32_t>(items.size()));
        for (const T& item : items) each(item);
    }

private:
    unsigned char* out_;
    size_t size_ = 0;
};

// Reads what the Writer wrote, refusing a value outside its domain before the state is touched.
class Reader {
public:
    Reader(const unsigned char* bytes, size_t size) : bytes_(bytes), size_(size) {}
    bool at_end() const { return at_ == size_; }

    template <class T>
    T raw(const char* what) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (size_ - at_ < sizeof(T)) refuse(std::string("the snapshot ends inside ") + what);
        T value;
        std::memcpy(&value, bytes_ + at_, sizeof value);
        at_ += sizeof value;
        return value;
    }
    void number(double& value, const char* what) {
        value = raw<double>(what);
        if (!std::isfinite(value)) refuse(std::string(what) + " is not finite");
    }
    void any_number(double& value, const char* what) { value = raw<double>(what); }
    void flag(bool& value, const char* what) {
        const auto byte = raw<std::uint8_t>(what);
        if (byte > 1) refuse(std::string(what) + " is neither 0 nor 1");
        value = byte == 1;
    }
    void integer(int& value, int lowest, int highest, const char* what) {
        const auto read = raw<std::int32_t>(what);
        if (read < lowest || read > highest) {
            refuse(std::string(what) + " = " + std::to_string(read) + " is outside " + std::to_string(lowest) + " .. " +
                   std::to_string(highest));
        }
        value = read;
    }
    void vec3(Vec3& v, const char* what) {
        for (int k = 0; k < 3; ++k) number(v(k), what);
    }
    void rotation(Quat& q, const char* what) {
        double w, x, y, z;
        number(w, what);
        number(x, what);
        number(y, what);
        number(z, what);
        q = Quat(w, x, y, z);
        if (std::abs(q.squaredNorm() - 1.0) > 1e-9) refuse(std::string(what) + " is not a unit quaternion");
    }
    template <class T, class Each>
    void sequence(std::vector<T>& items, size_t allowed, bool or_empty, const char* what, Each&& each) {
        const auto count = raw<std::uint32_t>(what);
        const bool fits = or_empty ? (count == allowed || count == 0) : count == allowed;
        if (!fits) refuse(std::string(what) + ": " + std::to_string(count) + " where this mechanism has " + std::to_string(allowed));
        items.resize(count);
        for (T& item : items) each(item);
    }
    // A vector of any length up to `most`.
    template <class T, class Each>
    void bounded_sequence(std::vector<T>& items, size_t most, const char* what, Each&& each) {
        const auto count = raw<std::uint32_t>(what);
        if (count > most)
            refuse(std::string(what) + ": " + std::to_string(count) + ", more than the " + std::to_string(most) + " possible");
        items.resize(count);
        for (T& item : items) each(item);
    }

private:
    const unsigned char* bytes_;
    size_t size_;
    size_t at_ = 0;
};

// The writer writes every bounded sequence as a plain one.
template <class T, class Each>
void bounded_sequence(Writer& w, const std::vector<T>& items, size_t most, const char* what, Each&& each) {
    w.sequence(items, most, false, what, each);
}
template <class T, class Each>
void bounded_sequence(Reader& r, std::vector<T>& items, size_t most, const char* what, Each&& each) {
    r.bounded_sequence(items, most, what, each);
}

// A drive only on a drivable coordinate, a held limit only at one of the limits the model has now
// (set_limits releases a held limit: a snapshot from before cannot bring it back).
void check_joint_states(const Model& model, const State& decoded) {
    for (size_t s = 0; s < decoded.joint_states().size(); ++s) {
        const JointState& joint_state = decoded.joint_states()[s];
        const CoordinateSlot& slot = model.coordinate_slots()[s];
        const std::string which = "coordinate slot " + std::to_string(s) + " (joint " + std::to_string(slot.joint) + ")";
        if (joint_state.driven && !slot.drivable) refuse(which + " is driven but has no drivable value");
        const bool at_a_limit = slot.use_limits && (joint_state.limit_bound == slot.lower || joint_state.limit_bound == slot.upper);
        if (joint_state.limit_active && !at_a_limit) refuse(which + " is held at a limit the joint does not have now (its limits changed)");
    }
}

}  // namespace

// The State's fields, in one list that both directions walk (S: State or const State).
class StateSnapshotFields {
public:
    template <class Archive, class S>
    static void walk(Archive& ar, const Model& model, S& s) {
        const size_t bodies = model.bodies().size(), slots = model.coordinate_slots().size();
        const int joints = static_cast<int>(model.joints().size());
        const auto pose = [&](auto& p) {
            ar.vec3(p.position, "a pose's position");
            ar.rotation(p.rotation, "a pose's rotation");
        };
        ar.sequence(s.poses_, bodies, false, "poses", pose);
        ar.sequence(s.joints_, slots, false, "joint states", [&](auto& j) {
            ar.flag(j.driven, "driven");
            ar.number(j.drive_request, "a drive request");
            ar.number(j.drive_request_as_given, "a drive request");
            ar.number(j.drive_target, "a drive target");
            ar.flag(j.drive_clamped, "drive_clamped");
            ar.flag(j.limit_active, "limit_active");
            ar.number(j.limit_bound, "a limit bound");
            ar.number(j.value, "a joint value");
        });
        bounded_sequence(ar, s.targets_, bodies, "targets", [&](auto& t) {
            ar.integer(t.body, 0, static_cast<int>(bodies) - 1, "a target's body");
            ar.vec3(t.local_point, "a target's local point");
            ar.vec3(t.world_point, "a target's world point");
            ar.flag(t.has_orientation, "a target's orientation flag");
            ar.rotation(t.world_rotation, "a target's rotation");
        });
        auto& r = s.report_;
        ar.flag(r.converged, "converged");
        int termination = static_cast<int>(r.termination);
        ar.integer(termination, 0, static_cast<int>(kLastTermination), "the termination");
        if constexpr (!std::is_const_v<S>) r.termination = static_cast<Termination>(termination);
        for (auto* count : {&r.iterations, &r.factorizations, &r.substeps, &r.rejected_substeps, &r.active_limit_count,
                            &r.clamped_drive_count, &r.target_count})
            ar.integer(*count, 0, INT32_MAX, "a report count");
        ar.integer(r.worst_joint, -1, joints - 1, "the worst joint");
        for (auto* value :
             {&r.residual_mm, &r.structural_residual_mm, &r.drive_residual_mm, &r.solve_time_ms, &r.singularity_measure,
              &r.target_distance_mm, &r.structural_position_mm, &r.structural_angle_deg, &r.drive_position_mm, &r.drive_angle_deg})
            ar.any_number(*value, "a report figure");                       // a failed solve's residual may be infinite
        ar.number(r.constraint_singularity, "the constraint singularity");  // resolved before writing
        ar.flag(r.reachable, "reachable");
        // The history as the predictor reads it: its live entries, newest first. Where its ring stands,
        // the storage behind it and the kind of an empty one change no later solve, so no byte; nor do
        // entries of other rows (a body fixed or freed since), which no later solve uses but clears.
        auto& h = s.history_;
        constexpr int depth = MotionHistory::kDepth;
        int live = h.count;
        if constexpr (std::is_const_v<S>) {
            if (h.rows_version != rows_version(model, s)) live = 0;
        }
        ar.integer(live, 0, depth, "the history's length");
        if constexpr (!std::is_const_v<S>) h.count = live;
        bool tracking = live > 0 && h.tracking;
        ar.flag(tracking, "the history's kind");
        if constexpr (!std::is_const_v<S>) {
            h.tracking = tracking;
            h.newest = std::max(h.count - 1, 0);
        }
        for (int age = 0; age < live; ++age) {
            auto& closed = h.closed[(h.newest + depth - age) % depth];
            ar.sequence(closed.poses, bodies, true, "a history entry's poses", pose);
            bounded_sequence(ar, closed.inputs, slots + 3 * bodies, "a history entry's inputs",
                             [&](auto& input) { ar.number(input, "a history input"); });
        }
        if constexpr (!std::is_const_v<S>) {
            for (auto& closed : h.closed) {
                if (closed.poses.size() != bodies) closed.poses.assign(bodies, Pose{});  // as the predictor sizes them
            }
        }
        const auto twist = [&](auto& t) {
            for (int k = 0; k < 6; ++k) ar.number(t(k), "a rate");
        };
        ar.sequence(s.velocities_.bodies, bodies, true, "body velocities", twist);
        ar.sequence(s.velocities_.slot_rates, slots, true, "coordinate rates", [&](auto& v) { ar.number(v, "a rate"); });
        ar.sequence(s.accelerations_.bodies, bodies, true, "body accelerations", twist);
        ar.sequence(s.accelerations_.slot_accelerations, slots, true, "coordinate accelerations",
                    [&](auto& v) { ar.number(v, "an acceleration"); });
    }

    // What only one direction has: the epoch-relative marks, as numbers the other state can map.
    static void write_marks(Writer& w, const State& s) {
        // The history's rows relative to these: 0, as only a history that fits them is written.
        w.raw(static_cast<std::uint32_t>(0));
        w.raw(static_cast<std::uint8_t>(s.velocities_.of_epoch == s.epoch_));
        w.raw(static_cast<std::uint8_t>(s.accelerations_.of_epoch == s.epoch_));
    }
    static void read_marks(Reader& r, const Model& model, State& s) {
        // The decoded state is at epoch 0 with its own rows version 0; State::restore maps both.
        s.history_.rows_version = model.rows_version() + r.raw<std::uint32_t>("the history's rows");
        s.velocities_.of_epoch = current_mark(r, "the velocities' mark") ? 0 : ~std::uint64_t{0};
        s.accelerations_.of_epoch = current_mark(r, "the accelerations' mark") ? 0 : ~std::uint64_t{0};
        s.epoch_ = 0;
        s.rows_version_ = 0;
    }

private:
    static bool current_mark(Reader& r, const char* what) {
        bool current = false;
        r.flag(current, what);
        return current;
    }
};

std::uint64_t model_fingerprint(const Model& model) {
    Fnv1a h;
    h.add_value(model.bodies().size());
    for (const Body& body : model.bodies()) h.add_value(body.fixed);
    h.add_value(model.coordinate_slots().size());
    h.add_value(model.joints().size());
    const auto add_vec = [&](const Vec3& v) { h.add(v.data(), sizeof(double) * 3); };
    for (const Joint& joint : model.joints()) {
        const JointGeometry& g = joint.geometry;
        h.add_value(joint.spec.type);
        h.add_value(joint.spec.body_a);
        h.add_value(joint.spec.body_b);
        for (const Vec3* v : {&g.anchor_a, &g.anchor_b, &g.axis_a, &g.perp_a1, &g.perp_a2, &g.axis_b, &g.perp_b1, &g.perp_b2,
                              &g.primary_ref_b, &g.secondary_ref_a})
            add_vec(*v);
        h.add(g.relative_at_assembly.coeffs().data(), sizeof(double) * 4);
        for (double value : {g.offset_at_assembly, g.second_offset_at_assembly, g.lead_per_radian, g.distance, g.value_at_assembly})
            h.add_value(value);
    }
    h.add_value(model.couplings().size());
    for (const Coupling& c : model.couplings()) {
        h.add_value(c.slot_a);
        h.add_value(c.slot_b);
        h.add_value(c.ratio);
        h.add_value(c.offset);
    }
    return h.value();
}

size_t state_snapshot_size(const Model& model, const State& state) {
    Writer count(nullptr);
    StateSnapshotFields::walk(count, model, state);
    StateSnapshotFields::write_marks(count, state);
    return kHeaderBytes + count.size();
}

void write_state_snapshot(const Model& model, const State& state, unsigned char* out) {
    Writer payload(out + kHeaderBytes);
    StateSnapshotFields::walk(payload, model, state);
    StateSnapshotFields::write_marks(payload, state);
    Fnv1a checksum;
    checksum.add(out + kHeaderBytes, payload.size());
    Writer header(out);
    header.raw(kSnapshotMark);
    header.raw(kStateSnapshotFormat);
    header.raw(model_fingerprint(model));
    header.raw(static_cast<std::uint64_t>(payload.size()));
    header.raw(checksum.value());
}

void restore_state_snapshot(const Model& model, State& state, const unsigned char* bytes, size_t size) {
    if (size < kHeaderBytes) refuse("the " + std::to_string(size) + " bytes are shorter than a snapshot's header");
    Reader header(bytes, kHeaderBytes);
    if (header.raw<std::uint32_t>("the mark") != kSnapshotMark) refuse("the bytes are not a state snapshot (no KJST mark)");
    const auto format = header.raw<std::uint32_t>("the format");
    if (format != kStateSnapshotFormat) {
        refuse("the snapshot is of format " + std::to_string(format) + "; this library reads format " +
               std::to_string(kStateSnapshotFormat));
    }
    const auto fingerprint = header.raw<std::uint64_t>("the fingerprint");
    const auto payload_size = header.raw<std::uint64_t>("the length");
    if (payload_size != size - kHeaderBytes) {
        refuse("the snapshot says it is " + std::to_string(payload_size + kHeaderBytes) + " bytes long, but " + std::to_string(size) +
               " were given");
    }
    Fnv1a checksum;
    checksum.add(bytes + kHeaderBytes, payload_size);
    if (header.raw<std::uint64_t>("the checksum") != checksum.value()) refuse("the snapshot is damaged (its checksum does not match)");
    if (fingerprint != model_fingerprint(model)) {
        refuse("the snapshot is of another mechanism (other bodies, joints, couplings or geometry than this one's)");
    }
    Reader payload(bytes + kHeaderBytes, payload_size);
    State decoded;
    StateSnapshotFields::walk(payload, model, decoded);
    StateSnapshotFields::read_marks(payload, model, decoded);
    if (!payload.at_end()) refuse("the snapshot has bytes after its last field");
    for (const Target& target : decoded.targets()) model.check_target(target);
    check_joint_states(model, decoded);
    state.restore(decoded);
}

}  // namespace kj
