#include "record/xdmf.hpp"

#include <cstdio>
#include <fstream>
#include <string_view>

#include "record/record_error.hpp"
#include "record/record_format.hpp"

namespace flotsam::record {

namespace {

// Row `frame` of /frames/<field> ([frames, n] float32) as an XDMF hyperslab
void hyperslab(std::string& s, const std::string& h5, std::string_view field, std::size_t frame,
               std::size_t frames, std::size_t n) {
  const std::string ns = std::to_string(n);
  s += "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " + ns + "\" Type=\"HyperSlab\">\n";
  s += "            <DataItem Dimensions=\"3 2\" Format=\"XML\">" + std::to_string(frame) + " 0 1 1 1 " +
       ns + "</DataItem>\n";
  s += "            <DataItem Dimensions=\"" + std::to_string(frames) + " " + ns +
       "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" + h5 + ":/frames/" + std::string(field) +
       "</DataItem>\n";
  s += "          </DataItem>\n";
}

// Row `frame` of /frames/<field> ([frames, n, 3] float32) as an XDMF
// hyperslab of n x 3 values: start (frame, 0, 0), stride 1, count (1, n, 3)
void hyperslab_3(std::string& s, const std::string& h5, std::string_view field, std::size_t frame,
                 std::size_t frames, std::size_t n) {
  const std::string ns = std::to_string(n);
  s += "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"" + ns + " 3\" Type=\"HyperSlab\">\n";
  s += "            <DataItem Dimensions=\"3 3\" Format=\"XML\">" + std::to_string(frame) + " 0 0 1 1 1 1 " + ns +
       " 3</DataItem>\n";
  s += "            <DataItem Dimensions=\"" + std::to_string(frames) + " " + ns +
       " 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" + h5 + ":/frames/" + std::string(field) +
       "</DataItem>\n";
  s += "          </DataItem>\n";
}

// One attribute of a frame's grid: a hyperslab of a /frames dataset
void attribute(std::string& s, const std::string& h5, std::string_view field, bool vector, std::size_t frame,
               std::size_t frames, std::size_t n) {
  s += "        <Attribute Name=\"" + std::string(field) + "\" AttributeType=\"" + (vector ? "Vector" : "Scalar") +
       "\" Center=\"Node\">\n";
  if (vector)
    hyperslab_3(s, h5, field, frame, frames, n);
  else
    hyperslab(s, h5, field, frame, frames, n);
  s += "        </Attribute>\n";
}

}  // namespace

std::string xdmf_text(const std::string& h5, std::size_t n, const std::vector<double>& times, int dimension) {
  const std::string ns = std::to_string(n);
  std::string s;
  s += "<?xml version=\"1.0\" ?>\n";
  s += "<!-- Written by flotsam: the frames of " + h5 + " for ParaView (docs/record-format.md) -->\n";
  s += "<Xdmf Version=\"3.0\">\n  <Domain>\n";
  s += "    <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    // The frame's time and its points
    char t[40];
    std::snprintf(t, sizeof t, "%.17g", times[k]);
    s += "      <Grid Name=\"frame_" + std::to_string(k) + "\" GridType=\"Uniform\">\n";
    s += "        <Time Value=\"" + std::string(t) + "\"/>\n";
    s += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + ns + "\" NodesPerElement=\"1\"/>\n";
    // Geometry and the particle fields: 2D as before 3D, 3D from the [frames, n, 3] vectors
    if (dimension == 3) {
      s += "        <Geometry GeometryType=\"XYZ\">\n";
      hyperslab_3(s, h5, "position", k, times.size(), n);
      s += "        </Geometry>\n";
      for (const std::string_view field : {"velocity", "pressure", "density"})
        attribute(s, h5, field, field == "velocity", k, times.size(), n);
    } else {
      s += "        <Geometry GeometryType=\"X_Y\">\n";
      hyperslab(s, h5, "x", k, times.size(), n);
      hyperslab(s, h5, "y", k, times.size(), n);
      s += "        </Geometry>\n";
      for (const std::string_view field : {"vx", "vy", "pressure", "density"})
        attribute(s, h5, field, false, k, times.size(), n);
    }
    // The particle kinds (the same for every frame)
    s += "        <Attribute Name=\"kind\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    s += "          <DataItem Dimensions=\"" + ns + "\" NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">" + h5 +
         ":/particles/kind</DataItem>\n";
    s += "        </Attribute>\n";
    s += "      </Grid>\n";
  }
  s += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return s;
}

void write_xdmf(const std::filesystem::path& xdmf_path, const std::filesystem::path& h5_path,
                std::size_t particles, const std::vector<double>& times, int dimension) {
  std::ofstream out(xdmf_path, std::ios::binary | std::ios::trunc);
  out << xdmf_text(h5_path.filename().string(), particles, times, dimension);
  if (!out) throw RecordError(xdmf_path.string() + ": cannot write");
}

}  // namespace flotsam::record
