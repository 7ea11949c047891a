// run.xdmf: the XDMF 3 sidecar that lets ParaView (and VisIt) open run.h5:
// a temporal collection of point clouds, one per frame, each a hyperslab of
// the /frames datasets. Written when the run finishes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace flotsam::record {

// The XDMF text for `h5_file_name` (relative to the .xdmf, e.g. "run.h5")
// with `particles` particles and one grid per frame time; a 2D run's
// geometry is X_Y (/frames/x, /frames/y), a 3D run's (dimension 3) XYZ
// (/frames/position) with the vector attribute velocity.
std::string xdmf_text(const std::string& h5_file_name, std::size_t particles,
                      const std::vector<double>& times, int dimension = 2);

// Write it to `xdmf_path`, naming `h5_path` by its file name. Throws RecordError.
void write_xdmf(const std::filesystem::path& xdmf_path, const std::filesystem::path& h5_path,
                std::size_t particles, const std::vector<double>& times, int dimension = 2);

}  // namespace flotsam::record
