#include "session/session.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "measure/body_outline.hpp"
#include "measure/interpolation.hpp"
#include "measure/probe_pressure.hpp"
#include "measure/wave_gauge.hpp"
#include "scene/case_file.hpp"
#include "sim/simulation.hpp"
#include "sim/steer.hpp"

namespace flotsam::session {

const char* run_state_name(RunState s) {
  switch (s) {
    case RunState::empty: return "empty";
    case RunState::paused: return "paused";
    case RunState::running: return "running";
    case RunState::finished: return "finished";
    case RunState::diverged: return "diverged";
  }
  return "?";
}

std::optional<std::size_t> steered_paddle(std::string_view key) {
  // paddle.N.LEAF or paddle[N].LEAF, LEAF wave_height or period
  std::string_view rest;
  if (key.starts_with("paddle.")) rest = key.substr(7);
  else if (key.starts_with("paddle[")) rest = key.substr(7);
  else return std::nullopt;
  std::size_t n = 0, digits = 0;
  while (digits < rest.size() && rest[digits] >= '0' && rest[digits] <= '9') {
    n = n * 10 + static_cast<std::size_t>(rest[digits] - '0');
    ++digits;
  }
  if (digits == 0 || digits > 6) return std::nullopt;
  rest = rest.substr(digits);
  if (key[6] == '[') {
    if (!rest.starts_with("]")) return std::nullopt;
    rest = rest.substr(1);
  }
  if (rest == ".wave_height" || rest == ".period") return n;
  return std::nullopt;
}

bool is_live_parameter(std::string_view key) {
  return key == "fluid.cfl" || key == "fluid.viscosity.alpha" || key == "fluid.viscosity.nu" ||
         key == "case.output_interval" || key == "case.end_time" || steered_paddle(key).has_value();
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// True when t has reached `target` (within rounding of a clipped step)
bool reached(double t, double target) {
  return t >= target - 1e-9 * std::max(1.0, std::abs(target));
}

// The first output time after t on the grid k * interval
double next_output_after(double t, double interval, double end) {
  if (!(interval > 0.0)) return end;
  double k = std::floor(t / interval + 1e-9);
  double next = (k + 1.0) * interval;
  while (reached(t, next)) next += interval;  // t just past a grid point
  return next;
}

struct Command {
  enum class Kind { start, pause, step, reset, set, replace, record, sync, stop } kind = Kind::sync;
  int steps = 0;
  std::string key, value;
  std::shared_ptr<Scene> scene;
  std::shared_ptr<OutputSink> sink;
  std::shared_ptr<std::promise<void>> done;
};

// Particle counts of a snapshot (kind 0 fluid, 1 wall, 2 body)
ParticleCounts count_particles_of(const Snapshot& s) {
  ParticleCounts c;
  for (const std::uint8_t k : s.kind) {
    if (k == 0) ++c.fluid;
    else if (k == 1) ++c.wall;
    else ++c.body;
  }
  return c;
}

RunConstants constants_of(const Model& m, const Snapshot& s) {
  RunConstants c;
  c.case_name = m.case_name;
  c.spacing = m.spacing;
  c.rest_density = m.rest_density;
  c.sound_speed = m.sound_speed;
  c.eos_stiffness = m.eos_stiffness;
  c.eos_gamma = m.eos_gamma;
  // |g| and the water's height along the vertical: y in 2D (as it always
  // was), z in 3D (z up)
  const bool three_d = m.dimension == 3;
  c.gravity = three_d ? std::hypot(m.gravity[0], m.gravity[1], m.gravity[2]) : std::hypot(m.gravity[0], m.gravity[1]);
  const std::vector<float>& vertical = three_d ? s.z : s.y;
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  double fy_lo = lo[0], fy_hi = hi[0];
  for (std::size_t i = 0; i < s.size(); ++i) {
    lo[0] = std::min(lo[0], static_cast<double>(s.x[i]));
    hi[0] = std::max(hi[0], static_cast<double>(s.x[i]));
    lo[1] = std::min(lo[1], static_cast<double>(s.y[i]));
    hi[1] = std::max(hi[1], static_cast<double>(s.y[i]));
    if (s.kind[i] == 0) {
      fy_lo = std::min(fy_lo, static_cast<double>(vertical[i]));
      fy_hi = std::max(fy_hi, static_cast<double>(vertical[i]));
    }
  }
  if (s.size() == 0) {
    lo[0] = lo[1] = 0.0;
    hi[0] = hi[1] = 1.0;
  }
  c.water_height = fy_hi > fy_lo ? fy_hi - fy_lo : 0.0;
  const double height = std::max(hi[1] - lo[1], 1e-6);
  c.view_min = {lo[0] - 0.5 * m.spacing, lo[1] - 0.5 * m.spacing};
  c.view_max = {hi[0] + 0.5 * m.spacing, hi[1] + 0.2 * height};
  const ParticleCounts n = count_particles_of(s);
  c.fluid = n.fluid;
  c.wall = n.wall;
  c.body = n.body;
  return c;
}

}  // namespace

struct Session::Impl {
  SessionOptions options;

