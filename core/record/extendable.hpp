// Internal to flotsam_record: the datasets of run.h5 that grow by one row per
// frame: time series [frames], particle fields [frames, n] and particle
// vectors [frames, n, 3] (docs/record-format.md).
#pragma once

#include <hdf5.h>

#include <string>

#include "record/hdf5_handle.hpp"

namespace flotsam::record {

// An extendable dataset of rows of `n` values of `components` each:
// n = 0: one value per row ([frames], chunked 256 rows, for the time series);
// components 1: [frames, n]; components 3: [frames, n, 3]. Per-particle rows
// are chunked one frame per chunk (at most 2^20 particles) and, with
// `compress`, shuffled + deflated; float32 datasets are filled with NaN.
h5::Handle create_extendable(hid_t parent, const std::string& name, hid_t type, hsize_t n, bool compress,
                             int components = 1);

// Write row `row` (n x components values; n = 0: one value) of an
// extendable dataset, extending it to row + 1 rows.
void append_row(hid_t dataset, hsize_t row, hsize_t n, hid_t mem_type, const void* data, const std::string& name,
                int components = 1);

}  // namespace flotsam::record
