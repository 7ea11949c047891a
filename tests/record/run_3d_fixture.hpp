// A small hand-made 3D run for the tests of core/record (3D scenes do not
// compile yet): five particles, z up, one removed from frame 2 on.
#pragma once

#include <cstdint>
#include <filesystem>

#include "record/recorder.hpp"
#include "record/run_info.hpp"
#include "sim/snapshot.hpp"

namespace record_test {

// The run: 5 particles (kinds 0 0 1 1 0), a gauge at (x, y) and a probe at (x, y, z)
inline flotsam::record::RunInfo info_3d() {
  flotsam::record::RunInfo i;
  i.dimension = 3;
  i.case_name = "unit-3d";
  i.case_text = "[case]\nname = \"unit-3d\"\n";
  i.resolved_case_text = i.case_text;
  i.flotsam_version = "test";
  i.spacing = 0.02;
  i.rest_density = 1000.0;
  i.sound_speed = 20.0;
  i.gravity = {0.0, 0.0, -9.81};
  i.domain_min = {-0.1, -0.2, -0.3};
  i.domain_max = {1.1, 1.2, 1.3};
  i.view_min = {0.0, 0.01, 0.02};
  i.view_max = {1.0, 0.9, 0.8};
  i.water_height = 0.5;
  i.end_time = 1.0;
  i.output_interval = 0.1;
  i.kind = {0, 0, 1, 1, 0};
  i.gauges = {{"g1", 0.4, 0.25, 0.0}};
  i.probes = {{"p1", 0.5, 0.125, 0.75}};
  return i;
}

// Frame k: every particle but id 1 once k >= 2 (it "left the domain"); z
// spans [2 + 0.5 k, 6 + 0.5 k] (ids 0 .. 4, id 1 included while present)
inline flotsam::Snapshot frame_3d(int k) {
  flotsam::Snapshot s;
  s.dimension = 3;
  s.time = 0.1 * k;
  s.step = 10 * k;
  s.dt = 1e-3;
  for (std::uint32_t id = 0; id < 5; ++id) {
    if (k >= 2 && id == 1) continue;
    const float f = static_cast<float>(id) + 0.125f * static_cast<float>(k);
    s.x.push_back(f);
    s.y.push_back(-f);
    s.z.push_back(2.0f + static_cast<float>(id) + 0.5f * static_cast<float>(k));
    s.vx.push_back(0.5f * f);
    s.vy.push_back(1.0f / (f + 1.0f));
    s.vz.push_back(-0.25f * f);
    s.pressure.push_back(1000.0f * f);
    s.density.push_back(1000.0f + f);
    s.kind.push_back(id == 2 || id == 3 ? 1 : 0);
    s.id.push_back(id);
  }
  return s;
}

// A finished 3D recording of `frames` frames at dir/run.h5 (and run.xdmf)
inline std::filesystem::path write_run_3d(const std::filesystem::path& dir, int frames) {
  const std::filesystem::path p = dir / "run.h5";
  flotsam::record::Recorder rec(p, info_3d());
  for (int k = 0; k < frames; ++k) {
    flotsam::record::FrameSeries s;
    s.gauge_elevation = {0.01 * k};
    s.probe_pressure = {5000.0 + k};
    rec.append(frame_3d(k), s);
  }
  rec.finish("ok");
  return p;
}

}  // namespace record_test
