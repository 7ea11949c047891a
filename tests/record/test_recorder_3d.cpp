// run.h5 of a 3D run (docs/record-format.md): root attribute dimension = 3,
// /frames/position and /frames/velocity [frames, n, 3]; what the Recorder
// writes the RunReader reads back exactly; a 2D file is laid out as before
// 3D; run.xdmf declares XYZ geometry; damaged 3D files get clear errors.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "record/reader.hpp"
#include "record/recorder.hpp"
#include "record/xdmf.hpp"
#include "record_test_dir.hpp"
#include "run_3d_fixture.hpp"

namespace fs = std::filesystem;
using namespace flotsam;
using namespace flotsam::record;
using record_test::frame_3d;
using record_test::info_3d;
using record_test::test_dir;
using record_test::write_run_3d;

namespace {

void expect_same_3d(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.vz, b.vz);
  EXPECT_EQ(a.pressure, b.pressure);
  EXPECT_EQ(a.density, b.density);
}

std::string error_of(const fs::path& p) {
  try {
    RunReader r(p);
  } catch (const RecordError& e) {
    return e.what();
  }
  return "";
}

// Opened to be changed, in the latest format (as the Recorder writes)
hid_t open_to_change(const fs::path& file) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  return f;
}

// The extent of a dataset of the file
std::vector<hsize_t> extent_of(hid_t f, const char* name) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t space = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(d);
  return dims;
}

// The number of values of a root attribute (0: none)
hssize_t root_attr_values(hid_t f, const char* name) {
  if (H5Aexists(f, name) <= 0) return 0;
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  const hid_t space = H5Aget_space(a);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  H5Aclose(a);
  return n;
}

// Replace /frames/<name> by a float32 dataset of `dims` (NaN-free zeros)
void replace_frame_dataset(const fs::path& file, const char* name, const std::vector<hsize_t>& dims) {
  const hid_t f = open_to_change(file);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, "frames", H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(g, name, H5P_DEFAULT), 0);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(g, name, H5T_NATIVE_FLOAT, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  hsize_t values = 1;
  for (const hsize_t n : dims) values *= n;
  const std::vector<float> zeros(values, 0.0f);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data()), 0);
  H5Dclose(d);
  H5Sclose(space);
  H5Gclose(g);
  H5Fclose(f);
}

// Replace a root attribute by one of doubles (or one int64 when `as_int`)
void replace_root_attr(const fs::path& file, const char* name, const std::vector<double>& values, bool as_int) {
  const hid_t f = open_to_change(file);
  ASSERT_GE(f, 0);
  if (H5Aexists(f, name) > 0) {
    ASSERT_GE(H5Adelete(f, name), 0);
  }
  const hsize_t n = values.size();
  const hid_t space = as_int ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(f, name, as_int ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const long long i = static_cast<long long>(values.at(0));
  ASSERT_GE(as_int ? H5Awrite(a, H5T_NATIVE_LLONG, &i) : H5Awrite(a, H5T_NATIVE_DOUBLE, values.data()), 0);
  H5Aclose(a);
  H5Sclose(space);
  H5Fclose(f);
}

}  // namespace

TEST(Recorder3d, ReadsBackWhatItWrote) {
  const fs::path p = write_run_3d(test_dir(), 4);
  const RunReader r(p);
  EXPECT_EQ(r.status(), "ok");
  ASSERT_EQ(r.frames(), 4u);
  for (int k = 0; k < 4; ++k) expect_same_3d(r.frame(static_cast<std::size_t>(k)), frame_3d(k));
  EXPECT_EQ(r.frame(1).size(), 5u);
  EXPECT_EQ(r.frame(2).size(), 4u);  // id 1 removed
  EXPECT_EQ(r.frame(2).z.size(), 4u);
  EXPECT_EQ(r.frame(3).id, (std::vector<std::uint32_t>{0, 2, 3, 4}));
  // The run information, its 3-component vectors and the 3D sites
  const RunInfo& i = r.info();
  EXPECT_EQ(i.dimension, 3);
  EXPECT_EQ(i.case_name, "unit-3d");
  EXPECT_EQ(i.kind, info_3d().kind);
  EXPECT_EQ(i.gravity, info_3d().gravity);
  EXPECT_EQ(i.domain_min, info_3d().domain_min);
  EXPECT_EQ(i.domain_max, info_3d().domain_max);
  EXPECT_EQ(i.view_min, info_3d().view_min);
  EXPECT_EQ(i.view_max, info_3d().view_max);
  ASSERT_EQ(i.gauges.size(), 1u);
  EXPECT_EQ(i.gauges[0].x, 0.4);
  EXPECT_EQ(i.gauges[0].y, 0.25);
  ASSERT_EQ(i.probes.size(), 1u);
  EXPECT_EQ(i.probes[0].y, 0.125);
  EXPECT_EQ(i.probes[0].z, 0.75);
  EXPECT_DOUBLE_EQ(r.gauge_series(0)[3], 0.03);
  EXPECT_DOUBLE_EQ(r.probe_series(0)[2], 5002.0);
}

