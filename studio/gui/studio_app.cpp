#include "studio_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <numbers>
#include <sstream>
#include <variant>

#include "imgui.h"
#include "plots.hpp"
#include "record/reader.hpp"
#include "scene/case_file.hpp"
#include "scene/parameters.hpp"

namespace flotsam::studio {

namespace fs = std::filesystem;

namespace {

constexpr float kLeftWidth = 370.0f;
constexpr float kPlotHeight = 230.0f;

constexpr ImU32 kOutline = IM_COL32(255, 255, 255, 200);
constexpr ImU32 kSelected = IM_COL32(255, 210, 60, 255);
constexpr ImU32 kGauge = IM_COL32(120, 200, 255, 200);
constexpr ImU32 kMooring = IM_COL32(255, 150, 80, 230);
constexpr ImU32 kVector = IM_COL32(255, 255, 255, 150);

ImVec2 iv(const Vec2& p) { return ImVec2(static_cast<float>(p[0]), static_cast<float>(p[1])); }

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Field value of particle i (as the renderer computes it)
double field_value(const Snapshot& s, std::size_t i, render::Field f) {
  switch (f) {
    case render::Field::velocity: return std::hypot(s.vx[i], s.vy[i]);
    case render::Field::pressure: return s.pressure[i];
    case render::Field::density: return s.density[i];
  }
  return 0.0;
}

// One inspector row for a bound parameter of a scene of `dimension` (2 or 3);
// true when an edit is complete. `bad` is set when the value is out of the
// parameter's range.
bool param_widget(const BoundParam& p, int dimension, bool& bad) {
  const ParamMeta& m = *p.meta;
  const std::string label(key_leaf(m.key));
  ImGui::PushID(m.key.data(), m.key.data() + m.key.size());
  bool done = false;
  bad = false;
  ImGui::SetNextItemWidth(170.0f);
  std::visit(
      [&](auto&& ref) {
        using R = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<R, double*>) {
          ImGui::InputDouble(label.c_str(), ref, 0.0, 0.0, "%.6g");
          done = ImGui::IsItemDeactivatedAfterEdit();
          bad = !m.range.contains(*ref);
        } else if constexpr (std::is_same_v<R, std::optional<double>*>) {
          bool set = ref->has_value();
          if (ImGui::Checkbox("##set", &set)) {
            if (set) *ref = 0.0;
            else ref->reset();
            done = true;
          }
          ImGui::SameLine();
          ImGui::SetNextItemWidth(140.0f);
          if (ref->has_value()) {
            ImGui::InputDouble(label.c_str(), &**ref, 0.0, 0.0, "%.6g");
            done = done || ImGui::IsItemDeactivatedAfterEdit();
            bad = !m.range.contains(**ref);
          } else {
            ImGui::TextDisabled("%s (not set)", label.c_str());
          }
        } else if constexpr (std::is_same_v<R, int*>) {
          ImGui::InputInt(label.c_str(), ref);
          done = ImGui::IsItemDeactivatedAfterEdit();
          bad = !m.range.contains(*ref);
        } else if constexpr (std::is_same_v<R, bool*>) {
          done = ImGui::Checkbox(label.c_str(), ref);
        } else if constexpr (std::is_same_v<R, std::string*>) {
          char buf[256];
          std::snprintf(buf, sizeof buf, "%s", ref->c_str());
          if (ImGui::InputText(label.c_str(), buf, sizeof buf)) *ref = buf;
          done = ImGui::IsItemDeactivatedAfterEdit();
        } else if constexpr (std::is_same_v<R, EnumRef>) {
          int v = ref.value();
          const auto& ch = m.choices;
          const std::string cur = v >= 0 && static_cast<std::size_t>(v) < ch.size() ? std::string(ch[v]) : "?";
          if (ImGui::BeginCombo(label.c_str(), cur.c_str())) {
            for (std::size_t k = 0; k < ch.size(); ++k) {
              if (!choice_in_dimension(m, k, dimension)) continue;  // e.g. a sphere in 2D
              const std::string name(ch[k]);
              if (ImGui::Selectable(name.c_str(), static_cast<int>(k) == v)) {
                ref.assign(static_cast<int>(k));
                done = true;
              }
            }
            ImGui::EndCombo();
          }
        } else if constexpr (std::is_same_v<R, Vec2d*>) {
          ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, ref->data(), 2, nullptr, nullptr, "%.4g");
          done = ImGui::IsItemDeactivatedAfterEdit();
          bad = !m.range.contains((*ref)[0]) || !m.range.contains((*ref)[1]);
        } else if constexpr (std::is_same_v<R, std::optional<Vec2d>*>) {
          bool set = ref->has_value();
          if (ImGui::Checkbox("##set", &set)) {
            if (set) *ref = Vec2d{0.0, 0.0};
            else ref->reset();
            done = true;
          }
          ImGui::SameLine();
          ImGui::SetNextItemWidth(140.0f);
          if (ref->has_value()) {
            ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, (*ref)->data(), 2, nullptr, nullptr, "%.4g");
            done = done || ImGui::IsItemDeactivatedAfterEdit();
          } else {
            ImGui::TextDisabled("%s (not set)", label.c_str());
          }
        } else if constexpr (std::is_same_v<R, Vec3d*>) {
          // A spatial vector: as many components as the scene has dimensions
          ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, ref->data(), dimension, nullptr, nullptr, "%.4g");
          done = ImGui::IsItemDeactivatedAfterEdit();
          for (std::size_t d = 0; d < static_cast<std::size_t>(dimension); ++d) bad = bad || !m.range.contains((*ref)[d]);
        } else if constexpr (std::is_same_v<R, std::optional<Vec3d>*>) {
          bool set = ref->has_value();
          if (ImGui::Checkbox("##set", &set)) {
            if (set) *ref = Vec3d{0.0, 0.0, 0.0};
            else ref->reset();
            done = true;
          }
          ImGui::SameLine();
          ImGui::SetNextItemWidth(140.0f);
          if (ref->has_value()) {
            ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, (*ref)->data(), dimension, nullptr, nullptr, "%.4g");
            done = done || ImGui::IsItemDeactivatedAfterEdit();
          } else {
            ImGui::TextDisabled("%s (not set)", label.c_str());
          }
        } else if constexpr (std::is_same_v<R, std::span<bool>>) {
          ImGui::TextUnformatted(label.c_str());
          for (std::size_t k = 0; k < ref.size() && k < m.choices.size(); ++k) {
            if (!choice_in_dimension(m, k, dimension)) continue;  // e.g. periodic "z" in 2D
            ImGui::SameLine();
            const std::string name(m.choices[k]);
            done = ImGui::Checkbox(name.c_str(), &ref[k]) || done;
          }
        } else {
          ImGui::Text("%s: %zu points", label.c_str(), ref->size());
        }
      },
      p.ref);
  if (ImGui::IsItemHovered() && !m.description.empty()) {
    const std::string tip = std::string(m.description) + (m.unit.empty() ? "" : " (" + std::string(m.unit) + ")");
    ImGui::SetTooltip("%s", tip.c_str());
  }
  if (bad) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "out of range");
  }
  ImGui::PopID();
  return done;
}

// The rows of one table (keys under `path`, e.g. "tank", "body.float") that
// belong to a scene of `dimension`, the loader's message `error` under the
// row it names; returns the key of a completed edit ("" if none)
template <class T>
std::string param_table(T& object, std::span<const Param<T>> params, int dimension, bool& bad_any,
                        const std::string& path, const std::string& error) {
  std::string edited;
  const std::vector<BoundParam> bound = bind(object, params, dimension);
  for (const BoundParam& p : bound) {
    if (!param_applies(bound, p)) continue;
    if (path == "case" && p.meta->key == "dimension") {
      // The case file says it; every vector would change length with it
      ImGui::TextDisabled("dimension: %dD", dimension);
      continue;
    }
    bool bad = false;
    if (param_widget(p, dimension, bad)) edited = std::string(p.meta->key);
    bad_any = bad_any || bad;
    if (const std::string about = message_about(error, path + "." + std::string(p.meta->key)); !about.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
      ImGui::TextWrapped("^ %s", about.c_str());
      ImGui::PopStyleColor();
    }
  }
  return edited;
}

// The value of a number parameter as TOML text (for live steering)
std::string value_text(const Scene& s, const std::string& key) {
  if (key == "fluid.cfl") return number_text(s.fluid.cfl);
  if (key == "fluid.viscosity.alpha") return number_text(s.fluid.viscosity.alpha);
  if (key == "fluid.viscosity.nu") return number_text(s.fluid.viscosity.nu);
  if (key == "case.output_interval") return number_text(s.case_settings.output_interval);
  if (key == "case.end_time") return number_text(s.case_settings.end_time);
  if (const auto i = session::steered_paddle(key); i && *i < s.paddles.size())
    return number_text(key.ends_with(".period") ? s.paddles[*i].period : s.paddles[*i].wave_height);
  return "";
}

}  // namespace