  // ---- Shared between the threads (guarded by `mutex`) ----
  mutable std::mutex mutex;
  std::condition_variable wake;
  std::deque<Command> queue;
  std::shared_ptr<const Frame> latest;
  Scene scene_copy;
  History history;
  std::atomic<bool> pending{false};  // queue not empty: the worker checks between steps

  // ---- The worker's own ----
  Scene scene;
  std::optional<Compiled> sim;
  std::shared_ptr<const RunConstants> constants;
  Status st;
  int steps_left = 0;
  double next_output = 0.0;
  std::uint64_t serial = 0;
  Clock::time_point last_publish{};
  Clock::time_point run_start{};
  double run_particle_steps = 0.0;
  std::shared_ptr<OutputSink> sink;   // recording, when set
  std::vector<double> gauge_reference;  // [gauges] surface height at t = 0, m
  std::vector<BodyOutline> outlines;    // [bodies] outer-layer sites (2D; empty in 3D)

  std::thread worker;

  explicit Impl(Scene s, SessionOptions o) : options(o), scene(std::move(s)) {
    scene_copy = scene;
    auto f = std::make_shared<Frame>();
    f->constants = std::make_shared<RunConstants>();
    latest = std::move(f);
  }

  void send(Command c) {
    {
      std::lock_guard lock(mutex);
      queue.push_back(std::move(c));
      pending.store(true, std::memory_order_release);
    }
    wake.notify_one();
  }

  bool stepping() const {
    return sim && (st.state == RunState::running || steps_left > 0);
  }

  // ---- Worker ----

  void run() {
    compile_scene();
    if (options.autostart && st.state == RunState::paused) st.state = RunState::running;
    publish();
    for (;;) {
      std::deque<Command> commands;
      {
        std::unique_lock lock(mutex);
        if (!stepping()) wake.wait(lock, [&] { return !queue.empty(); });
        commands.swap(queue);
        pending.store(false, std::memory_order_release);
      }
      bool stop = false;
      for (Command& c : commands) {
        if (c.kind == Command::Kind::stop) {
          stop = true;
          break;
        }
        apply(c);
        ++st.commands_done;
      }
      // Publish before resolving sync(): what a waiter reads next is current
      if (!commands.empty() && !stop) publish();
      finish_commands(commands);
      if (stop) {
        end_recording("interrupted");
        return;
      }
      if (stepping()) step_batch();
    }
  }

  // Resolve the promises of the commands not processed (at stop)
  static void finish_commands(std::deque<Command>& commands) {
    for (Command& c : commands)
      if (c.done) c.done->set_value();
  }

