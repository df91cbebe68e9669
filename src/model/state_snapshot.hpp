// The State as bytes (docs/snapshots.md): an editor's undo and a simulation's rewind through the C
// ABI. A snapshot holds everything a later solve reads, so that after a restore every solve is
// bit-identical to a twin that never left. It carries a format version, the fingerprint of the
// model it belongs to and a checksum: a snapshot of another model, of another format or damaged is
// refused and the live state is left as it was.
#pragma once

#include "model.hpp"

#include <cstddef>
#include <cstdint>

namespace kj {

constexpr std::uint32_t kStateSnapshotFormat = 1;

// The topology and the frozen geometry: what makes two models solve alike from the same state. The
// limits, settings and names are left out (tunables a state stays valid under).
std::uint64_t model_fingerprint(const Model& model);

// The bytes the state takes (the same for every call until the state's targets or sizes change).
size_t state_snapshot_size(const Model& model, const State& state);
// Writes state_snapshot_size bytes to `out`. The report's constraint estimate must be resolved
// (not NaN): it needs the workspace's factorization, which a snapshot does not carry.
void write_state_snapshot(const Model& model, const State& state, unsigned char* out);
// Reads a snapshot back into `state` (State::restore): throws InvalidArgument, with what is wrong,
// before changing anything when the bytes are not a whole, undamaged snapshot of this model.
void restore_state_snapshot(const Model& model, State& state, const unsigned char* bytes, size_t size);

}  // namespace kj
