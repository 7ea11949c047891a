// Internal to flotsam_record: the /checkpoint group of run.h5, two slots
// ("a", "b") written in turn so that a run killed while writing one keeps the
// other. A slot's `frames` is set to -1 before its data is rewritten and to
// the frame count after, each step flushed: the newest slot with frames >= 0
// is complete. Everything is created before SWMR writing starts (SWMR allows
// writes to existing datasets only).
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <functional>
#include <optional>

#include "record/checkpoint.hpp"

namespace flotsam::record {

// Create /checkpoint/a and /checkpoint/b for `particles` particles, `bodies`
// bodies (paddles included) and the drives of `paddles` paddles; a 3D run
// (dimension 3) also gets the 3D arrays (checkpoint.hpp), a run with PTOs
// (`ptos`) the bodies' PTO values "bodies_pto".
void create_checkpoint_slots(hid_t file, std::size_t particles, std::size_t bodies, std::size_t paddles,
                             int dimension = 2, bool ptos = false);

// Does the file have checkpoint slots (a file of an older flotsam has none)?
bool has_checkpoint_slots(hid_t file);

// Write `state` (taken when `frames` frames were written) into the slot that
// does not hold the newest complete checkpoint; `flush` flushes the file.
void write_checkpoint(hid_t file, const State& state, std::size_t frames, const std::function<void()>& flush);

// The newest complete checkpoint, or nullopt when no slot is complete.
std::optional<Checkpoint> read_checkpoint(hid_t file);

}  // namespace flotsam::record