  void compile_scene() {
    end_recording("interrupted");  // a restart ends the recording of the run before it
    ++st.generation;
    steps_left = 0;
    sim.reset();
    st.message.clear();
    try {
      sim.emplace(compile(scene));
    } catch (const std::exception& e) {
      sim.reset();
      st.message = e.what();
    }
    st.time = 0.0;
    st.steps = 0;
    st.dt = 0.0;
    st.particle_steps_per_s = 0.0;
    st.end_time = scene.case_settings.end_time;
    st.output_interval = scene.case_settings.output_interval;
    st.cfl = scene.fluid.cfl;
    st.alpha = scene.fluid.viscosity.alpha;
    st.nu = scene.fluid.viscosity.nu;
    st.paddles.clear();
    for (const PaddleSpec& p : scene.paddles) {
      const bool regular = p.waves.spectrum == SeaSpectrum::regular;
      st.paddles.push_back({p.wave_height.value_or(0.0), regular ? p.period.value_or(0.0) : p.waves.tp, regular});
    }
    History fresh;
    fresh.generation = st.generation;
    if (sim) {
      st.state = RunState::paused;
      const Snapshot s0 = make_snapshot(sim->model, sim->state);
      constants = std::make_shared<const RunConstants>(constants_of(sim->model, s0));
      next_output = next_output_after(0.0, sim->model.output_interval, sim->model.end_time);
      gauge_reference = gauge_heights(s0);
      outlines.clear();
      if (sim->model.dimension == 2)
        for (std::size_t b = 0; b < sim->model.bodies.size(); ++b) outlines.push_back(body_outline(sim->model, b));
      fresh.points.push_back({0.0, s0.bodies, std::vector<double>(gauge_reference.size(), 0.0), probe_pressures(s0)});
    } else {
      st.state = RunState::empty;
      constants = std::make_shared<const RunConstants>();
    }
    std::lock_guard lock(mutex);
    history = std::move(fresh);
    scene_copy = scene;
  }

  void apply(Command& c) {
    switch (c.kind) {
      case Command::Kind::start:
        if (!sim) break;
        if (st.state == RunState::finished) {
          st.message = "the run reached its end time: reset, or raise case.end_time";
        } else if (st.state == RunState::diverged) {
          st.message = "the run diverged: reset it";
        } else {
          st.state = RunState::running;
          st.message.clear();
          begin_timing();
        }
        break;
      case Command::Kind::pause:
        if (st.state == RunState::running) st.state = RunState::paused;
        steps_left = 0;
        break;
      case Command::Kind::step:
        if (sim && (st.state == RunState::paused || st.state == RunState::running)) {
          st.state = RunState::paused;
          steps_left += std::max(0, c.steps);
          begin_timing();
        }
        break;
      case Command::Kind::reset:
        compile_scene();
        break;
      case Command::Kind::set:
        set_parameter(c.key, c.value);
        break;
      case Command::Kind::replace:
        scene = std::move(*c.scene);
        compile_scene();
        break;
      case Command::Kind::record:
        end_recording(st.state == RunState::finished ? "ok" : "interrupted");
        if (c.sink) begin_recording(std::move(c.sink));
        // A run already at its end (or diverged) records that one frame
        if (st.state == RunState::finished) end_recording("ok");
        if (st.state == RunState::diverged) end_recording("diverged");
        break;
      case Command::Kind::sync:
      case Command::Kind::stop:
        break;
    }
  }

  // ---- Recording and measurements ----

  void begin_recording(std::shared_ptr<OutputSink> s) {
    if (!sim) {
      st.message = "nothing to record: the scene has not compiled";
      return;
    }
    try {
      s->begin(sim->model, scene, make_snapshot(sim->model, sim->state));
    } catch (const std::exception& e) {
      st.message = std::string("cannot record: ") + e.what();
      return;
    }
    sink = std::move(s);
    st.recording = true;
    st.frames_recorded = 1;
  }

  void record_frame(const Snapshot& snap) {
    if (!sink) return;
    try {
      sink->frame(snap);
      ++st.frames_recorded;
    } catch (const std::exception& e) {
      st.message = std::string("recording stopped: ") + e.what();
      sink.reset();
      st.recording = false;
    }
  }

  void end_recording(std::string_view status) {
    if (!sink) return;
    try {
      sink->finish(status);
    } catch (const std::exception& e) {
      st.message = std::string("recording: ") + e.what();
    }
    sink.reset();
    st.recording = false;
  }

  // Pressure at each probe (measure/probe_pressure.hpp, as probes.csv), Pa
  std::vector<double> probe_pressures(const Snapshot& snap) const { return flotsam::probe_pressures(sim->model, snap); }

  // Free-surface height at each gauge (measure/wave_gauge.hpp), m
  std::vector<double> gauge_heights(const Snapshot& snap) const {
    const Model& m = sim->model;
    const InterpolationOptions interpolation{m.kernel, m.smoothing_length, m.particle_mass};
    std::vector<double> h;
    for (const GaugeSpec& g : m.gauges) h.push_back(surface_height_xy(snap, g.x, g.y, interpolation, m.spacing));
    return h;
  }

