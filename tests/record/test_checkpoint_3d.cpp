// Checkpoints of a 3D run: every array of the 3D state (z, vz, their
// integrator memory, az, the 3D SPS stresses, shift_z) reads back bit for
// bit beside the 2D ones; a 3D recording continues from its checkpoint; a
// state of the other dimension, and damaged 3D lengths, are refused.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "record/checkpoint.hpp"
#include "record/reader.hpp"
#include "record/recorder.hpp"
#include "record_test_dir.hpp"
#include "run_3d_fixture.hpp"

namespace fs = std::filesystem;
using namespace flotsam;
using namespace flotsam::record;
using record_test::frame_3d;
using record_test::info_3d;
using record_test::test_dir;

namespace {

// A 3D state of 4 of the 5 particles of info_3d() (one removed), every array
// with values that tell arrays apart; rates/txz left empty (lengths 0)
State state_3d(double seed) {
  State s;
  s.particles.dimension = 3;
  s.particles.resize(4);
  std::size_t k = 0;
  const auto fill = [&](const char* path, std::vector<Real>& a) {
    ++k;
    if (std::string(path) == "rates/txz") return;
    a.resize(4);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = seed + 1.0 / static_cast<double>(7 * k + i + 1);
  };
  for_each_particle_array(s, fill);
  for_each_particle_array_3d(s, fill);
  for (std::size_t i = 0; i < 4; ++i) {
    s.particles.id[i] = static_cast<std::uint32_t>(4 - i);  // not by id; id 0 removed
    s.particles.kind[i] = i == 1 ? ParticleKind::wall : ParticleKind::fluid;
  }
  s.rates.max_acceleration = seed * 3.25;
  s.rates.max_viscous_rate = std::nextafter(seed, 10.0);
  s.time = seed * 0.01;
  s.dt = 1.0 / 3.0e4;
  s.step = static_cast<std::int64_t>(seed * 100);
  s.removed = 1;
  return s;
}

// Every array of the 2D and 3D lists, and the scalars, equal bit for bit
void expect_same_state_3d(const State& a, const State& b) {
  std::vector<const std::vector<Real>*> va, vb;
  std::vector<std::string> names;
  const auto into = [](auto& list) { return [&list](const char*, const std::vector<Real>& v) { list.push_back(&v); }; };
  for_each_particle_array(a, into(va));
  for_each_particle_array_3d(a, into(va));
  for_each_particle_array(b, into(vb));
  for_each_particle_array_3d(b, into(vb));
  for_each_particle_array(a, [&](const char* n, const std::vector<Real>&) { names.emplace_back(n); });
  for_each_particle_array_3d(a, [&](const char* n, const std::vector<Real>&) { names.emplace_back(n); });
  ASSERT_EQ(va.size(), kParticleArrays + kParticleArrays3d);
  for (std::size_t k = 0; k < va.size(); ++k) {
    ASSERT_EQ(va[k]->size(), vb[k]->size()) << names[k];
    for (std::size_t i = 0; i < va[k]->size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint64_t>((*va[k])[i]), std::bit_cast<std::uint64_t>((*vb[k])[i]))
          << names[k] << "[" << i << "]";
  }
  EXPECT_EQ(a.particles.dimension, b.particles.dimension);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.kind, b.particles.kind);
  EXPECT_EQ(a.rates.max_acceleration, b.rates.max_acceleration);
  EXPECT_EQ(a.rates.max_viscous_rate, b.rates.max_viscous_rate);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.removed, b.removed);
}

// The message of `f()`'s RecordError ("" if none)
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const RecordError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint3d, ReadsBackEveryArrayBitForBit) {
  const fs::path path = test_dir() / "run.h5";
  {
    Recorder rec(path, info_3d());
    rec.append(frame_3d(0), {{}, {0.0}, {0.0}});
    rec.write_checkpoint(state_3d(1.0));
    rec.append(frame_3d(1), {{}, {0.0}, {0.0}});
    rec.write_checkpoint(state_3d(2.0));  // the other slot: the newer one
    rec.finish("ok");
  }
  const auto c = RunReader(path).checkpoint();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->frames, 2u);
  EXPECT_EQ(c->state.particles.dimension, 3);
  EXPECT_TRUE(c->state.rates.txz.empty());
  EXPECT_EQ(c->state.particles.z.size(), 4u);
  expect_same_state_3d(c->state, state_3d(2.0));
}