std::string message_about(const std::string& message, const std::string& key) {
  // The loader says "FILE:LINE:COLUMN: key 'KEY': WHAT"
  const std::string quoted = "key '" + key + "': ";
  const std::size_t at = message.find(quoted);
  if (key.empty() || at == std::string::npos) return {};
  return message.substr(at + quoted.size());
}

// ---- Replay ------------------------------------------------------------------

struct StudioApp::Replay {
  fs::path path;
  std::unique_ptr<record::RunReader> reader;
  std::size_t frame = 0;
  std::size_t loaded = static_cast<std::size_t>(-1);
  Snapshot snapshot;
  bool playing = false;
  double speed = 1.0;
  double clock = 0.0;  // simulated time reached by playing
  std::vector<std::string> names;                       // bodies with series
  std::vector<std::vector<double>> series_times;        // [body][sample]
  std::vector<std::vector<record::BodySample>> series;  // [body][sample]
  // A series per named site (gauges, probes): from run.h5, else the CSV beside it
  struct Sites {
    std::vector<std::string> names;
    std::vector<double> times;                // [sample] s
    std::vector<std::vector<double>> series;  // [site][sample]
  };
  Sites gauges, probes;  // elevation m; pressure Pa

  // run.h5's series of `sites` (read by `series_of`), else the rows
  // "time,NAME,...,VALUE" of the CSV `csv_name` beside it
  template <class SeriesOf>
  Sites load_sites(const std::vector<record::SeriesSite>& sites, SeriesOf series_of, const char* csv_name) const {
    Sites out;
    for (std::size_t k = 0; k < sites.size(); ++k) {
      out.names.push_back(sites[k].name);
      out.series.push_back(series_of(k));
    }
    if (!out.names.empty()) {
      out.times = reader->times();
      return out;
    }
    std::ifstream csv(path.parent_path() / csv_name);
    std::string line;
    if (!std::getline(csv, line)) return out;  // header
    while (std::getline(csv, line)) {
      const std::size_t a = line.find(','), b = a == std::string::npos ? a : line.find(',', a + 1);
      if (b == std::string::npos) continue;
      const std::string name = line.substr(a + 1, b - a - 1);
      const std::size_t k = std::find(out.names.begin(), out.names.end(), name) - out.names.begin();
      if (k == out.names.size()) {
        out.names.push_back(name);
        out.series.emplace_back();
      }
      if (k == 0) out.times.push_back(std::strtod(line.c_str(), nullptr));
      out.series[k].push_back(std::strtod(line.c_str() + line.rfind(',') + 1, nullptr));  // "nan" reads as NaN
    }
    return out;
  }

  void load_sites() {
    const auto& info = reader->info();
    gauges = load_sites(info.gauges, [&](std::size_t g) { return reader->gauge_series(g); }, "gauges.csv");
    probes = load_sites(info.probes, [&](std::size_t p) { return reader->probe_series(p); }, "probes.csv");
  }

  // Body series from run.h5, else from bodies.csv beside it (flotsam run
  // writes both; run.h5 has no body series yet)
  void load_series() {
    const auto& info = reader->info();
    for (std::size_t b = 0; b < info.bodies.size(); ++b) {
      names.push_back(info.bodies[b]);
      series.push_back(reader->body_series(b));
      std::vector<double> t = reader->times();
      t.resize(std::min(t.size(), series.back().size()));
      series_times.push_back(std::move(t));
    }
    if (!names.empty()) return;
    std::ifstream csv(path.parent_path() / "bodies.csv");
    std::string line;
    if (!std::getline(csv, line)) return;  // header
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string time, name;
      if (!std::getline(row, time, ',') || !std::getline(row, name, ',')) continue;
      double v[11] = {};
      char comma = 0;
      for (int k = 0; k < 11; ++k) {
        row >> v[k];
        if (k < 10) row >> comma;
      }
      if (!row && !row.eof()) continue;
      std::size_t b = std::find(names.begin(), names.end(), name) - names.begin();
      if (b == names.size()) {
        names.push_back(name);
        series.emplace_back();
        series_times.emplace_back();
      }
      series[b].push_back({name, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]});
      series_times[b].push_back(std::stod(time));
    }
  }

  void load() {
    if (loaded == frame) return;
    snapshot = reader->frame(frame);
    loaded = frame;
  }
};

// ---- The app -------------------------------------------------------------------

StudioApp::StudioApp(ViewportBackend& backend) : backend_(backend) {}
StudioApp::~StudioApp() = default;

bool StudioApp::open(const fs::path& path, std::string& error) {
  try {
    if (path.extension() == ".h5") {
      auto r = std::make_unique<Replay>();
      r->path = path;
      r->reader = std::make_unique<record::RunReader>(path);
      if (r->reader->frames() == 0) {
        error = path.string() + ": the run has no complete frame";
        return false;
      }
      r->load_series();
      r->load_sites();
      r->load();
      session_.reset();
      frame_.reset();
      replay_ = std::move(r);
      mode_ = Mode::replay;
      const auto& info = replay_->reader->info();
      view_.fit({info.view_min[0], info.view_min[1]}, {info.view_max[0], info.view_max[1]});
      fit_pending_ = false;
    } else {
      session::SceneEditor e = session::SceneEditor::load(path);
      replay_.reset();
      editor_ = std::move(e);
      session_ = std::make_unique<session::Session>(editor_.scene());
      sent_revision_ = editor_.revision();
      history_ = {};
      frame_ = session_->latest();
      mode_ = Mode::live;
      fit_pending_ = true;
      fit_after_ = 0;
    }
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  open_path_ = path.string();
  if (mode_ == Mode::live) {
    recording_.reset();
    std::snprintf(record_dir_, sizeof record_dir_, "out/%s", editor_.scene().case_settings.name.c_str());
  }
  toast("opened " + path.string());
  return true;
}

void StudioApp::start() {
  if (session_) session_->start();
}

bool StudioApp::set_recording(bool on, const fs::path& dir) {
  if (!session_ || mode_ != Mode::live) return false;
  if (session_->status().generation == 0) session_->sync().wait();  // the first compile (e.g. --record at start-up)
  const session::RunState st = session_->status().state;
  if (on && (st == session::RunState::empty || st == session::RunState::finished || st == session::RunState::diverged))
    return false;  // nothing to record: reset first (or fix the scene)
  if (!on) {
    session_->record(nullptr);
    return true;
  }
  const fs::path where = dir.empty() ? fs::path(record_dir_) : dir;
  recording_ = std::make_shared<RunRecording>(RunRecording::free_dir(where));
  session_->record(recording_);
  return true;
}

bool StudioApp::recording() const {
  return recording_ && recording_->state() != RunRecording::State::ended;
}

std::optional<fs::path> StudioApp::export_view(std::string& error) {
  if (mode_ != Mode::replay || !replay_) {
    error = "export works on a replay (open a run.h5)";
    return std::nullopt;
  }
  char name[64];
  std::snprintf(name, sizeof name, "view_%05zu_%s.png", replay_->frame, render::field_name(field_));
  const fs::path out = replay_->path.parent_path() / name;
  if (!backend_.export_png(replay_->snapshot, current_style(1280, 720), out, error)) return std::nullopt;
  return out;
}

bool StudioApp::select_body(const std::string& name) {
  const Scene& s = editor_.scene();
  if (mode_ == Mode::live) {
    // An object by its case path: "tank", "paddle[0]", "water[1]", ...
    if (name == "tank") {
      editor_.select(session::Selection{session::ObjectKind::tank, 0});
      return true;
    }
    static constexpr std::pair<const char*, session::ObjectKind> kPaths[] = {
        {"paddle[", session::ObjectKind::paddle}, {"mooring[", session::ObjectKind::mooring},
        {"damping_zone[", session::ObjectKind::damping_zone}, {"water[", session::ObjectKind::water}};
    for (const auto& [prefix, kind] : kPaths) {
      if (!name.starts_with(prefix) || !name.ends_with("]")) continue;
      const std::size_t i = std::strtoul(name.c_str() + std::strlen(prefix), nullptr, 10);
      editor_.select(session::Selection{kind, i});
      if (!editor_.selection()) return false;
      if (kind == session::ObjectKind::paddle) {
        plot_body_ = static_cast<int>(s.bodies.size() + i);
        plot_sites_ = 0;
      }
      return true;
    }
  }
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (s.bodies[i].name == name) {
      editor_.select(session::Selection{session::ObjectKind::body, i});
      plot_body_ = static_cast<int>(i);
      plot_sites_ = 0;
      return true;
    }
  for (std::size_t i = 0; i < s.gauges.size(); ++i)
    if (s.gauges[i].name == name) {
      editor_.select(session::Selection{session::ObjectKind::gauge, i});
      plot_sites_ = 1;
      return true;
    }
  for (std::size_t i = 0; i < s.probes.size(); ++i)
    if (s.probes[i].name == name) {
      editor_.select(session::Selection{session::ObjectKind::probe, i});
      plot_sites_ = 2;
      return true;
    }
  // A replay's bodies and gauges (plots only)
  if (replay_) {
    for (std::size_t i = 0; i < replay_->names.size(); ++i)
      if (replay_->names[i] == name) {
        plot_body_ = static_cast<int>(i);
        plot_sites_ = 0;
        return true;
      }
    for (const std::string& g : replay_->gauges.names)
      if (g == name) {
        plot_sites_ = 1;
        return true;
      }
    for (const std::string& p : replay_->probes.names)
      if (p == name) {
        plot_sites_ = 2;
        return true;
      }
  }
  return false;
}

bool StudioApp::steer(const std::string& key, const std::string& value) {
  if (mode_ != Mode::live || !session_ || !session::is_live_parameter(key)) return false;
  session_->set_parameter(key, value);
  // The editor keeps the steered value (saving, a later restart), without a restart of its own
  const double v = std::strtod(value.c_str(), nullptr);
  Scene& s = editor_.edit();
  if (key == "fluid.cfl") s.fluid.cfl = v;
  else if (key == "fluid.viscosity.alpha") s.fluid.viscosity.alpha = v;
  else if (key == "fluid.viscosity.nu") s.fluid.viscosity.nu = v;
  else if (key == "case.output_interval") s.case_settings.output_interval = v;
  else if (key == "case.end_time") s.case_settings.end_time = v;
  else if (const auto i = session::steered_paddle(key); i && *i < s.paddles.size()) {
    if (key.ends_with(".period")) s.paddles[*i].period = v;
    else s.paddles[*i].wave_height = v;
  }
  sent_revision_ = editor_.revision();
  return true;
}

void StudioApp::seek_replay(double time) {
  if (!replay_) return;
  const auto& t = replay_->reader->times();
  std::size_t best = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::abs(t[k] - time) < std::abs(t[best] - time)) best = k;
  replay_->frame = best;
  replay_->clock = t[best];
  replay_->load();
}

