#include "record/recorder.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "record/checkpoint_io.hpp"
#include "record/extendable.hpp"
#include "record/hdf5_handle.hpp"
#include "record/record_format.hpp"
#include "record/xdmf.hpp"

namespace flotsam::record {

using h5::Handle;
using h5::check;
using h5::kDefault;

namespace {

template <class T>
void write_1d(hid_t parent, const std::string& name, hid_t type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  const Handle space = check(H5Screate_simple(1, &n, nullptr), H5Sclose, "cannot make a dataspace");
  const Handle d = check(
      H5Dcreate2(parent, name.c_str(), type, space.get(), kDefault, kDefault, kDefault), H5Dclose,
      "cannot create dataset " + name);
  if (n > 0) check(H5Dwrite(d.get(), type, kDefault, kDefault, kDefault, v.data()), "cannot write " + name);
}

// File access properties for the latest file format (which SWMR needs)
Handle latest_format_access() {
  Handle fapl = check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot make properties");
  check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "cannot ask for the latest file format");
  return fapl;
}

}  // namespace

struct Recorder::Impl {
  std::filesystem::path path;
  std::string where;  // "path: " for messages
  int dimension = 2;
  std::size_t particles = 0;
  std::size_t frames = 0;
  std::size_t bodies = 0, gauges = 0, probes = 0, moorings = 0;
  Handle file;
  std::vector<Handle> fields;  // /frames/<frame_fields(dimension)>: x ... density (2D), position ... density (3D)
  Handle time, step, dt, count;                    // /frames/...
  std::vector<std::vector<Handle>> body_series;  // [bodies][body_columns(dimension)]
  std::vector<Handle> gauge_series, probe_series;
  std::vector<std::array<Handle, 2>> mooring_series;  // [moorings] tension, extension (empty handles: a file from before them)
  std::vector<float> row;  // scratch: one field by id (3 values per particle for a vector)
  std::vector<double> times;  // of the frames written (for run.xdmf)

  Impl(const std::filesystem::path& p, const RunInfo& info)
      : path(p), where(p.string() + ": "), dimension(info.dimension), particles(info.particles()),
        bodies(info.bodies.size()), gauges(info.gauges.size()), probes(info.probes.size()),
        moorings(info.moorings.size()) {}

  void flush() {
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), where + "cannot flush");
  }
};