  void set_parameter(const std::string& key, const std::string& value) {
    Scene edited;
    try {
      edited = load_case_string(save_case(scene), scene.source_path.empty() ? "scene" : scene.source_path,
                                {key + "=" + value});
    } catch (const std::exception& e) {
      st.message = e.what();
      return;
    }
    edited.source_path = scene.source_path;
    if (!is_live_parameter(key) || !sim) {
      scene = std::move(edited);
      compile_scene();
      return;
    }
    if (const auto paddle = steered_paddle(key)) {
      steer(*paddle, edited);
      return;
    }
    // Live: the model's copy of the steerable values, and the scene's
    scene.case_settings.end_time = edited.case_settings.end_time;
    scene.case_settings.output_interval = edited.case_settings.output_interval;
    scene.fluid.cfl = edited.fluid.cfl;
    scene.fluid.viscosity.alpha = edited.fluid.viscosity.alpha;
    scene.fluid.viscosity.nu = edited.fluid.viscosity.nu;
    Model& m = sim->model;
    m.end_time = scene.case_settings.end_time;
    m.output_interval = scene.case_settings.output_interval;
    m.cfl = scene.fluid.cfl;
    m.artificial_alpha = scene.fluid.viscosity.alpha;
    m.fluid.alpha = static_cast<Real>(m.artificial_alpha);
    if (m.viscosity == ViscosityModel::laminar_sps) {
      m.kinematic_viscosity = scene.fluid.viscosity.nu;
      m.fluid.nu = static_cast<Real>(m.kinematic_viscosity);
    }
    st.end_time = m.end_time;
    st.output_interval = m.output_interval;
    st.cfl = m.cfl;
    st.alpha = scene.fluid.viscosity.alpha;
    st.nu = scene.fluid.viscosity.nu;
    st.message.clear();
    next_output = next_output_after(sim->state.time, m.output_interval, m.end_time);
    // A longer end time lets a finished run go on; a shorter one ends it
    if (st.state == RunState::finished && !reached(sim->state.time, m.end_time))
      st.state = RunState::paused;
    if (st.state != RunState::diverged && reached(sim->state.time, m.end_time)) {
      st.state = RunState::finished;
      steps_left = 0;
    }
    std::lock_guard lock(mutex);
    scene_copy = scene;
  }

  // A paddle's new waves (the loader has checked the key and the value):
  // the state's drive glides to them, the step count and time stay
  void steer(std::size_t i, const Scene& edited) {
    if (i >= scene.paddles.size() || i >= edited.paddles.size()) {
      st.message = "there is no paddle " + std::to_string(i);
      return;
    }
    const PaddleSpec& p = edited.paddles[i];
    std::vector<std::string> warnings;
    try {
      warnings = steer_paddle(sim->model, sim->state, i, p.wave_height.value_or(0.0), p.period.value_or(0.0));
    } catch (const std::exception& e) {
      st.message = e.what();
      return;
    }
    scene.paddles[i].wave_height = p.wave_height;
    scene.paddles[i].period = p.period;
    st.paddles.at(i) = {*p.wave_height, *p.period, true};
    st.message.clear();
    for (const std::string& w : warnings) st.message += (st.message.empty() ? "" : "; ") + w;
    std::lock_guard lock(mutex);
    scene_copy = scene;
  }

  void begin_timing() {
    run_start = Clock::now();
    run_particle_steps = 0.0;
  }

  // Steps until a command arrives, a frame is due, or the run stops
  void step_batch() {
    const auto budget = std::chrono::duration<double>(options.publish_interval_s);
    const auto batch_start = Clock::now();
    while (stepping()) {
      const bool output = step_once();
      if (!stepping() || output || pending.load(std::memory_order_acquire) ||
          Clock::now() - last_publish >= budget || Clock::now() - batch_start >= budget) {
        publish();
        return;
      }
    }
    publish();
  }