std::optional<Vec2d> StudioApp::world_at(float x, float y) const {
  if (!vp_style_) return std::nullopt;
  return View::to_world(render::frame_layout(*vp_style_), *vp_style_,
                        {static_cast<double>(x) - vp_x_, static_cast<double>(y) - vp_y_});
}

std::optional<std::array<float, 2>> StudioApp::pixel_of(const Vec2d& world) const {
  if (!vp_style_) return std::nullopt;
  const Vec2 p = View::to_pixel(render::frame_layout(*vp_style_), *vp_style_, world);
  return std::array<float, 2>{static_cast<float>(p[0] + vp_x_), static_cast<float>(p[1] + vp_y_)};
}

bool StudioApp::has_particles() const {
  const Snapshot* s = current_snapshot();
  return s && s->size() > 0;
}

const Snapshot* StudioApp::current_snapshot() const {
  if (mode_ == Mode::replay && replay_) return &replay_->snapshot;
  if (mode_ == Mode::live && frame_) return &frame_->snapshot;
  return nullptr;
}

const session::Status* StudioApp::shown_status() const {
  return mode_ == Mode::live && frame_ ? &frame_->status : nullptr;
}

std::string StudioApp::status_line() const {
  char buf[256];
  if (mode_ == Mode::replay && replay_) {
    std::snprintf(buf, sizeof buf, "replay  frame %zu / %zu  t = %.3f s", replay_->frame + 1,
                  replay_->reader->frames(), replay_->snapshot.time);
    return buf;
  }
  if (mode_ == Mode::live && frame_) {
    const session::Status& s = frame_->status;
    std::snprintf(buf, sizeof buf, "%s  t = %.4f / %.3g s  steps %lld  dt %.2e s  %.3g particle-steps/s",
                  session::run_state_name(s.state), s.time, s.end_time, static_cast<long long>(s.steps), s.dt,
                  s.particle_steps_per_s);
    return buf;
  }
  return "no case open (File > Open, Ctrl+O)";
}

void StudioApp::toast(std::string text) {
  toast_ = std::move(text);
  toast_until_ = ImGui::GetCurrentContext() ? ImGui::GetTime() + 6.0 : 1e30;
}

void StudioApp::send_scene() {
  if (!session_) return;
  const std::string problems = editor_.problems();
  sent_revision_ = editor_.revision();
  if (!problems.empty()) {
    inspector_error_ = problems;
    return;
  }
  inspector_error_.clear();
  // A resized tank: fit the view to the new run once it has compiled
  if (session_->scene().tank.size != editor_.scene().tank.size) {
    fit_pending_ = true;
    fit_after_ = frame_ ? frame_->status.generation : 0;
  }
  session_->replace_scene(editor_.scene());
}

std::string StudioApp::tank_facts() const {
  const Scene& s = editor_.scene();
  const auto n = editor_.estimate_particles();
  char buf[256];
  std::snprintf(buf, sizeof buf, "tank %.4g x %.4g m; still water %.4g m (%.4g m as sampled: whole rows); about %zu particles (%zu fluid)",
                s.tank.size[0], s.tank.size[1], s.tank.water_depth, editor_.sampled_water_depth(), n.total(), n.fluid);
  return buf;
}

void StudioApp::save(const fs::path& path) {
  try {
    editor_.save(path);
    toast("saved " + path.string());
  } catch (const std::exception& e) {
    toast(std::string("cannot save: ") + e.what());
  }
}

render::FrameStyle StudioApp::current_style(int width, int height) const {
  render::FrameStyle s;
  s.width = std::max(16, width);
  s.height = std::max(16, height);
  s.field = field_;
  render::RunScales scales;
  if (mode_ == Mode::replay && replay_) {
    const auto& info = replay_->reader->info();
    scales = {info.rest_density, info.sound_speed, info.eos_stiffness, info.eos_gamma,
              std::hypot(info.gravity[0], info.gravity[1]), info.water_height};
    s.spacing = info.spacing;
    s.title = info.case_name + " (replay)";
  } else if (frame_ && frame_->constants) {
    const session::RunConstants& c = *frame_->constants;
    scales = {c.rest_density, c.sound_speed, c.eos_stiffness, c.eos_gamma, c.gravity, c.water_height};
    s.spacing = c.spacing;
    s.title = c.case_name;
  }
  s.ranges = render::default_ranges(scales);
  auto& range = field_ == render::Field::velocity   ? s.ranges.velocity
                : field_ == render::Field::pressure ? s.ranges.pressure
                                                    : s.ranges.density;
  if (range_mode_ == 1) {
    if (const Snapshot* snap = current_snapshot()) {
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t i = 0; i < snap->size(); ++i)
        if (snap->kind[i] == 0) {
          const double v = field_value(*snap, i, field_);
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        }
      if (std::isfinite(lo) && hi > lo) range = {lo, hi};
    }
  } else if (range_mode_ == 2 && fixed_range_[1] > fixed_range_[0]) {
    range = {fixed_range_[0], fixed_range_[1]};
  }
  s.world_min = view_.world_min();
  s.world_max = view_.world_max();
  return s;
}

// ---- One frame -------------------------------------------------------------------

void StudioApp::frame() {
  if (session_) {
    frame_ = session_->latest();
    session_->read_history(history_);
    if (fit_pending_ && frame_->constants && frame_->snapshot.size() > 0 && frame_->status.generation > fit_after_) {
      view_.fit(frame_->constants->view_min, frame_->constants->view_max);
      fit_pending_ = false;
    }
  }
  if (replay_ && replay_->playing) {
    const auto& t = replay_->reader->times();
    replay_->clock += ImGui::GetIO().DeltaTime * replay_->speed;
    while (replay_->frame + 1 < t.size() && t[replay_->frame + 1] <= replay_->clock) ++replay_->frame;
    if (replay_->frame + 1 >= t.size()) replay_->playing = false;
    replay_->load();
  }
  shortcuts();
  menu_bar();
  controls_panel();
  plots_panel();
  viewport_window();
  file_popups();
}