Recorder::Recorder(const std::filesystem::path& path, const RunInfo& info)
    : impl_(std::make_unique<Impl>(path, info)) {
  Impl& m = *impl_;
  const std::string& w = m.where;
  try {
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0)
      throw RecordError("this HDF5 library has no deflate/shuffle filter");
    if (m.dimension != 2 && m.dimension != 3)
      throw RecordError("a run of dimension " + std::to_string(m.dimension) + " (2 or 3 expected)");

    // SWMR needs the latest file format
    const Handle fapl = latest_format_access();
    {
      h5::QuietErrors quiet;
      m.file = Handle(H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, kDefault, fapl.get()), H5Fclose);
    }
    if (!m.file) throw RecordError("cannot create the file (is the folder writable?)");
    const hid_t f = m.file.get();

    // Root attributes: format, version, case and constants
    h5::write_attr(f, "format", kFormatName);
    h5::write_attr(f, "format_version", static_cast<long long>(kFormatVersion));
    if (m.dimension == 3) h5::write_attr(f, "dimension", 3LL);  // absent: 2 (the files of before 3D)
    h5::write_attr(f, "flotsam_version", info.flotsam_version);
    h5::write_attr(f, "case_name", info.case_name);
    h5::write_attr(f, "status", std::string_view("running"));
    h5::write_attr(f, "spacing", info.spacing);
    h5::write_attr(f, "smoothing_length", info.smoothing_length);
    h5::write_attr(f, "rest_density", info.rest_density);
    h5::write_attr(f, "sound_speed", info.sound_speed);
    h5::write_attr(f, "eos_stiffness", info.eos_stiffness);
    h5::write_attr(f, "eos_gamma", info.eos_gamma);
    h5::write_attr(f, "background_pressure", info.background_pressure);
    // Vectors of `dimension` components (2D: the first two, as before 3D)
    const auto vector_attr = [&](const char* name, const std::array<double, 3>& v) {
      h5::write_attr(f, name, std::vector<double>(v.begin(), v.begin() + m.dimension));
    };
    vector_attr("gravity", info.gravity);
    vector_attr("domain_min", info.domain_min);
    vector_attr("domain_max", info.domain_max);
    vector_attr("view_min", info.view_min);
    vector_attr("view_max", info.view_max);
    h5::write_attr(f, "water_height", info.water_height);
    h5::write_attr(f, "end_time", info.end_time);
    h5::write_attr(f, "output_interval", info.output_interval);
    h5::write_string_dataset(f, "case", info.case_text);
    h5::write_string_dataset(f, "case_resolved", info.resolved_case_text);

    // Particles: id and kind, by id
    {
      const Handle g = h5::group_create(f, "particles");
      std::vector<std::uint32_t> ids(m.particles);
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint32_t>(i);
      write_1d(g.get(), "id", H5T_NATIVE_UINT32, ids);
      write_1d(g.get(), "kind", H5T_NATIVE_UINT8, info.kind);
    }

    // Frames: time (the commit marker), step, dt, count, then the fields
    {
      const Handle g = h5::group_create(f, "frames");
      m.time = create_extendable(g.get(), "time", H5T_NATIVE_DOUBLE, 0, false);
      m.step = create_extendable(g.get(), "step", H5T_NATIVE_INT64, 0, false);
      m.dt = create_extendable(g.get(), "dt", H5T_NATIVE_DOUBLE, 0, false);
      m.count = create_extendable(g.get(), "count", H5T_NATIVE_UINT32, 0, false);
      for (const FrameField& field : frame_fields(m.dimension))
        m.fields.push_back(
            create_extendable(g.get(), std::string(field.name), H5T_NATIVE_FLOAT, m.particles, true, field.components));
    }

    // Time series (groups always there, possibly empty)
    {
      const Handle g = h5::group_create(f, "bodies");
      for (std::size_t index = 0; index < info.bodies.size(); ++index) {
        const std::string& name = info.bodies[index];
        const Handle b = h5::group_create(g.get(), name);
        h5::write_attr(b.get(), "index", static_cast<long long>(index));  // the case's order
        for (const BodyGeometry& geo : info.body_geometry) {
          if (geo.name != name) continue;
          std::vector<double> flat;
          for (const auto& p : geo.outline) flat.insert(flat.end(), {p[0], p[1]});
          h5::write_attr(b.get(), "outline", flat);
          h5::write_attr(b.get(), "paddle", static_cast<long long>(geo.paddle ? 1 : 0));
        }
        auto& cols = m.body_series.emplace_back();
        for (const std::string_view column : body_columns(m.dimension))
          cols.push_back(create_extendable(b.get(), std::string(column), H5T_NATIVE_DOUBLE, 0, false));
      }
    }
    {
      const Handle g = h5::group_create(f, "gauges");
      for (const SeriesSite& s : info.gauges) {
        const Handle b = h5::group_create(g.get(), s.name);
        h5::write_attr(b.get(), "x", s.x);
        if (m.dimension == 3) h5::write_attr(b.get(), "y", s.y);
        m.gauge_series.push_back(create_extendable(b.get(), "elevation", H5T_NATIVE_DOUBLE, 0, false));
      }
    }
    {
      const Handle g = h5::group_create(f, "probes");
      for (const SeriesSite& s : info.probes) {
        const Handle b = h5::group_create(g.get(), s.name);
        h5::write_attr(b.get(), "x", s.x);
        h5::write_attr(b.get(), "y", s.y);
        if (m.dimension == 3) h5::write_attr(b.get(), "z", s.z);
        m.probe_series.push_back(create_extendable(b.get(), "pressure", H5T_NATIVE_DOUBLE, 0, false));
      }
    }

    // Mooring lines: /moorings/<k> with the body, the anchor and the attachment
    {
      const Handle g = h5::group_create(f, "moorings");
      for (std::size_t k = 0; k < info.moorings.size(); ++k) {
        const MooringGeometry& l = info.moorings[k];
        const Handle line = h5::group_create(g.get(), std::to_string(k));
        h5::write_attr(line.get(), "body", l.body);
        const auto components = static_cast<std::ptrdiff_t>(m.dimension);  // 2D: x, y; 3D: x, y, z
        h5::write_attr(line.get(), "anchor", std::vector<double>(l.anchor.begin(), l.anchor.begin() + components));
        h5::write_attr(line.get(), "attachment",
                       std::vector<double>(l.attachment.begin(), l.attachment.begin() + components));
        m.mooring_series.push_back({create_extendable(line.get(), "tension", H5T_NATIVE_DOUBLE, 0, false),
                                    create_extendable(line.get(), "extension", H5T_NATIVE_DOUBLE, 0, false)});
      }
    }

    // Checkpoint slots (written in place from here on)
    // (the paddles among the outlines; 3D bodies have none: make_run_info counts them in info.paddles)
    const auto outlined = static_cast<std::size_t>(std::count_if(
        info.body_geometry.begin(), info.body_geometry.end(), [](const BodyGeometry& g) { return g.paddle; }));
    create_checkpoint_slots(f, m.particles, m.bodies, std::max(info.paddles, outlined), m.dimension, info.ptos);

    // From here on only appends: readers may open the file while it grows
    m.flush();
    check(H5Fstart_swmr_write(f), "cannot start single-writer/multiple-reader mode");
  } catch (const RecordError& e) {
    throw RecordError(w + e.what());
  }
}

