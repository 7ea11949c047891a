#include "record/extendable.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace flotsam::record {

using h5::Handle;
using h5::check;
using h5::kDefault;

namespace {

constexpr hsize_t kSeriesChunk = 256;               // rows per chunk of the 1D time series
constexpr hsize_t kMaxRowChunk = hsize_t{1} << 20;  // particles per chunk of a frame row

// The rank of a dataset of rows of n values of `components` each
int rank_of(hsize_t n, int components) { return n == 0 ? 1 : components == 1 ? 2 : 3; }

}  // namespace

Handle create_extendable(hid_t parent, const std::string& name, hid_t type, hsize_t n, bool compress,
                         int components) {
  // Shape: no rows yet, unlimited rows, one frame per chunk
  const int rank = rank_of(n, components);
  const auto c = static_cast<hsize_t>(components);
  const std::array<hsize_t, 3> dims{0, n, c};
  const std::array<hsize_t, 3> maxdims{H5S_UNLIMITED, n, c};
  const std::array<hsize_t, 3> chunk{n > 0 ? 1 : kSeriesChunk, std::min(n, kMaxRowChunk), c};
  const Handle space = check(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose,
                             "cannot make a dataspace for " + name);
  const Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot make properties");
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), "cannot chunk " + name);
  // Filters and the fill value (NaN: a removed particle)
  if (compress) {
    check(H5Pset_shuffle(dcpl.get()), "cannot set the shuffle filter on " + name);
    check(H5Pset_deflate(dcpl.get(), 4), "cannot set the deflate filter on " + name);
  }
  if (type == H5T_NATIVE_FLOAT) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    check(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_FLOAT, &nan), "cannot set a fill value");
  }
  return check(H5Dcreate2(parent, name.c_str(), type, space.get(), kDefault, dcpl.get(), kDefault),
               H5Dclose, "cannot create dataset " + name);
}

void append_row(hid_t dataset, hsize_t row, hsize_t n, hid_t mem_type, const void* data, const std::string& name,
                int components) {
  // Extend by one row, select it
  const auto c = static_cast<hsize_t>(components);
  const std::array<hsize_t, 3> dims{row + 1, n, c};
  check(H5Dset_extent(dataset, dims.data()), "cannot extend " + name);
  const Handle file_space = check(H5Dget_space(dataset), H5Sclose, "cannot select in " + name);
  const std::array<hsize_t, 3> start{row, 0, 0};
  const std::array<hsize_t, 3> count{1, n, c};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "cannot select in " + name);
  // Write it from a flat buffer
  const hsize_t mem_n = n > 0 ? n * c : 1;
  const Handle mem_space = check(H5Screate_simple(1, &mem_n, nullptr), H5Sclose, "cannot make a dataspace");
  check(H5Dwrite(dataset, mem_type, mem_space.get(), file_space.get(), kDefault, data), "cannot write " + name);
}

}  // namespace flotsam::record