void StudioApp::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (browser_.is_open()) return;
  if (io.KeyCtrl && ImGui::IsKeyPressed('O', false)) open_popup_ = "open";
  if (io.KeyCtrl && ImGui::IsKeyPressed('S', false) && mode_ == Mode::live) {
    if (!editor_.scene().source_path.empty()) save(editor_.scene().source_path);
    else open_popup_ = "save";
  }
  if (io.KeyCtrl) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) {
    if (mode_ == Mode::live && session_) {
      if (frame_ && frame_->status.state == session::RunState::running) session_->pause();
      else session_->start();
    } else if (replay_) {
      replay_->playing = !replay_->playing;
      if (replay_->playing && replay_->frame + 1 >= replay_->reader->frames()) {
        replay_->frame = 0;
        replay_->clock = replay_->reader->times().front();
      }
    }
  }
  if (ImGui::IsKeyPressed('S')) {
    if (session_) session_->step(1);
    else if (replay_ && replay_->frame + 1 < replay_->reader->frames()) {
      ++replay_->frame;
      replay_->clock = replay_->reader->times()[replay_->frame];
    }
  }
  if (ImGui::IsKeyPressed('R', false)) {
    if (session_) session_->reset();
    else if (replay_) seek_replay(0.0);
  }
  if (mode_ == Mode::live) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false) && editor_.delete_selected()) send_scene();
    if (ImGui::IsKeyPressed('Q') && editor_.rotate_selected(5.0)) send_scene();
    if (ImGui::IsKeyPressed('E') && editor_.rotate_selected(-5.0)) send_scene();
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    tool_ = Tool::select;
    editor_.select(std::nullopt);
  }
  if (ImGui::IsKeyPressed('F', false)) view_.reset();
}

void StudioApp::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open case or run...", "Ctrl+O")) open_popup_ = "open";
    if (ImGui::MenuItem("Save case", "Ctrl+S", false, mode_ == Mode::live && !editor_.scene().source_path.empty()))
      save(editor_.scene().source_path);
    if (ImGui::MenuItem("Save case as...", nullptr, false, mode_ == Mode::live)) open_popup_ = "save";
    if (ImGui::MenuItem("Quit")) quit_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Run", mode_ == Mode::live)) {
    if (ImGui::MenuItem("Start", "Space")) start();
    if (ImGui::MenuItem("Pause", "Space")) session_->pause();
    if (ImGui::MenuItem("Step", "S")) session_->step(1);
    if (ImGui::MenuItem("Reset", "R")) session_->reset();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit the tank", "F")) view_.reset();
    ImGui::MenuItem("Velocity vectors", nullptr, &vectors_);
    ImGui::EndMenu();
  }
  ImGui::TextDisabled("  %s", status_line().c_str());
  ImGui::EndMainMenuBar();
}

void StudioApp::controls_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, io.DisplaySize.y - top));
  ImGui::Begin("Studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (mode_ == Mode::replay) {
    replay_controls();
  } else if (mode_ == Mode::live) {
    run_controls();
  } else {
    ImGui::TextWrapped("Open a case (.toml) or a recorded run (.h5): File > Open, Ctrl+O.");
  }
  view_controls();
  if (mode_ == Mode::live) scene_panel();
  if (!toast_.empty() && ImGui::GetTime() < toast_until_) {
    ImGui::Separator();
    ImGui::TextWrapped("%s", toast_.c_str());
  }
  ImGui::End();
}

void StudioApp::run_controls() {
  const session::Status& st = frame_->status;
  ImGui::Text("Run: %s", session::run_state_name(st.state));
  const bool running = st.state == session::RunState::running;
  if (ImGui::Button(running ? "Pause (Space)" : "Start (Space)")) running ? session_->pause() : session_->start();
  ImGui::SameLine();
  if (ImGui::Button("Step (S)")) session_->step(1);
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) session_->reset();
  ImGui::Text("t = %.4f s of %.3g s, %lld steps", st.time, st.end_time, static_cast<long long>(st.steps));
  ImGui::Text("dt = %.3e s, %.3g particle-steps/s", st.dt, st.particle_steps_per_s);
  if (frame_->constants)
    ImGui::Text("particles: %zu fluid, %zu wall, %zu body", frame_->constants->fluid, frame_->constants->wall,
                frame_->constants->body);
  if (!st.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.3f, 1.0f), "%s", st.message.c_str());
  recording_controls();

  if (ImGui::CollapsingHeader("Steering (live)", ImGuiTreeNodeFlags_DefaultOpen)) {
    struct Knob {
      const char* label;
      const char* key;
      double value, lo, hi;
    };
    Knob knobs[] = {{"CFL", "fluid.cfl", st.cfl, 0.05, 0.5},
                    {"viscosity alpha", "fluid.viscosity.alpha", st.alpha, 0.0, 0.2},
                    {"output interval (s)", "case.output_interval", st.output_interval, 0.001, 0.2},
                    {"end time (s)", "case.end_time", st.end_time, 0.01, 20.0}};
    static_assert(sizeof(knobs) / sizeof(knobs[0]) == 4);
    for (Knob& k : knobs) {
      ImGui::SetNextItemWidth(170.0f);
      ImGui::SliderScalar(k.label, ImGuiDataType_Double, &k.value, &k.lo, &k.hi, "%.4g");
      if (ImGui::IsItemDeactivatedAfterEdit()) steer(k.key, number_text(k.value));
    }
    paddle_steering();
  }
}

// A height and a period slider per paddle: the paddle glides to the new waves
// over one wave of the longer period, the run goes on (sim/steer.hpp)
void StudioApp::paddle_steering() {
  const session::Status& st = frame_->status;
  if (st.paddles.empty()) return;
  const double depth = std::max(1e-3, editor_.scene().tank.water_depth);
  for (std::size_t i = 0; i < st.paddles.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    double h = st.paddles[i].wave_height, t = st.paddles[i].period;
    const double h_lo = 0.001, h_hi = std::max(h, 0.5 * depth), t_lo = 0.2, t_hi = std::max(t, 10.0);
    char label[64];
    std::snprintf(label, sizeof label, "paddle%zu height (m)", i + 1);
    ImGui::SetNextItemWidth(170.0f);
    ImGui::SliderScalar(label, ImGuiDataType_Double, &h, &h_lo, &h_hi, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) steer("paddle." + std::to_string(i) + ".wave_height", number_text(h));
    std::snprintf(label, sizeof label, "paddle%zu period (s)", i + 1);
    ImGui::SetNextItemWidth(170.0f);
    ImGui::SliderScalar(label, ImGuiDataType_Double, &t, &t_lo, &t_hi, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) steer("paddle." + std::to_string(i) + ".period", number_text(t));
    ImGui::PopID();
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("a paddle glides to new waves over one wave of the longer period, the run goes on");
  ImGui::PopTextWrapPos();
}

// Record: the output frames from now on into FOLDER/run.h5, as flotsam run writes it
void StudioApp::recording_controls() {
  bool on = recording();
  const bool was = on;
  const session::RunState st = frame_->status.state;
  const bool can = on || (st == session::RunState::paused || st == session::RunState::running);
  ImGui::BeginDisabled(!can);
  if (ImGui::Checkbox("Record", &on) && on != was) set_recording(on);
  ImGui::EndDisabled();
  if (!can && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("the run is at its end (or diverged, or did not compile): reset to record it");
  ImGui::SameLine();
  if (on) {
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "REC %zu frames", frame_->status.frames_recorded);
    ImGui::TextDisabled("to %s", recording_->path().string().c_str());
  } else {
    ImGui::SetNextItemWidth(kLeftWidth - 150.0f);
    ImGui::InputText("folder##record", record_dir_, sizeof record_dir_);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Record writes FOLDER/run.h5 (FOLDER-2, ... if taken), bodies.csv, gauges.csv and case.toml, "
                        "from the current time on, at every output time");
    if (recording_) ImGui::TextDisabled("last: %s", recording_->path().string().c_str());
  }
}

void StudioApp::replay_controls() {
  Replay& r = *replay_;
  ImGui::TextWrapped("Replay of %s", r.path.string().c_str());
  ImGui::Text("status: %s, %zu frames", r.reader->status().c_str(), r.reader->frames());
  if (ImGui::Button(r.playing ? "Pause (Space)" : "Play (Space)")) {
    r.playing = !r.playing;
    if (r.playing && r.frame + 1 >= r.reader->frames()) seek_replay(0.0);
  }
  ImGui::SameLine();
  const char* speeds[] = {"0.1x", "0.25x", "0.5x", "1x", "2x", "4x"};
  const double values[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};
  int cur = 3;
  for (int k = 0; k < 6; ++k)
    if (values[k] == r.speed) cur = k;
  ImGui::SetNextItemWidth(80.0f);
  if (ImGui::Combo("speed", &cur, speeds, 6)) r.speed = values[cur];
  int f = static_cast<int>(r.frame);
  ImGui::SetNextItemWidth(kLeftWidth - 30.0f);
  if (ImGui::SliderInt("##timeline", &f, 0, static_cast<int>(r.reader->frames()) - 1, "frame %d")) {
    r.frame = static_cast<std::size_t>(f);
    r.clock = r.reader->times()[r.frame];
    r.load();
  }
  ImGui::Text("t = %.3f s", r.snapshot.time);
  if (ImGui::Button("Export view as PNG")) {
    std::string err;
    if (const auto out = export_view(err)) toast("wrote " + out->string());
    else toast("cannot export: " + err);
  }
}