Recorder::Recorder(const std::filesystem::path& path, const RunInfo& info, std::size_t frames)
    : impl_(std::make_unique<Impl>(path, info)) {
  Impl& m = *impl_;
  try {
    // Open for writing; a killed writer left the superblock marked "open":
    // clear that mark (what h5clear -s does)
    const Handle fapl = latest_format_access();
    hbool_t clear = 1;
    check(H5Pset(fapl.get(), "clear_status_flags", &clear), "cannot ask to clear the file's open mark");
    {
      h5::QuietErrors quiet;
      m.file = Handle(H5Fopen(path.string().c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
    }
    if (!m.file) throw RecordError("cannot open the file for writing (is another flotsam writing it?)");
    const hid_t f = m.file.get();
    h5::QuietErrors quiet;

    // Every extendable dataset back to `frames` rows
    auto keep = [&](const std::string& name) {
      Handle d = h5::dataset_open(f, name);
      std::vector<hsize_t> dims = h5::extent(d.get());
      if (dims.empty() || dims[0] < frames)
        throw RecordError("/" + name + " has fewer rows than the checkpoint's " + std::to_string(frames) + " frames");
      dims[0] = frames;
      check(H5Dset_extent(d.get(), dims.data()), "cannot shorten /" + name);
      return d;
    };
    // The file's dimension (attribute absent: 2) is the continued run's
    const long long file_dimension = h5::has_attr(f, "dimension") ? h5::read_attr_int(f, "dimension") : 2;
    if (file_dimension != m.dimension)
      throw RecordError("the file records a run of dimension " + std::to_string(file_dimension) +
                        ", the continued run has dimension " + std::to_string(m.dimension));
    m.time = keep("frames/time");
    m.step = keep("frames/step");
    m.dt = keep("frames/dt");
    m.count = keep("frames/count");
    for (const FrameField& field : frame_fields(m.dimension))
      m.fields.push_back(keep("frames/" + std::string(field.name)));
    for (const std::string& name : info.bodies) {
      auto& cols = m.body_series.emplace_back();
      for (const std::string_view column : body_columns(m.dimension))
        cols.push_back(keep("bodies/" + name + "/" + std::string(column)));
    }
    for (const SeriesSite& s : info.gauges) m.gauge_series.push_back(keep("gauges/" + s.name + "/elevation"));
    for (const SeriesSite& s : info.probes) m.probe_series.push_back(keep("probes/" + s.name + "/pressure"));
    for (std::size_t k = 0; k < info.moorings.size(); ++k) {
      // A file from before the lines' series has none: they stay unrecorded
      const std::string line = "moorings/" + std::to_string(k) + "/";
      auto& series = m.mooring_series.emplace_back();
      if (!h5::exists(f, line + "tension")) continue;
      series = {keep(line + "tension"), keep(line + "extension")};
    }
    m.frames = frames;
    m.times.resize(frames);
    h5::read_prefix(f, "frames/time", H5T_NATIVE_DOUBLE, m.times.data(), frames);
    if (!has_checkpoint_slots(f)) throw RecordError("the file has no checkpoint slots");
    h5::write_attr(f, "status", std::string_view("running"));

    m.flush();
    check(H5Fstart_swmr_write(f), "cannot start single-writer/multiple-reader mode");
  } catch (const RecordError& e) {
    throw RecordError(m.where + e.what());
  }
}

Recorder::~Recorder() = default;

void Recorder::write_checkpoint(const State& state) {
  Impl& m = *impl_;
  if (!m.file) throw RecordError(m.where + "the recording is closed");
  try {
    if (state.particles.dimension != m.dimension)
      throw RecordError("a state of dimension " + std::to_string(state.particles.dimension) +
                        " in a recording of dimension " + std::to_string(m.dimension));
    record::write_checkpoint(m.file.get(), state, m.frames, [&m] { m.flush(); });
  } catch (const RecordError& e) {
    throw RecordError(m.where + "checkpoint at frame " + std::to_string(m.frames) + ": " + e.what());
  }
}

void Recorder::append(const Snapshot& frame, const FrameSeries& series) {
  Impl& m = *impl_;
  if (!m.file) throw RecordError(m.where + "the recording is closed");
  if (series.bodies.size() != m.bodies || series.gauge_elevation.size() != m.gauges ||
      series.probe_pressure.size() != m.probes) {
    if (!(series.bodies.empty() && series.gauge_elevation.empty() && series.probe_pressure.empty()))
      throw RecordError(m.where + "time series do not match the recorded bodies, gauges and probes");
  }
  const hsize_t row = m.frames;
  const hsize_t n = m.particles;
  try {
    // Particle fields, scattered by id (removed particles stay NaN); a
    // vector's components interleaved (x, y, z of particle 0, then 1, ...)
    if (frame.dimension != m.dimension)
      throw RecordError("a frame of dimension " + std::to_string(frame.dimension) + " in a recording of dimension " +
                        std::to_string(m.dimension));
    if (frame.id.size() != frame.size())
      throw RecordError("the frame has " + std::to_string(frame.id.size()) + " ids for " +
                        std::to_string(frame.size()) + " particles");
    using Sources = std::array<const std::vector<float>*, 3>;
    const std::array<Sources, kFrameFields2d.size()> sources2d = {
        {{&frame.x}, {&frame.y}, {&frame.vx}, {&frame.vy}, {&frame.pressure}, {&frame.density}}};
    const std::array<Sources, kFrameFields3d.size()> sources3d = {
        {{&frame.x, &frame.y, &frame.z}, {&frame.vx, &frame.vy, &frame.vz}, {&frame.pressure}, {&frame.density}}};
    const std::span<const FrameField> fields = frame_fields(m.dimension);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const Sources& src = m.dimension == 3 ? sources3d[k] : sources2d[k];
      const auto c = static_cast<std::size_t>(fields[k].components);
      for (std::size_t j = 0; j < c; ++j)
        if (src[j]->size() != frame.size())
          throw RecordError("the frame's " + std::string(fields[k].name) + " has " + std::to_string(src[j]->size()) +
                            " values for " + std::to_string(frame.size()) + " particles");
      m.row.assign(m.particles * c, std::numeric_limits<float>::quiet_NaN());
      for (std::size_t i = 0; i < frame.size(); ++i) {
        const std::uint32_t id = frame.id[i];
        if (id >= m.particles) throw RecordError("particle id " + std::to_string(id) + " out of range");
        for (std::size_t j = 0; j < c; ++j) m.row[id * c + j] = (*src[j])[i];
      }
      append_row(m.fields[k].get(), row, n, H5T_NATIVE_FLOAT, m.row.data(), std::string(fields[k].name),
                 fields[k].components);
    }
    // Time series (NaN where not given)
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t b = 0; b < m.bodies; ++b) {
      const auto columns = body_columns(m.dimension);
      const auto members = body_members(m.dimension);
      for (std::size_t k = 0; k < columns.size(); ++k) {
        const double v = b < series.bodies.size() ? series.bodies[b].*members[k] : nan;
        append_row(m.body_series[b][k].get(), row, 0, H5T_NATIVE_DOUBLE, &v, std::string(columns[k]));
      }
    }
    for (std::size_t g = 0; g < m.gauges; ++g) {
      const double v = g < series.gauge_elevation.size() ? series.gauge_elevation[g] : nan;
      append_row(m.gauge_series[g].get(), row, 0, H5T_NATIVE_DOUBLE, &v, "elevation");
    }
    for (std::size_t p = 0; p < m.probes; ++p) {
      const double v = p < series.probe_pressure.size() ? series.probe_pressure[p] : nan;
      append_row(m.probe_series[p].get(), row, 0, H5T_NATIVE_DOUBLE, &v, "pressure");
    }
    // Mooring lines' tension and extension (moorings.csv), NaN where the frame has none
    for (std::size_t l = 0; l < m.moorings; ++l) {
      if (!m.mooring_series[l][0]) continue;
      const bool given = frame.moorings.size() == m.moorings;
      const double tension = given ? frame.moorings[l].tension : nan;
      const double extension = given ? frame.moorings[l].extension : nan;
      append_row(m.mooring_series[l][0].get(), row, 0, H5T_NATIVE_DOUBLE, &tension, "tension");
      append_row(m.mooring_series[l][1].get(), row, 0, H5T_NATIVE_DOUBLE, &extension, "extension");
    }
    const std::int64_t step = frame.step;
    const auto count = static_cast<std::uint32_t>(frame.size());
    append_row(m.step.get(), row, 0, H5T_NATIVE_INT64, &step, "step");
    append_row(m.dt.get(), row, 0, H5T_NATIVE_DOUBLE, &frame.dt, "dt");
    append_row(m.count.get(), row, 0, H5T_NATIVE_UINT32, &count, "count");
    m.flush();
    // The frame's time last: a frame is complete once its time is there
    append_row(m.time.get(), row, 0, H5T_NATIVE_DOUBLE, &frame.time, "time");
    m.flush();
  } catch (const RecordError& e) {
    throw RecordError(m.where + "frame " + std::to_string(row) + ": " + e.what());
  }
  ++m.frames;
  m.times.push_back(frame.time);
}

