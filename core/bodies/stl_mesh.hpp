// Closed triangle meshes read from STL files: the hulls of 3D bodies.
//
// An STL file (binary or ASCII) is a list of triangles; the reader welds
// vertices that are exactly equal into one and checks that the triangles
// bound a solid: none has zero area, every edge is shared by exactly two
// triangles (the surface is closed), the two run it in opposite directions
// (the orientation is consistent) and the enclosed volume is positive. A
// mesh whose normals all point inwards (negative volume) is turned inside out
// with a note; any other defect is an StlError naming the file and what is
// wrong. Units are metres, and the file's coordinates are the body frame.
//
// Why not ADMesh (libadmesh-dev 0.98.4, Debian bookworm), evaluated for this:
// its stl_open prints its errors to stderr and leaves only a flag (no message
// to show the user), it tells binary from ASCII by looking for bytes over 127
// in the first 128 (a binary file whose header begins "solid" with small
// numbers is read as ASCII and reported as "an empty file"), it reported a
// valid one-triangle ASCII file as "an empty file" too, and
// stl_check_facets_exact removes degenerate facets silently rather than
// reporting them. The reader here is small and says exactly what is wrong.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flotsam {

using Vec3d = std::array<double, 3>;  // (x, y, z), m

struct TriangleMesh {
  std::vector<Vec3d> vertices;                          // body frame, m; each point once
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
  std::vector<std::string> notes;                       // what the reader changed (turned inside out), for a warning
};

// A file that is not a closed, valid STL solid; what() names the file.
class StlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and checks the STL file at `file` (binary or ASCII).
TriangleMesh read_stl(const std::filesystem::path& file);

// The same from the file's bytes; `name` is the file named in messages.
TriangleMesh parse_stl(std::string_view bytes, const std::string& name);

}  // namespace flotsam