void StudioApp::view_controls() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int f = static_cast<int>(field_);
  ImGui::RadioButton("velocity", &f, 0);
  ImGui::SameLine();
  ImGui::RadioButton("pressure", &f, 1);
  ImGui::SameLine();
  ImGui::RadioButton("density", &f, 2);
  field_ = static_cast<render::Field>(f);
  ImGui::Text("range:");
  ImGui::SameLine();
  ImGui::RadioButton("run", &range_mode_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("auto", &range_mode_, 1);
  ImGui::SameLine();
  if (ImGui::RadioButton("fixed", &range_mode_, 2) && fixed_range_[1] <= fixed_range_[0]) {
    const auto r = current_style(64, 64).ranges.of(field_);
    fixed_range_[0] = r[0];
    fixed_range_[1] = r[1];
  }
  if (range_mode_ == 2) {
    ImGui::SetNextItemWidth(200.0f);
    ImGui::InputScalarN("min, max", ImGuiDataType_Double, fixed_range_, 2, nullptr, nullptr, "%.4g");
  }
  ImGui::Checkbox("velocity vectors", &vectors_);
  ImGui::SameLine();
  if (ImGui::Button("Fit (F)")) view_.reset();
  ImGui::TextDisabled("wheel: zoom, right/middle drag: pan");
}

void StudioApp::scene_panel() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextDisabled("Add (then click in the tank):");
  struct ToolButton {
    const char* label;
    Tool tool;
  };
  static constexpr ToolButton kTools[] = {{"cylinder", Tool::cylinder}, {"box", Tool::box},
                                          {"wedge", Tool::wedge},       {"piston", Tool::paddle},
                                          {"flap", Tool::flap},         {"mooring", Tool::mooring},
                                          {"gauge", Tool::gauge},       {"probe", Tool::probe},
                                          {"damping zone", Tool::damping_zone}, {"water", Tool::water}};
  for (std::size_t k = 0; k < std::size(kTools); ++k) {
    if (k != 0 && k != 5) ImGui::SameLine();
    const bool active = tool_ == kTools[k].tool;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.75f, 0.55f, 0.1f, 1.0f));
    if (ImGui::Button(kTools[k].label)) tool_ = active ? Tool::select : kTools[k].tool;
    if (active) ImGui::PopStyleColor();
  }
  if (tool_ == Tool::mooring) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "click the anchor point (for the selected body, or the nearest; Esc)");
  } else if (tool_ == Tool::damping_zone) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "click where it starts: it runs to the end wall (Esc)");
  } else if (tool_ != Tool::select) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "click to place (Esc)");
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("drag the tank's corner (white square) to resize it, the blue square on its right wall to set the water");
  ImGui::PopTextWrapPos();
  object_list();
  if (const auto sel = editor_.selection();
      sel && sel->kind != session::ObjectKind::tank && sel->kind != session::ObjectKind::still_water) {
    if (ImGui::Button("Delete (Del)") && editor_.delete_selected()) send_scene();
    if (editor_.selection() && editor_.selection()->kind == session::ObjectKind::body) {
      ImGui::SameLine();
      if (ImGui::Button("Rotate +5 (Q)") && editor_.rotate_selected(5.0)) send_scene();
      ImGui::SameLine();
      if (ImGui::Button("-5 (E)") && editor_.rotate_selected(-5.0)) send_scene();
    }
  }
  inspector();
}

// The scene's objects, one selectable row each
void StudioApp::object_list() {
  const Scene& s = editor_.scene();
  const auto row = [&](session::ObjectKind kind, std::size_t i, const std::string& text) {
    const session::Selection me{kind, i};
    const bool sel = editor_.selection() && *editor_.selection() == me;
    const std::string label = std::string(session::object_kind_name(kind)) + " " + text + "##" +
                              session::object_kind_name(kind) + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), sel)) {
      editor_.select(me);
      if (kind == session::ObjectKind::body) plot_body_ = static_cast<int>(i);
      if (kind == session::ObjectKind::paddle) plot_body_ = static_cast<int>(s.bodies.size() + i);
      plot_sites_ = kind == session::ObjectKind::gauge ? 1 : kind == session::ObjectKind::probe ? 2 : 0;
    }
  };
  ImGui::BeginChild("##objects", ImVec2(0.0f, 110.0f), true);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.3g x %.3g m, water %.3g m", s.tank.size[0], s.tank.size[1], s.tank.water_depth);
  row(session::ObjectKind::tank, 0, buf);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) row(session::ObjectKind::body, i, s.bodies[i].name);
  for (std::size_t i = 0; i < s.paddles.size(); ++i) {
    std::snprintf(buf, sizeof buf, "paddle%zu (%s, x = %.3g m)", i + 1,
                  s.paddles[i].type == PaddleType::flap ? "flap" : "piston", s.paddles[i].x);
    row(session::ObjectKind::paddle, i, buf);
  }
  for (std::size_t i = 0; i < s.moorings.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu (%s)", i + 1, s.moorings[i].body.c_str());
    row(session::ObjectKind::mooring, i, buf);
  }
  for (std::size_t i = 0; i < s.gauges.size(); ++i) row(session::ObjectKind::gauge, i, s.gauges[i].name);
  for (std::size_t i = 0; i < s.probes.size(); ++i) row(session::ObjectKind::probe, i, s.probes[i].name);
  for (std::size_t i = 0; i < s.damping_zones.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu (x %.3g to %.3g m)", i + 1, s.damping_zones[i].x[0], s.damping_zones[i].x[1]);
    row(session::ObjectKind::damping_zone, i, buf);
  }
  for (std::size_t i = 0; i < s.water.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu ([%.3g, %.3g] to [%.3g, %.3g] m)", i + 1, s.water[i].min[0], s.water[i].min[1],
                  s.water[i].max[0], s.water[i].max[1]);
    row(session::ObjectKind::water, i, buf);
  }
  ImGui::EndChild();
}

void StudioApp::inspector() {
  // Widgets edit a copy that is kept while one of them is active
  if (!ImGui::IsAnyItemActive()) inspect_copy_ = editor_.scene();
  Scene& c = inspect_copy_;
  bool bad = false;
  std::string edited;  // dotted key of a completed edit
  const auto sel = editor_.selection();
  // The selected object's table, under its dotted path ("body.NAME", "paddle[0]", ...)
  const auto object = [&](const char* kind, const std::string& name, const std::string& path, auto& obj, auto params) {
    ImGui::Separator();
    ImGui::Text("Inspector: %s %s", kind, name.c_str());
    ImGui::PushID(path.c_str());
    const std::string k = param_table(obj, params, c.dimension(), bad, path, inspector_error_);
    if (!k.empty()) edited = path + "." + k;
    ImGui::PopID();
  };
  const Scene& now = editor_.scene();  // names for the paths: stable while one is typed
  if (sel) {
    const std::size_t i = sel->index;
    const std::string idx = "[" + std::to_string(i) + "]";
    switch (sel->kind) {
      case session::ObjectKind::body:
        if (i < c.bodies.size()) object("body", now.bodies[i].name, "body." + now.bodies[i].name, c.bodies[i], body_parameters());
        break;
      case session::ObjectKind::paddle:
        if (i < c.paddles.size()) object("paddle", std::to_string(i + 1), "paddle" + idx, c.paddles[i], paddle_parameters());
        break;
      case session::ObjectKind::mooring:
        if (i < c.moorings.size()) object("mooring", std::to_string(i + 1), "mooring" + idx, c.moorings[i], mooring_parameters());
        break;
      case session::ObjectKind::gauge:
        if (i < c.gauges.size()) object("gauge", now.gauges[i].name, "gauge." + now.gauges[i].name, c.gauges[i], gauge_parameters());
        break;
      case session::ObjectKind::probe:
        if (i < c.probes.size()) object("probe", now.probes[i].name, "probe." + now.probes[i].name, c.probes[i], probe_parameters());
        break;
      case session::ObjectKind::damping_zone:
        if (i < c.damping_zones.size())
          object("damping zone", std::to_string(i + 1), "damping_zone" + idx, c.damping_zones[i], damping_zone_parameters());
        break;
      case session::ObjectKind::water:
        if (i < c.water.size()) object("water block", std::to_string(i + 1), "water" + idx, c.water[i], water_parameters());
        break;
      case session::ObjectKind::tank:
      case session::ObjectKind::still_water:
        object("tank", "", "tank", c.tank, tank_parameters());
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(tank_facts().c_str());
        ImGui::PopTextWrapPos();
        break;
    }
  }
  const bool tank_shown = sel && (sel->kind == session::ObjectKind::tank || sel->kind == session::ObjectKind::still_water);
  const auto section = [&](const char* title, const char* table, auto& obj, auto params) {
    if (!ImGui::CollapsingHeader(title)) return;
    ImGui::PushID(table);
    const std::string k = param_table(obj, params, c.dimension(), bad, table, inspector_error_);
    if (!k.empty()) edited = std::string(table) + "." + k;
    ImGui::PopID();
  };
  section("Case", "case", c.case_settings, case_parameters());
  section("Fluid", "fluid", c.fluid, fluid_parameters());
  {
    // The particle count the spacing implies, next to it
    const session::SceneEditor preview(c);
    const auto n = preview.estimate_particles();
    ImGui::TextDisabled("spacing %.4g m: about %zu particles (%zu fluid)", c.fluid.spacing, n.total(), n.fluid);
  }
  if (!tank_shown) {
    section("Tank", "tank", c.tank, tank_parameters());
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", tank_facts().c_str());
    ImGui::PopTextWrapPos();
  }
  if (bad) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "a value is out of range: not applied");
  if (!edited.empty() && !bad) {
    if (session::is_live_parameter(edited) && session_ && frame_ &&
        frame_->status.state != session::RunState::empty) {
      editor_.edit() = c;
      sent_revision_ = editor_.revision();
      session_->set_parameter(edited, value_text(c, edited));
      inspector_error_.clear();
    } else {
      // A renamed body keeps its moorings
      if (sel && sel->kind == session::ObjectKind::body && sel->index < c.bodies.size() &&
          edited == "body." + now.bodies[sel->index].name + ".name") {
        for (MooringSpec& m : c.moorings)
          if (m.body == now.bodies[sel->index].name) m.body = c.bodies[sel->index].name;
      }
      editor_.edit() = c;
      send_scene();
    }
  }
  if (!inspector_error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "%s", inspector_error_.c_str());
}