TEST(Checkpoint3d, RestoreFillsTheThreeDimensionalArrays) {
  State fresh;
  fresh.particles.dimension = 3;
  fresh.grid.cells = {7, 3};
  Checkpoint c{state_3d(5.0), 2};
  restore(fresh, std::move(c));
  expect_same_state_3d(fresh, state_3d(5.0));
  EXPECT_EQ(fresh.grid.cells[0], 7);
}

TEST(Checkpoint3d, ContinuedRecordingCheckpointsAgain) {
  const fs::path path = test_dir() / "run.h5";
  {
    Recorder rec(path, info_3d());
    for (int k = 0; k < 3; ++k) {
      rec.append(frame_3d(k), {{}, {0.0}, {0.0}});
      if (k == 1) rec.write_checkpoint(state_3d(1.0));
    }
  }  // "killed" after frame 2, after the checkpoint at 2 frames
  const auto first = RunReader(path).checkpoint();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->frames, 2u);
  expect_same_state_3d(first->state, state_3d(1.0));
  {
    Recorder rec(path, info_3d(), first->frames);
    rec.append(frame_3d(4), {{}, {0.0}, {0.0}});
    rec.write_checkpoint(state_3d(4.0));
    rec.finish("ok");
  }
  const RunReader run(path);
  ASSERT_EQ(run.frames(), 3u);
  EXPECT_EQ(run.frame(2).z, frame_3d(4).z);
  const auto c = run.checkpoint();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->frames, 3u);
  expect_same_state_3d(c->state, state_3d(4.0));
}

TEST(Checkpoint3d, StateOfTheOtherDimensionIsRefused) {
  const fs::path dir = test_dir();
  {
    Recorder rec(dir / "run3.h5", info_3d());
    rec.append(frame_3d(0), {{}, {0.0}, {0.0}});
    State flat = state_3d(1.0);
    flat.particles.dimension = 2;
    const std::string m = error_of([&] { rec.write_checkpoint(flat); });
    EXPECT_NE(m.find("a state of dimension 2 in a recording of dimension 3"), std::string::npos) << m;
  }
  RunInfo info = info_3d();
  info.dimension = 2;
  Recorder rec(dir / "run2.h5", info);
  const std::string m = error_of([&] { rec.write_checkpoint(state_3d(1.0)); });
  EXPECT_NE(m.find("a state of dimension 3 in a recording of dimension 2"), std::string::npos) << m;
}

TEST(Checkpoint3d, ImpossibleThreeDimensionalLengthIsRefused) {
  const fs::path path = test_dir() / "run.h5";
  {
    Recorder rec(path, info_3d());
    rec.append(frame_3d(0), {{}, {0.0}, {0.0}});
    rec.write_checkpoint(state_3d(1.0));
    rec.finish("ok");
  }
  // lengths_3d[0] (particles/z) of 10^9 in both slots
  {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    ASSERT_GE(f, 0);
    for (const char* name : {"checkpoint/a/lengths_3d", "checkpoint/b/lengths_3d"}) {
      const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
      ASSERT_GE(d, 0);
      std::vector<long long> lengths(kParticleArrays3d);
      ASSERT_GE(H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, lengths.data()), 0);
      lengths[0] = 1000000000;
      ASSERT_GE(H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, lengths.data()), 0);
      H5Dclose(d);
    }
    H5Fclose(f);
  }
  const RunReader run(path);
  const std::string m = error_of([&] { (void)run.checkpoint(); });
  EXPECT_NE(m.find(path.string() + ": checkpoint: the checkpoint's length of particles/z is impossible"),
            std::string::npos)
      << m;
}
