// libFuzzer target: bytes -> parse_stl (core/bodies/stl_mesh: binary or ASCII
// STL, welding, the closed-solid checks), then the mesh's mass properties and
// point queries for every mesh it accepts.
//
// Bad input must end in an StlError (what a case that names the mesh would
// report); anything else that escapes, a crash, a sanitizer report or a leak
// is a finding (docs/reliability.md, "Fuzzing"). An accepted mesh must have a
// positive, finite volume and a finite centroid, and the queries at its
// centroid and outside its bounds must give finite answers.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "bodies/mesh_mass_properties.hpp"
#include "bodies/mesh_query.hpp"
#include "bodies/stl_mesh.hpp"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_stl_reader: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  flotsam::TriangleMesh mesh;
  try {
    mesh = flotsam::parse_stl(bytes, "fuzz.stl");
  } catch (const flotsam::StlError&) {
    return 0;  // refused with a message: what it should do
  }

  // Accepted: a solid with a volume, and queries that answer
  const flotsam::MeshMassProperties m = flotsam::mesh_mass_properties(mesh);
  if (!(m.volume > 0) || !std::isfinite(m.volume)) finding("an accepted mesh without a positive finite volume");
  for (double x : m.centroid)
    if (!std::isfinite(x)) finding("an accepted mesh with a centroid that is not finite");
  const flotsam::MeshQuery query(std::move(mesh));
  const flotsam::Vec3d outside{query.upper()[0] + 1.0, query.upper()[1], query.lower()[2]};
  if (std::isfinite(query.upper()[0] + 1.0) && query.inside(outside)) finding("a point beyond the bounds is inside");
  if (std::isnan(query.signed_distance(m.centroid))) finding("the signed distance at the centroid is NaN");
  return 0;
}