void StudioApp::plots_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(kLeftWidth, io.DisplaySize.y - kPlotHeight));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - kLeftWidth, kPlotHeight));
  ImGui::Begin("Plots", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  // Body names (bodies, then paddles) and series, live or replayed; gauges and probes
  std::vector<std::string> names;
  std::vector<double> times, site_times[2];
  constexpr ImU32 kX = IM_COL32(255, 140, 90, 255), kY = IM_COL32(90, 200, 255, 255);
  std::vector<PlotSeries> pos{{"x", kX, {}}, {"y", kY, {}}}, vel{{"vx", kX, {}}, {"vy", kY, {}}},
      force{{"fx", kX, {}}, {"fy", kY, {}}}, mooring{{"fx", kX, {}}, {"fy", kY, {}}}, sites[2];
  const auto add = [&](const BodyFrame& f) {
    pos[0].values.push_back(f.x);
    pos[1].values.push_back(f.y);
    vel[0].values.push_back(f.vx);
    vel[1].values.push_back(f.vy);
    force[0].values.push_back(f.fx);
    force[1].values.push_back(f.fy);
    mooring[0].values.push_back(f.mooring_fx);
    mooring[1].values.push_back(f.mooring_fy);
  };
  static constexpr ImU32 kSiteColours[] = {IM_COL32(90, 200, 255, 255), IM_COL32(255, 140, 90, 255),
                                           IM_COL32(140, 230, 120, 255), IM_COL32(230, 120, 230, 255),
                                           IM_COL32(240, 220, 90, 255)};
  // One line per site of kind `k` (0 gauges, 1 probes)
  const auto site_series = [&](int k, const std::string& name) -> std::vector<double>& {
    auto& v = sites[k];
    v.push_back({name, kSiteColours[v.size() % std::size(kSiteColours)], {}});
    return v.back().values;
  };
  double marker = NAN;
  const auto b = static_cast<std::size_t>(std::max(0, plot_body_));
  if (mode_ == Mode::replay && replay_) {
    names = replay_->names;
    if (b < replay_->series.size()) {
      times = replay_->series_times[b];
      for (const record::BodySample& p : replay_->series[b]) add(p);
      times.resize(std::min(times.size(), pos[0].values.size()));
    }
    const Replay::Sites* loaded[2] = {&replay_->gauges, &replay_->probes};
    for (int k = 0; k < 2; ++k) {
      site_times[k] = loaded[k]->times;
      for (std::size_t g = 0; g < loaded[k]->names.size(); ++g) site_series(k, loaded[k]->names[g]) = loaded[k]->series[g];
    }
    marker = replay_->snapshot.time;
  } else if (mode_ == Mode::live && frame_) {
    for (const BodyFrame& f : frame_->snapshot.bodies) names.push_back(f.name);
    for (const session::SeriesPoint& p : history_.points) {
      if (b >= p.bodies.size()) continue;
      times.push_back(p.time);
      add(p.bodies[b]);
    }
    // The gauges and probes the session measures (the scene as compiled)
    const Scene& sc = editor_.scene();
    const auto& pts = history_.points;
    for (int k = 0; k < 2 && !pts.empty(); ++k) {
      const auto values = [k](const session::SeriesPoint& p) -> const std::vector<double>& { return k == 0 ? p.gauges : p.probes; };
      const std::size_t n = values(pts.front()).size();
      for (std::size_t g = 0; g < n; ++g) {
        const std::string name = k == 0 ? (g < sc.gauges.size() ? sc.gauges[g].name : "gauge " + std::to_string(g + 1))
                                        : (g < sc.probes.size() ? sc.probes[g].name : "probe " + std::to_string(g + 1));
        std::vector<double>& v = site_series(k, name);
        for (const session::SeriesPoint& p : pts) v.push_back(g < values(p).size() ? values(p)[g] : NAN);
      }
      if (n > 0)
        for (const session::SeriesPoint& p : pts) site_times[k].push_back(p.time);
    }
  }
  if (names.empty() && sites[0].empty() && sites[1].empty()) {
    ImGui::TextDisabled("Plots: the case has no bodies, paddles, gauges or probes (add one in the Scene panel).");
    ImGui::End();
    return;
  }
  // What to plot: a body (or paddle), the wave gauges or the probes
  static constexpr const char* kSiteTitle[] = {"wave gauges", "pressure probes"};
  if (plot_body_ >= static_cast<int>(names.size())) plot_body_ = 0;
  if (plot_sites_ > 0 && sites[plot_sites_ - 1].empty()) plot_sites_ = 0;
  if (plot_sites_ == 0 && names.empty()) plot_sites_ = sites[0].empty() ? 2 : 1;
  const std::string current = plot_sites_ > 0 ? std::string(kSiteTitle[plot_sites_ - 1]) : names[b < names.size() ? b : 0];
  ImGui::SetNextItemWidth(200.0f);
  if (ImGui::BeginCombo("plots of", current.c_str())) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (ImGui::Selectable(names[k].c_str(), plot_sites_ == 0 && static_cast<int>(k) == plot_body_)) {
        plot_body_ = static_cast<int>(k);
        plot_sites_ = 0;
      }
    for (int k = 0; k < 2; ++k)
      if (!sites[k].empty() && ImGui::Selectable(kSiteTitle[k], plot_sites_ == k + 1)) plot_sites_ = k + 1;
    ImGui::EndCombo();
  }
  const float avail = ImGui::GetContentRegionAvail().x, gap = ImGui::GetStyle().ItemSpacing.x;
  const float h = std::max(40.0f, ImGui::GetContentRegionAvail().y);
  if (plot_sites_ > 0) {
    const int k = plot_sites_ - 1;
    line_plot(k == 0 ? "wave elevation (m)" : "pressure (Pa)", site_times[k], sites[k], ImVec2(std::max(60.0f, avail), h),
              marker);
    ImGui::End();
    return;
  }
  // Mooring force only for a moored body
  bool moored = false;
  for (const MooringSpec& m : editor_.scene().moorings) moored = moored || (b < names.size() && m.body == names[b]);
  for (const double v : mooring[0].values) moored = moored || v != 0.0;
  for (const double v : mooring[1].values) moored = moored || v != 0.0;
  const int n = moored ? 4 : 3;
  const ImVec2 size(std::max(60.0f, (avail - static_cast<float>(n - 1) * gap) / static_cast<float>(n)), h);
  line_plot("position (m)", times, pos, size, marker);
  ImGui::SameLine();
  line_plot("velocity (m/s)", times, vel, size, marker);
  ImGui::SameLine();
  line_plot("fluid force (N/m)", times, force, size, marker);
  if (moored) {
    ImGui::SameLine();
    line_plot("mooring force (N/m)", times, mooring, size, marker);
  }
  ImGui::End();
}

