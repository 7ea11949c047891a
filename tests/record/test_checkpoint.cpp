// Checkpoints in run.h5: every State field is known to core/record/checkpoint.hpp
// (written or named scratch); a checkpoint reads back bit for bit; the newer
// of the two slots wins; a continued recording keeps the frames before the
// checkpoint and appends after them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>

#include "record/checkpoint.hpp"
#include "record/reader.hpp"
#include "record/recorder.hpp"
#include "record_test_dir.hpp"
#include "support/field_count.hpp"

namespace fs = std::filesystem;
using namespace flotsam;
using namespace flotsam::record;

namespace {

using test::field_count;

TEST(Checkpoint, KnowsEveryFieldOfTheState) {
  // A failure here: a field was added to State (or a part of it). Write it in
  // core/record/checkpoint.hpp (for_each_particle_array, body_values, restore,
  // checkpoint_io.cpp), or name it scratch there, then update the count.
  EXPECT_EQ(field_count<State>(), kStateFields) << "State";
  EXPECT_EQ(field_count<ParticleArrays>(), kParticleArraysFields) << "ParticleArrays";
  EXPECT_EQ(field_count<IntegratorMemory>(), kIntegratorMemoryFields) << "IntegratorMemory";
  EXPECT_EQ(field_count<FluidRates>(), kFluidRatesFields) << "FluidRates";
  EXPECT_EQ(field_count<BodyState>(), kBodyStateFields) << "BodyState";
  EXPECT_EQ(field_count<BodyState3D>(), kBodyState3DFields) << "BodyState3D";
  EXPECT_EQ(sizeof(BodyState), (kBodyValues + kBodyValues3d + kBodyPtoValues) * sizeof(double))
      << "BodyState holds doubles only, all in body_values, body_values_3d and body_pto_values";
  EXPECT_EQ(sizeof(BodyState3D), kBodyValues3d * sizeof(double)) << "BodyState3D holds doubles only, all in body_values_3d";
  EXPECT_EQ(field_count<PaddleDrive>(), kPaddleDriveFields) << "PaddleDrive";
  EXPECT_EQ(sizeof(PaddleDrive), kPaddleValues * sizeof(double)) << "PaddleDrive holds doubles only, all in paddle_values";
}

using record_test::test_dir;

RunInfo small_info() {
  RunInfo i;
  i.case_name = "unit";
  i.case_text = "[case]\nname = \"unit\"\n";
  i.resolved_case_text = i.case_text;
  i.flotsam_version = "test";
  i.spacing = 0.02;
  i.view_max = {1.0, 1.0};
  i.kind = {0, 0, 1, 2, 0, 0};
  i.bodies = {"b"};
  i.body_geometry = {{"b", {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}}, true}};  // a paddle: the checkpoint holds its drive
  return i;
}

// A state of 5 of the 6 particles (one removed), values that tell fields apart
State small_state(double seed) {
  State s;
  s.particles.resize(5);
  std::size_t k = 0;
  for_each_particle_array(s, [&](const char*, std::vector<Real>& a) {
    ++k;
    if (k == 15) return;  // rates/txx stays empty (no SPS)
    a.resize(5);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = seed + 1.0 / static_cast<double>(3 * k + i + 1);
  });
  for (std::size_t i = 0; i < 5; ++i) {
    s.particles.id[i] = static_cast<std::uint32_t>(5 - i);  // some order that is not by id
    s.particles.kind[i] = i == 2 ? ParticleKind::wall : ParticleKind::fluid;
  }
  s.rates.max_acceleration = seed * 3.25;
  s.rates.max_viscous_rate = std::nextafter(seed, 10.0);
  s.bodies.resize(1);  // a paddle (small_info)
  double v = seed;
  for (double* p : body_values(s.bodies[0])) *p = (v += 0.1);
  s.paddles.resize(1);  // its drive, as steered
  for (double* p : paddle_values(s.paddles[0])) *p = (v += 0.01);
  s.time = seed * 0.01;
  s.dt = 1.0 / 3.0e4;
  s.step = static_cast<std::int64_t>(seed * 100);
  s.removed = 1;
  return s;
}