void Recorder::finish(std::string_view status) {
  Impl& m = *impl_;
  if (!m.file) return;
  // Close the SWMR writer, then reopen once (plainly) to set the status
  for (auto& h : m.fields) h.reset();
  for (auto& cols : m.body_series)
    for (auto& h : cols) h.reset();
  for (auto& h : m.gauge_series) h.reset();
  for (auto& h : m.probe_series) h.reset();
  for (auto& pair : m.mooring_series)
    for (auto& h : pair) h.reset();
  m.time.reset();
  m.step.reset();
  m.dt.reset();
  m.count.reset();
  if (H5Fclose(m.file.release()) < 0) throw RecordError(m.where + "cannot close the file");
  try {
    const Handle fapl = latest_format_access();
    const Handle f = check(H5Fopen(m.path.string().c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose,
                           "cannot reopen the file to mark it finished");
    h5::write_attr(f.get(), "status", status);
    h5::write_attr(f.get(), "frames", static_cast<long long>(m.frames));
  } catch (const RecordError& e) {
    throw RecordError(m.where + e.what());
  }
  std::filesystem::path xdmf = m.path;
  xdmf.replace_extension(".xdmf");
  write_xdmf(xdmf, m.path, m.particles, m.times, m.dimension);
}

std::size_t Recorder::frames_written() const { return impl_->frames; }
const std::filesystem::path& Recorder::path() const { return impl_->path; }

}  // namespace flotsam::record
