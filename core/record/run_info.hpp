// RunInfo: what a recorded run says about itself beside its frames (the
// case, the constants a viewer needs, the particles and the time series it
// has). Plain data, no HDF5: the recorder writes it, the reader returns it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/snapshot.hpp"

namespace flotsam {

struct Model;
struct Snapshot;

namespace record {

// A named point where a time series is sampled (wave gauge: x, and y in 3D;
// probe: x, y, and z in 3D).
struct SeriesSite {
  std::string name;
  double x = 0.0;  // m
  double y = 0.0;  // m (probes; gauges in 3D)
  double z = 0.0;  // m (probes in 3D)
};

// A rigid body's outline (what pictures of the run draw), and a mooring line.
struct BodyGeometry {
  std::string name;
  std::vector<std::array<double, 2>> outline;  // closed polygon, body frame about the centre of mass, m
  bool paddle = false;                         // a wavemaker paddle
};
struct MooringGeometry {
  std::string body;                                 // the body it holds
  std::array<double, 3> anchor{0.0, 0.0, 0.0};      // world, m (z 0 in 2D)
  std::array<double, 3> attachment{0.0, 0.0, 0.0};  // body frame about the centre of mass, m (z 0 in 2D)
};

struct RunInfo {
  std::string case_name;
  std::string case_text;        // the case as run (TOML; OUTDIR/case.toml)
  std::string resolved_case_text;  // the scene after --set overrides, saved as TOML ("" if not known)
  std::string flotsam_version;

  int dimension = 2;  // 2 (x, y; y up) or 3 (x, y, z; z up)

  // Constants a viewer or a post-processor needs. The vectors have 3
  // components; a 2D run uses (and its file holds) the first 2, the third is 0.
  double spacing = 0.0;              // dx, m
  double smoothing_length = 0.0;     // h, m
  double rest_density = 0.0;         // rho0, kg/m^3
  double sound_speed = 0.0;          // c0, m/s
  double eos_stiffness = 0.0;        // B, Pa
  double eos_gamma = 7.0;            // -
  double background_pressure = 0.0;  // Pa
  std::array<double, 3> gravity{0.0, -9.81, 0.0};    // m/s^2
  std::array<double, 3> domain_min{0.0, 0.0, 0.0};   // m
  std::array<double, 3> domain_max{0.0, 0.0, 0.0};   // m
  std::array<double, 3> view_min{0.0, 0.0, 0.0};     // m: what a picture of the run shows: the
  std::array<double, 3> view_max{0.0, 0.0, 0.0};     //   particles at t = 0, plus headroom for splashes
  double water_height = 0.0;         // height of the water at t = 0 (max - min fluid y; z in 3D), m
  double end_time = 0.0;             // s
  double output_interval = 0.0;      // s

  // Particles, by id (0 .. N-1): kind 0 fluid, 1 wall, 2 body
  std::vector<std::uint8_t> kind;
  std::size_t particles() const { return kind.size(); }

  // Time series sampled at every frame (empty until the scene has them)
  std::vector<std::string> bodies;
  std::vector<SeriesSite> gauges;
  std::vector<SeriesSite> probes;

  // Geometry for pictures: body outlines in the case's order, mooring lines
  std::vector<BodyGeometry> body_geometry;
  std::vector<MooringGeometry> moorings;

  // Paddles, for the recorder's checkpoint slots (their drives: State::paddles),
  // 2D and 3D alike (3D bodies have no outline in body_geometry; the recorder
  // takes the larger of this and the paddles among the outlines). A RunReader
  // leaves it 0: the checkpoint's own "paddles" attribute counts them there.
  std::size_t paddles = 0;
  // Some body has a PTO (Model::ptos): the checkpoint slots get "bodies_pto".
  bool ptos = false;
};

// The run information of a compiled model and its first snapshot (t = 0).
RunInfo make_run_info(const Model& model, const Snapshot& first, std::string case_text,
                      std::string flotsam_version);

// One rigid body at a frame time (the columns of bodies.csv; the snapshot's
// own record of a body, its name left empty when read back).
using BodySample = BodyFrame;

// Time series values at one frame, in the order of RunInfo's lists.
struct FrameSeries {
  std::vector<BodySample> bodies;
  std::vector<double> gauge_elevation;  // m
  std::vector<double> probe_pressure;   // Pa
};

}  // namespace record
}  // namespace flotsam