  // One time step; true when it reached an output time
  bool step_once() {
    Model& m = sim->model;
    State& s = sim->state;
    if (reached(s.time, m.end_time)) {
      st.state = RunState::finished;
      steps_left = 0;
      return true;
    }
    const double before = s.time;
    const std::size_t n = s.particles.size();
    const StepResult r = flotsam::step(m, s, std::min(next_output, m.end_time));
    run_particle_steps += static_cast<double>(n);
    if (steps_left > 0) --steps_left;
    st.time = s.time;
    st.steps = s.step;
    st.dt = s.dt;
    const double wall = seconds(Clock::now() - run_start);
    if (wall > 0.0) st.particle_steps_per_s = run_particle_steps / wall;
    if (!r.ok || !(s.time > before)) {
      st.state = RunState::diverged;
      st.message = !r.ok ? (r.reason.empty() ? "the state diverged" : r.reason)
                         : "the time step did not advance the time";
      steps_left = 0;
      end_recording("diverged");
      return true;
    }
    bool output = false;
    if (reached(s.time, next_output)) {
      output = true;
      next_output = next_output_after(s.time, m.output_interval, m.end_time);
      SeriesPoint p;
      p.time = s.time;
      const Snapshot snap = make_snapshot(m, s);
      p.bodies = snap.bodies;
      p.gauges = gauge_heights(snap);
      p.probes = probe_pressures(snap);
      for (std::size_t k = 0; k < p.gauges.size() && k < gauge_reference.size(); ++k) p.gauges[k] -= gauge_reference[k];
      record_frame(snap);
      std::lock_guard lock(mutex);
      history.points.push_back(std::move(p));
    }
    if (reached(s.time, m.end_time)) {
      st.state = RunState::finished;
      steps_left = 0;
      output = true;
      end_recording("ok");
    }
    return output;
  }

  void publish() {
    auto f = std::make_shared<Frame>();
    if (sim) {
      f->snapshot = make_snapshot(sim->model, sim->state);
      for (const BodyOutline& o : outlines) f->outlines.push_back(outline_pressure(o, f->snapshot));
    }
    f->status = st;
    f->constants = constants;
    f->serial = ++serial;
    last_publish = Clock::now();
    std::lock_guard lock(mutex);
    latest = std::move(f);
  }
};

Session::Session(Scene scene, SessionOptions options)
    : impl_(std::make_unique<Impl>(std::move(scene), options)) {
  impl_->worker = std::thread([this] { impl_->run(); });
}

Session::~Session() {
  Command c;
  c.kind = Command::Kind::stop;
  impl_->send(std::move(c));
  if (impl_->worker.joinable()) impl_->worker.join();
}

void Session::start() {
  Command c;
  c.kind = Command::Kind::start;
  impl_->send(std::move(c));
}

void Session::pause() {
  Command c;
  c.kind = Command::Kind::pause;
  impl_->send(std::move(c));
}

void Session::step(int steps) {
  Command c;
  c.kind = Command::Kind::step;
  c.steps = steps;
  impl_->send(std::move(c));
}

void Session::reset() {
  Command c;
  c.kind = Command::Kind::reset;
  impl_->send(std::move(c));
}

void Session::set_parameter(std::string key, std::string value) {
  Command c;
  c.kind = Command::Kind::set;
  c.key = std::move(key);
  c.value = std::move(value);
  impl_->send(std::move(c));
}

void Session::replace_scene(Scene scene) {
  Command c;
  c.kind = Command::Kind::replace;
  c.scene = std::make_shared<Scene>(std::move(scene));
  impl_->send(std::move(c));
}

void Session::record(std::shared_ptr<OutputSink> sink) {
  Command c;
  c.kind = Command::Kind::record;
  c.sink = std::move(sink);
  impl_->send(std::move(c));
}

std::future<void> Session::sync() {
  Command c;
  c.kind = Command::Kind::sync;
  c.done = std::make_shared<std::promise<void>>();
  std::future<void> f = c.done->get_future();
  impl_->send(std::move(c));
  return f;
}

std::shared_ptr<const Frame> Session::latest() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->latest;
}

Status Session::status() const { return latest()->status; }

Scene Session::scene() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->scene_copy;
}

void Session::read_history(History& h) const {
  std::lock_guard lock(impl_->mutex);
  const History& src = impl_->history;
  if (h.generation != src.generation || h.points.size() > src.points.size()) {
    h = src;
    return;
  }
  h.points.insert(h.points.end(), src.points.begin() + static_cast<std::ptrdiff_t>(h.points.size()),
                  src.points.end());
}

}  // namespace flotsam::session