void StudioApp::viewport_window() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  const ImVec2 pos(kLeftWidth, top);
  const ImVec2 size(std::max(32.0f, io.DisplaySize.x - kLeftWidth), std::max(32.0f, io.DisplaySize.y - top - kPlotHeight));
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  vp_x_ = static_cast<int>(pos.x);
  vp_y_ = static_cast<int>(pos.y);
  vp_w_ = static_cast<int>(size.x);
  vp_h_ = static_cast<int>(size.y);
  vp_style_.reset();
  if (!current_snapshot()) {
    ImGui::End();
    return;
  }
  const render::FrameStyle style = current_style(vp_w_, vp_h_);
  vp_style_ = style;
  const render::FrameLayout layout = render::frame_layout(style);
  const Vec2 origin{pos.x, pos.y};
  auto to_screen = [&](Vec2 w) {
    const Vec2 p = View::to_pixel(layout, style, w);
    return Vec2{p[0] + origin[0], p[1] + origin[1]};
  };
  auto to_world = [&](ImVec2 s) { return View::to_world(layout, style, {s.x - origin[0], s.y - origin[1]}); };

  ImGui::SetCursorScreenPos(pos);
  ImGui::InvisibleButton("##viewport", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                                 ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const double m_per_px = 1.0 / layout.pixels_per_metre;
  // Zoom about the cursor, pan with the right or middle button
  if (hovered && io.MouseWheel != 0.0f) view_.zoom_at(to_world(io.MousePos), std::pow(1.15, io.MouseWheel));
  if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)))
    view_.pan({io.MouseDelta.x * m_per_px, -io.MouseDelta.y * m_per_px});
  // Select, place, drag, turn (live scenes only)
  if (mode_ == Mode::live) {
    const double tolerance = 6.0 * m_per_px;
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
      const Vec2 w = to_world(io.MousePos);
      const auto handle = editor_.rotation_handle();
      if (tool_ != Tool::select) {
        place(tool_, w);
        tool_ = Tool::select;
      } else if (handle && std::hypot(w[0] - (*handle)[0], w[1] - (*handle)[1]) <= tolerance) {
        rotating_ = true;
      } else {
        editor_.select(editor_.pick(w, tolerance));
        if (const auto sel = editor_.selection()) {
          if (sel->kind == session::ObjectKind::body) plot_body_ = static_cast<int>(sel->index);
          if (sel->kind == session::ObjectKind::paddle)
            plot_body_ = static_cast<int>(editor_.scene().bodies.size() + sel->index);
          plot_sites_ = sel->kind == session::ObjectKind::gauge ? 1 : sel->kind == session::ObjectKind::probe ? 2 : 0;
        }
      }
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left) && editor_.selection() &&
        (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
      if (rotating_) {
        const ImVec2 before(io.MousePos.x - io.MouseDelta.x, io.MousePos.y - io.MouseDelta.y);
        editor_.rotate_selected_by_drag(to_world(before), to_world(io.MousePos));
      } else {
        editor_.move_selected({io.MouseDelta.x * m_per_px, -io.MouseDelta.y * m_per_px});
      }
      dragging_ = true;
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
      if (dragging_) send_scene();  // a geometry edit restarts from the edited scene
      dragging_ = false;
      rotating_ = false;
    }
  }

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(ImVec2(pos.x + static_cast<float>(layout.plot[0]), pos.y + static_cast<float>(layout.plot[1])),
                   ImVec2(pos.x + static_cast<float>(layout.plot[2]), pos.y + static_cast<float>(layout.plot[3])), true);
  draw_overlays(to_screen, *current_snapshot());
  dl->PopClipRect();
  if (tool_ != Tool::select && hovered) ImGui::SetTooltip("click to place");
  // Resizing the tank or setting the water: what it makes, at the pointer
  if (const auto sel = editor_.selection();
      mode_ == Mode::live && dragging_ && sel &&
      (sel->kind == session::ObjectKind::tank || sel->kind == session::ObjectKind::still_water))
    ImGui::SetTooltip("%s", tank_facts().c_str());
  ImGui::End();
}

// A new object of the tool's kind at a world point
void StudioApp::place(Tool tool, const Vec2d& w) {
  switch (tool) {
    case Tool::select: return;
    case Tool::cylinder:
    case Tool::box:
    case Tool::wedge: {
      const ShapeType t = tool == Tool::cylinder ? ShapeType::cylinder : tool == Tool::box ? ShapeType::box : ShapeType::wedge;
      plot_body_ = static_cast<int>(editor_.add_body(t, w));
      plot_sites_ = 0;
      break;
    }
    case Tool::paddle: editor_.add_paddle(w[0], PaddleType::piston); break;
    case Tool::flap: editor_.add_paddle(w[0], PaddleType::flap); break;
    case Tool::damping_zone: editor_.add_damping_zone(w[0]); break;
    case Tool::water: editor_.add_water_block(w); break;
    case Tool::mooring: {
      // For the selected body, else the one whose position is nearest
      const auto& bodies = editor_.scene().bodies;
      if (bodies.empty()) {
        toast("a mooring needs a body: add one first");
        return;
      }
      std::size_t body = 0;
      const auto sel = editor_.selection();
      if (sel && sel->kind == session::ObjectKind::body) {
        body = sel->index;
      } else {
        for (std::size_t i = 1; i < bodies.size(); ++i)
          if (std::hypot(bodies[i].position[0] - w[0], bodies[i].position[1] - w[1]) <
              std::hypot(bodies[body].position[0] - w[0], bodies[body].position[1] - w[1]))
            body = i;
      }
      editor_.add_mooring(body, w);
      plot_body_ = static_cast<int>(body);
      plot_sites_ = 0;
      break;
    }
    case Tool::gauge:
      editor_.add_gauge(w[0]);
      plot_sites_ = 1;
      break;
    case Tool::probe: editor_.add_probe(w); break;
  }
  send_scene();
}