TEST(Recorder3d, LayoutIsDimensionPositionAndVelocityOfThreeComponents) {
  const fs::path p = write_run_3d(test_dir(), 3);
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // The root attribute dimension = 3 and vectors of 3 values
  ASSERT_GT(H5Aexists(f, "dimension"), 0);
  const hid_t a = H5Aopen(f, "dimension", H5P_DEFAULT);
  long long dimension = 0;
  ASSERT_GE(H5Aread(a, H5T_NATIVE_LLONG, &dimension), 0);
  H5Aclose(a);
  EXPECT_EQ(dimension, 3);
  for (const char* name : {"gravity", "domain_min", "domain_max", "view_min", "view_max"})
    EXPECT_EQ(root_attr_values(f, name), 3) << name;
  // position, velocity [frames, n, 3]; pressure, density [frames, n]; no x, y, vx, vy
  EXPECT_EQ(extent_of(f, "frames/position"), (std::vector<hsize_t>{3, 5, 3}));
  EXPECT_EQ(extent_of(f, "frames/velocity"), (std::vector<hsize_t>{3, 5, 3}));
  EXPECT_EQ(extent_of(f, "frames/pressure"), (std::vector<hsize_t>{3, 5}));
  EXPECT_EQ(extent_of(f, "frames/density"), (std::vector<hsize_t>{3, 5}));
  for (const char* name : {"frames/x", "frames/y", "frames/vx", "frames/vy"})
    EXPECT_LE(H5Lexists(f, name, H5P_DEFAULT), 0) << name;
  // Chunked one frame per chunk, shuffled and deflated, as the 2D fields
  const hid_t d = H5Dopen2(f, "frames/position", H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(d);
  std::array<hsize_t, 3> chunk{};
  EXPECT_EQ(H5Pget_chunk(dcpl, 3, chunk.data()), 3);
  EXPECT_EQ(chunk, (std::array<hsize_t, 3>{1, 5, 3}));
  ASSERT_EQ(H5Pget_nfilters(dcpl), 2);
  const auto filter = [&](unsigned k) {
    unsigned flags = 0;
    std::size_t nelmts = 0;  // no client data asked for
    return H5Pget_filter2(dcpl, k, &flags, &nelmts, nullptr, 0, nullptr, nullptr);
  };
  EXPECT_EQ(filter(0), H5Z_FILTER_SHUFFLE);
  EXPECT_EQ(filter(1), H5Z_FILTER_DEFLATE);
  H5Pclose(dcpl);
  // Rows by particle id, x y z interleaved; the removed id 1 NaN in frame 2
  std::vector<float> all(3 * 5 * 3);
  ASSERT_GE(H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
  H5Dclose(d);
  const Snapshot s = frame_3d(2);
  EXPECT_EQ(all[2 * 15 + 3 * 4 + 0], s.x[3]);  // id 4 is the 4th present
  EXPECT_EQ(all[2 * 15 + 3 * 4 + 1], s.y[3]);
  EXPECT_EQ(all[2 * 15 + 3 * 4 + 2], s.z[3]);
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isnan(all[2 * 15 + 3 * 1 + c])) << c;
  EXPECT_FALSE(std::isnan(all[1 * 15 + 3 * 1 + 2]));  // id 1 still there in frame 1
  // The probe at (x, y, z), the gauge at (x, y); the 3D checkpoint arrays
  const hid_t probe = H5Gopen2(f, "probes/p1", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(probe, "z"), 0);
  H5Gclose(probe);
  const hid_t gauge = H5Gopen2(f, "gauges/g1", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(gauge, "y"), 0);
  H5Gclose(gauge);
  EXPECT_GT(H5Lexists(f, "checkpoint/a/lengths_3d", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "checkpoint/b/particles/z", H5P_DEFAULT), 0);
  H5Fclose(f);
}

TEST(Recorder3d, TwoDimensionalFilesAreLaidOutAsBefore) {
  // A 2D run: no dimension attribute, vectors of 2 values, x y vx vy, no 3D datasets
  RunInfo info = info_3d();
  info.dimension = 2;
  info.gauges.clear();
  info.probes = {{"p1", 0.5, 0.125, 0.75}};
  const fs::path p = test_dir() / "run.h5";
  {
    Recorder rec(p, info);
    Snapshot s = frame_3d(0);
    s.dimension = 2;
    s.z.clear();
    s.vz.clear();
    rec.append(s);
    rec.finish("ok");
  }
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_LE(H5Aexists(f, "dimension"), 0);
  for (const char* name : {"gravity", "domain_min", "domain_max", "view_min", "view_max"})
    EXPECT_EQ(root_attr_values(f, name), 2) << name;
  for (const char* name : {"frames/x", "frames/y", "frames/vx", "frames/vy"})
    EXPECT_EQ(extent_of(f, name), (std::vector<hsize_t>{1, 5})) << name;
  for (const char* name : {"frames/position", "frames/velocity", "checkpoint/a/lengths_3d", "checkpoint/a/particles/z"})
    EXPECT_LE(H5Lexists(f, name, H5P_DEFAULT), 0) << name;
  const hid_t probe = H5Gopen2(f, "probes/p1", H5P_DEFAULT);
  EXPECT_LE(H5Aexists(probe, "z"), 0);
  H5Gclose(probe);
  H5Fclose(f);
  // ... and it reads back as 2D, the third components 0
  const RunReader r(p);
  EXPECT_EQ(r.info().dimension, 2);
  EXPECT_EQ(r.info().domain_min, (std::array<double, 3>{-0.1, -0.2, 0.0}));
  EXPECT_EQ(r.info().probes.at(0).z, 0.0);
  EXPECT_EQ(r.frame(0).dimension, 2);
  EXPECT_TRUE(r.frame(0).z.empty());
  EXPECT_TRUE(r.frame(0).vz.empty());
}

TEST(Recorder3d, XdmfDeclaresXyzGeometryAndAVelocityVector) {
  const fs::path p = write_run_3d(test_dir(), 3);
  std::ifstream in(fs::path(p).replace_extension(".xdmf"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<Geometry GeometryType=\"XYZ\">"), std::string::npos) << text;
  EXPECT_EQ(text.find("X_Y"), std::string::npos);
  // Frame 2's positions: start (2, 0, 0), stride 1, count (1, 5, 3) of [3, 5, 3]
  EXPECT_NE(text.find("<DataItem Dimensions=\"3 3\" Format=\"XML\">2 0 0 1 1 1 1 5 3</DataItem>"), std::string::npos);
  EXPECT_NE(text.find("<DataItem Dimensions=\"3 5 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">"
                      "run.h5:/frames/position</DataItem>"),
            std::string::npos);
  EXPECT_NE(text.find("<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(text.find("run.h5:/frames/velocity"), std::string::npos);
  EXPECT_NE(text.find("<Attribute Name=\"pressure\" AttributeType=\"Scalar\" Center=\"Node\">"), std::string::npos);
  EXPECT_EQ(text.find("/frames/vx"), std::string::npos);
  // The 2D text is the one of before 3D
  EXPECT_EQ(xdmf_text("run.h5", 5, {0.0, 0.1}), xdmf_text("run.h5", 5, {0.0, 0.1}, 2));
  EXPECT_NE(xdmf_text("run.h5", 5, {0.0, 0.1}).find("<Geometry GeometryType=\"X_Y\">"), std::string::npos);
}

TEST(Recorder3d, ContinuedRecordingKeepsTheFramesBeforeIt) {
  const fs::path p = test_dir() / "run.h5";
  {
    Recorder rec(p, info_3d());
    for (int k = 0; k < 4; ++k) rec.append(frame_3d(k), {{}, {0.0}, {0.0}});
  }  // "killed" after frame 3
  {
    Recorder rec(p, info_3d(), 2);
    EXPECT_EQ(rec.frames_written(), 2u);
    rec.append(frame_3d(5), {{}, {0.5}, {5.0}});
    rec.finish("ok");
  }
  {
    const RunReader r(p);
    ASSERT_EQ(r.frames(), 3u);
    expect_same_3d(r.frame(1), frame_3d(1));
    expect_same_3d(r.frame(2), frame_3d(5));
    EXPECT_EQ(r.gauge_series(0)[2], 0.5);
  }
  // A 2D continuation of a 3D file is refused (the file closed: HDF5 opens it once)
  RunInfo flat = info_3d();
  flat.dimension = 2;
  try {
    Recorder rec(p, flat, 2);
    ADD_FAILURE() << "a 2D run continued a 3D file";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("the file records a run of dimension 3, the continued run has dimension 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(Recorder3d, FramesOfTheWrongDimensionOrShapeAreRefused) {
  Recorder rec(test_dir() / "run.h5", info_3d());
  Snapshot flat = frame_3d(0);
  flat.dimension = 2;
  try {
    rec.append(flat);
    ADD_FAILURE() << "a 2D frame was recorded in a 3D run";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("a frame of dimension 2 in a recording of dimension 3"), std::string::npos)
        << e.what();
  }
  Snapshot short_z = frame_3d(0);
  short_z.z.pop_back();
  try {
    rec.append(short_z);
    ADD_FAILURE() << "a frame without every z was recorded";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("the frame's position has 4 values for 5 particles"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(rec.frames_written(), 0u);
}

TEST(Recorder3d, DamagedThreeDimensionalFilesAreRefusedClearly) {
  const fs::path dir = test_dir();
  const fs::path good = write_run_3d(dir, 3);
  ASSERT_EQ(error_of(good), "");
  const auto copy = [&](const char* name) {
    fs::copy_file(good, dir / name);
    return dir / name;
  };
  // Positions of 2 components
  const fs::path two = copy("two-components.h5");
  replace_frame_dataset(two, "position", {3, 5, 2});
  std::string m = error_of(two);
  EXPECT_NE(m.find(two.string() + ": "), std::string::npos) << m;
  EXPECT_NE(m.find("/frames/position is [3, 5, 2], not [frames, 5, 3] (a 3D run's position has 3 components "
                   "per particle)"),
            std::string::npos)
      << m;
  // Velocities as the 2D fields are, [frames, n]
  const fs::path flat = copy("flat-velocity.h5");
  replace_frame_dataset(flat, "velocity", {3, 5});
  m = error_of(flat);
  EXPECT_NE(m.find("/frames/velocity is [3, 5], not [frames, 5, 3]"), std::string::npos) << m;
  // Positions for another number of particles
  const fs::path other = copy("other-count.h5");
  replace_frame_dataset(other, "position", {3, 6, 3});
  m = error_of(other);
  EXPECT_NE(m.find("/frames/position is [3, 6, 3], not [frames, 5, 3]"), std::string::npos) << m;
  // No positions at all
  const fs::path none = copy("no-position.h5");
  {
    const hid_t f = open_to_change(none);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "frames/position", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  m = error_of(none);
  EXPECT_NE(m.find("a 3D run (dimension = 3) has no /frames/position"), std::string::npos) << m;
  // A dimension that is neither 2 nor 3
  const fs::path four = copy("dimension-4.h5");
  replace_root_attr(four, "dimension", {4.0}, true);
  m = error_of(four);
  EXPECT_NE(m.find("the run's dimension is 4 (2 or 3 expected)"), std::string::npos) << m;
  // A 3D run whose gravity has 2 components
  const fs::path gravity = copy("gravity-2.h5");
  replace_root_attr(gravity, "gravity", {0.0, -9.81}, false);
  m = error_of(gravity);
  EXPECT_NE(m.find("attribute 'gravity' should hold 3 values (a 3D run), it holds 2"), std::string::npos) << m;
}

TEST(Recorder3d, ParticleCountLargerThanTheFileIsRefusedBeforeItIsRead) {
  // /particles/kind of 10^12 entries (never written: HDF5 allocates no space
  // for them): the reader used to size its buffer from it
  const fs::path p = write_run_3d(test_dir(), 2);
  {
    const hid_t f = open_to_change(p);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "particles/kind", H5P_DEFAULT), 0);
    const hsize_t n = 1000000000000ULL;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "particles/kind", H5T_NATIVE_UINT8, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(d, 0);
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
  }
  const std::string m = error_of(p);
  EXPECT_NE(m.find("/particles/kind says it has 1000000000000 particles, more than the file holds (damaged file)"),
            std::string::npos)
      << m;
}