Snapshot small_frame(double t) {
  Snapshot f;
  f.time = t;
  for (std::uint32_t id = 0; id < 6; ++id) {
    for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.pressure, &f.density}) v->push_back(static_cast<float>(id) + static_cast<float>(t));
    f.kind.push_back(small_info().kind[id]);
    f.id.push_back(id);
  }
  f.bodies.push_back({"b", t, 2 * t, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  return f;
}

FrameSeries series_of(const Snapshot& f) {
  FrameSeries s;
  s.bodies = f.bodies;
  return s;
}

void expect_same_state(const State& a, const State& b) {
  std::vector<const std::vector<Real>*> va, vb;
  for_each_particle_array(a, [&](const char*, const std::vector<Real>& v) { va.push_back(&v); });
  for_each_particle_array(b, [&](const char*, const std::vector<Real>& v) { vb.push_back(&v); });
  ASSERT_EQ(va.size(), kParticleArrays);
  for (std::size_t k = 0; k < va.size(); ++k) EXPECT_EQ(*va[k], *vb[k]) << "array " << k;
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.kind, b.particles.kind);
  EXPECT_EQ(a.rates.max_acceleration, b.rates.max_acceleration);
  EXPECT_EQ(a.rates.max_viscous_rate, b.rates.max_viscous_rate);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const auto x = body_values(a.bodies[i]), y = body_values(b.bodies[i]);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(*x[k], *y[k]) << "body value " << k;
  }
  ASSERT_EQ(a.paddles.size(), b.paddles.size());
  for (std::size_t i = 0; i < a.paddles.size(); ++i) {
    const auto x = paddle_values(a.paddles[i]), y = paddle_values(b.paddles[i]);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(*x[k], *y[k]) << "paddle drive value " << k;
  }
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.removed, b.removed);
}

TEST(Checkpoint, ReadsBackBitForBitAndTheNewerSlotWins) {
  const fs::path path = test_dir() / "run.h5";
  {
    Recorder rec(path, small_info());
    rec.append(small_frame(0.0), series_of(small_frame(0.0)));
    EXPECT_FALSE(RunReader(path).checkpoint().has_value()) << "no checkpoint written yet";
    rec.write_checkpoint(small_state(1.0));
    rec.append(small_frame(0.1), series_of(small_frame(0.1)));
    rec.write_checkpoint(small_state(2.0));  // the other slot
    rec.append(small_frame(0.2), series_of(small_frame(0.2)));
    rec.write_checkpoint(small_state(3.0));  // the first slot again
    // Read while the writer still has it open (SWMR), as a restart after a kill does
    const auto c = RunReader(path).checkpoint();
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->frames, 3u);
    expect_same_state(c->state, small_state(3.0));
  }
  const auto c = RunReader(path).checkpoint();  // a writer that was never finished
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->frames, 3u);
  expect_same_state(c->state, small_state(3.0));
}

TEST(Checkpoint, ContinuedRecordingKeepsTheFramesBeforeIt) {
  const fs::path path = test_dir() / "run.h5";
  {
    Recorder rec(path, small_info());
    for (int k = 0; k < 4; ++k) {
      rec.append(small_frame(0.1 * k), series_of(small_frame(0.1 * k)));
      if (k == 1) rec.write_checkpoint(small_state(1.0));
    }
  }  // "killed" after frame 3: frames 2 and 3 are after the checkpoint
  {
    Recorder rec(path, small_info(), 2);
    EXPECT_EQ(rec.frames_written(), 2u);
    rec.append(small_frame(0.5), series_of(small_frame(0.5)));
    rec.write_checkpoint(small_state(4.0));
    rec.finish("ok");
  }
  const RunReader run(path);
  EXPECT_EQ(run.status(), "ok");
  ASSERT_EQ(run.frames(), 3u);
  EXPECT_EQ(run.times()[1], 0.1);
  EXPECT_EQ(run.times()[2], 0.5);
  EXPECT_EQ(run.frame(2).x, small_frame(0.5).x);
  ASSERT_EQ(run.frame(2).bodies.size(), 1u);
  EXPECT_EQ(run.frame(2).bodies[0].y, 1.0);
  EXPECT_EQ(run.body_series(0).size(), 3u);
  const auto c = run.checkpoint();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->frames, 3u);
  expect_same_state(c->state, small_state(4.0));
}

TEST(Checkpoint, RestoreKeepsTheCompiledGridAndScratch) {
  State fresh;
  fresh.grid.cells = {7, 3};
  fresh.rates.volume.assign(6, 1.0);
  Checkpoint c{small_state(5.0), 2};
  restore(fresh, std::move(c));
  expect_same_state(fresh, small_state(5.0));
  EXPECT_EQ(fresh.grid.cells[0], 7);
  EXPECT_EQ(fresh.rates.volume.size(), 6u);
}

TEST(Checkpoint, OneWithoutPaddleDrivesKeepsTheCompiledOnes) {
  // A checkpoint of an older flotsam (no drives): its paddles were never steered
  State fresh;
  fresh.paddles = {steady_drive(3.0, 0.1, 0.0)};
  Checkpoint c{small_state(5.0), 2};
  c.state.paddles.clear();
  restore(fresh, std::move(c));
  ASSERT_EQ(fresh.paddles.size(), 1u);
  EXPECT_EQ(fresh.paddles[0].omega_to, 3.0);
  EXPECT_EQ(fresh.paddles[0].amplitude_to, 0.1);
}

}  // namespace