// Over the particles: outlines and names of the bodies (where they start, and
// where they are now while the session runs the scene as edited), paddles,
// moorings, gauges, probes, the rotation handle, velocity vectors
void StudioApp::draw_overlays(const std::function<Vec2(Vec2)>& to_screen, const Snapshot& snap) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (vectors_) {
    const double scale = 0.05;  // s: a vector is the distance covered in 50 ms
    const std::size_t stride = std::max<std::size_t>(1, snap.size() / 1500);
    for (std::size_t i = 0; i < snap.size(); i += stride) {
      if (snap.kind[i] != 0) continue;
      const Vec2 a{snap.x[i], snap.y[i]};
      const Vec2 b{a[0] + scale * snap.vx[i], a[1] + scale * snap.vy[i]};
      dl->AddLine(iv(to_screen(a)), iv(to_screen(b)), kVector, 1.0f);
    }
  }
  if (mode_ != Mode::live) return;
  const Scene& s = editor_.scene();
  const auto sel = editor_.selection();
  const auto is_sel = [&](session::ObjectKind k, std::size_t i) { return sel && *sel == session::Selection{k, i}; };
  // Bodies then paddles, as in the snapshot. While the session runs the
  // scene as edited, outlines follow them: the start outline moved with the
  // centre of mass and turned by the angle.
  const std::size_t moving = s.bodies.size() + s.paddles.size();
  const bool in_sync = editor_.revision() == sent_revision_ && !dragging_ && !history_.points.empty() &&
                       history_.points.front().bodies.size() == moving && snap.bodies.size() == moving && frame_ &&
                       history_.generation == frame_->status.generation;
  const auto motion = [&](std::size_t i) {
    // Start -> now of moving object i (identity when not in sync)
    return [=, this, &snap](Vec2 p) {
      if (!in_sync) return p;
      const BodyFrame& b0 = history_.points.front().bodies[i];
      const BodyFrame& b1 = snap.bodies[i];
      const double a = b1.angle - b0.angle, ca = std::cos(a), sa = std::sin(a);
      const double dx = p[0] - b0.x, dy = p[1] - b0.y;
      return Vec2{b1.x + ca * dx - sa * dy, b1.y + sa * dx + ca * dy};
    };
  };
  const auto polyline = [&](const std::vector<Vec2d>& pts, const auto& move, ImU32 colour, float width) {
    std::vector<ImVec2> px;
    for (const Vec2d& p : pts) px.push_back(iv(to_screen(move(p))));
    if (px.size() >= 2) dl->AddPolyline(px.data(), static_cast<int>(px.size()), colour, ImDrawFlags_Closed, width);
  };
  const auto same = [](Vec2 p) { return p; };
  constexpr ImU32 kFaint = IM_COL32(255, 255, 255, 60);
  // Under the rest: damping zones (shaded as they grow, from x[0] to x[1]) and water blocks
  const double top_y = s.tank.size[1];
  for (std::size_t i = 0; i < s.damping_zones.size(); ++i) {
    const DampingZoneSpec& z = s.damping_zones[i];
    const bool selected = is_sel(session::ObjectKind::damping_zone, i);
    const ImVec2 a = iv(to_screen({z.x[0], 0.0})), b = iv(to_screen({z.x[1], top_y}));
    const ImU32 none = IM_COL32(90, 160, 255, 0), full = IM_COL32(90, 160, 255, 90);
    const ImVec2 lo(std::min(a.x, b.x), std::min(a.y, b.y)), hi(std::max(a.x, b.x), std::max(a.y, b.y));
    const bool rising = a.x <= b.x;  // strongest at x[1]
    dl->AddRectFilledMultiColor(lo, hi, rising ? none : full, rising ? full : none, rising ? full : none, rising ? none : full);
    dl->AddRect(lo, hi, selected ? kSelected : IM_COL32(90, 160, 255, 160), 0.0f, 0, selected ? 2.5f : 1.0f);
    char name[32];
    std::snprintf(name, sizeof name, "damping %zu", i + 1);
    dl->AddText(ImVec2(lo.x + 4, lo.y + 4), selected ? kSelected : IM_COL32(160, 200, 255, 230), name);
  }
  for (std::size_t i = 0; i < s.water.size(); ++i) {
    const WaterBlock& w = s.water[i];
    const bool selected = is_sel(session::ObjectKind::water, i);
    const ImVec2 a = iv(to_screen({w.min[0], w.max[1]})), b = iv(to_screen({w.max[0], w.min[1]}));
    dl->AddRect(a, b, selected ? kSelected : IM_COL32(120, 200, 255, 200), 0.0f, 0, selected ? 2.5f : 1.0f);
    char name[32];
    std::snprintf(name, sizeof name, "water %zu", i + 1);
    dl->AddText(ImVec2(a.x + 4, a.y + 2), selected ? kSelected : IM_COL32(160, 220, 255, 230), name);
  }
  // The tank as edited (while it is selected: its walls, the still water's
  // surface) and the two handles: its corner (resize) and the surface on the
  // right wall (water depth)
  {
    const bool tank_sel = is_sel(session::ObjectKind::tank, 0), water_sel = is_sel(session::ObjectKind::still_water, 0);
    const Vec2d size = xy(s.tank.size);
    if (tank_sel || water_sel) {
      const ImVec2 wall[4] = {iv(to_screen({0.0, size[1]})), iv(to_screen({0.0, 0.0})), iv(to_screen({size[0], 0.0})),
                              iv(to_screen({size[0], size[1]}))};
      dl->AddPolyline(wall, 4, kSelected, 0, 1.5f);
      dl->AddLine(iv(to_screen({0.0, s.tank.water_depth})), iv(to_screen({size[0], s.tank.water_depth})),
                  water_sel ? kSelected : IM_COL32(120, 200, 255, 200), 1.0f);
    }
    const ImVec2 c = iv(to_screen(editor_.tank_handle()));
    dl->AddRectFilled(ImVec2(c.x - 5, c.y - 5), ImVec2(c.x + 5, c.y + 5), tank_sel ? kSelected : kOutline);
    const ImVec2 d = iv(to_screen(editor_.water_handle()));
    dl->AddRectFilled(ImVec2(d.x - 4, d.y - 4), ImVec2(d.x + 4, d.y + 4), water_sel ? kSelected : IM_COL32(120, 200, 255, 230));
  }
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const bool selected = is_sel(session::ObjectKind::body, i);
    const ImU32 colour = selected ? kSelected : kOutline;
    const auto outline = session::body_outline(s.bodies[i]);
    const auto move = motion(i);
    const Vec2d centre = xy(s.bodies[i].position);
    if (in_sync && move(centre) != centre) polyline(outline, same, kFaint, 1.0f);
    polyline(outline, move, colour, selected ? 2.5f : 1.0f);
    const ImVec2 c = iv(to_screen(move(centre)));
    dl->AddText(ImVec2(c.x + 4, c.y + 4), colour, s.bodies[i].name.c_str());
  }
  const double dx = s.fluid.spacing, top = s.tank.size[1];
  for (std::size_t i = 0; i < s.paddles.size(); ++i) {
    const PaddleSpec& p = s.paddles[i];
    const bool selected = is_sel(session::ObjectKind::paddle, i);
    const ImU32 colour = selected ? kSelected : kOutline;
    const double bottom = p.type == PaddleType::flap ? p.hinge_y : 0.0;
    const std::vector<Vec2d> box = {{p.x - 3.0 * dx, bottom}, {p.x, bottom}, {p.x, top}, {p.x - 3.0 * dx, top}};
    const auto move = motion(s.bodies.size() + i);
    polyline(box, move, colour, selected ? 2.5f : 1.0f);
    char name[32];
    std::snprintf(name, sizeof name, "paddle%zu", i + 1);
    const ImVec2 c = iv(to_screen(move({p.x, 0.9 * top})));
    dl->AddText(ImVec2(c.x + 4, c.y), colour, name);
  }
  for (std::size_t i = 0; i < s.moorings.size(); ++i) {
    const MooringSpec& m = s.moorings[i];
    const bool selected = is_sel(session::ObjectKind::mooring, i);
    const ImU32 colour = selected ? kSelected : kMooring;
    const auto b = std::find_if(s.bodies.begin(), s.bodies.end(), [&](const BodySpec& x) { return x.name == m.body; });
    const ImVec2 a = iv(to_screen(xy(m.anchor)));
    if (b != s.bodies.end()) {
      const double rad = b->angle_deg * std::numbers::pi / 180.0;
      const Vec2 at{b->position[0] + std::cos(rad) * m.attachment[0] - std::sin(rad) * m.attachment[1],
                    b->position[1] + std::sin(rad) * m.attachment[0] + std::cos(rad) * m.attachment[1]};
      const ImVec2 e = iv(to_screen(motion(static_cast<std::size_t>(b - s.bodies.begin()))(at)));
      dl->AddLine(a, e, colour, selected ? 2.5f : 1.5f);
      dl->AddCircleFilled(e, 3.0f, colour);
    }
    dl->AddRectFilled(ImVec2(a.x - 4, a.y - 4), ImVec2(a.x + 4, a.y + 4), colour);
  }
  for (std::size_t i = 0; i < s.gauges.size(); ++i) {
    const bool selected = is_sel(session::ObjectKind::gauge, i);
    const ImU32 colour = selected ? kSelected : kGauge;
    const ImVec2 t = iv(to_screen({s.gauges[i].x, top}));
    dl->AddLine(iv(to_screen({s.gauges[i].x, 0.0})), t, colour, selected ? 2.5f : 1.0f);
    dl->AddText(ImVec2(t.x + 3, t.y + 2), colour, s.gauges[i].name.c_str());
  }
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const bool selected = is_sel(session::ObjectKind::probe, i);
    const ImU32 colour = selected ? kSelected : kGauge;
    const ImVec2 c = iv(to_screen(xy(s.probes[i].position)));
    dl->AddCircle(c, 5.0f, colour, 0, selected ? 2.5f : 1.5f);
    dl->AddText(ImVec2(c.x + 6, c.y - 6), colour, s.probes[i].name.c_str());
  }
  // The selected body's rotation handle: drag it to turn the body
  if (const auto h = editor_.rotation_handle(); h && sel) {
    const ImVec2 c = iv(to_screen(xy(s.bodies[sel->index].position)));
    const ImVec2 e = iv(to_screen(*h));
    dl->AddLine(c, e, kSelected, 1.0f);
    dl->AddCircleFilled(e, 5.0f, rotating_ ? IM_COL32(255, 255, 255, 255) : kSelected);
  }
}

void StudioApp::file_popups() {
  if (!open_popup_.empty()) {
    browser_action_ = open_popup_;
    if (open_popup_ == "open") {
      browser_.open("Open", open_path_, {".toml", ".h5"}, false);
    } else {
      const std::string& src = editor_.scene().source_path;
      browser_.open("Save case as", src.empty() ? fs::path(editor_.scene().case_settings.name + ".toml") : fs::path(src),
                    {".toml"}, true);
    }
    open_popup_.clear();
  }
  const auto chosen = browser_.draw();
  if (!chosen) return;
  if (browser_action_ == "open") {
    std::string err;
    if (!open(*chosen, err)) toast("cannot open: " + err);
  } else if (mode_ == Mode::live) {
    save(*chosen);
  }
}

void StudioApp::draw_viewport(int framebuffer_height) {
  const Snapshot* s = current_snapshot();
  if (!s || !vp_style_) return;
  backend_.draw(*s, *vp_style_, vp_x_, vp_y_, framebuffer_height);
}

}  // namespace flotsam::studio
