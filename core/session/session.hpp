// Session: one simulation in a worker thread. The front end (studio, or a
// CLI) sends commands (start, pause, step, reset, set a parameter, replace
// the scene) and reads the latest published Frame: a snapshot with the run's
// status. Commands never wait for a step; reading the latest frame takes a
// mutex only for the exchange of a pointer (a double buffer: the worker fills
// a new frame while the front end reads the one published before).
//
// Live steering (no restart): fluid.cfl, fluid.viscosity.alpha,
// fluid.viscosity.nu (laminar_sps), case.output_interval, case.end_time, and
// a paddle's wave height and period (paddle.N.wave_height, paddle.N.period,
// N from 0: the paddle glides to the new waves with its phase, position and
// velocity continuous, sim/steer.hpp). Any other key (geometry, spacing, ...)
// is applied to the scene, which is recompiled: the run restarts from t = 0
// of the edited scene.
//
// No GUI code, no globals: two sessions run side by side.
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"
#include "measure/body_outline.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {
struct Model;
}

namespace flotsam::session {

enum class RunState {
  empty,     // no scene compiled (a compile error: see Status::message)
  paused,    // compiled, not stepping (also at t = 0 after start-up or reset)
  running,   // stepping in the worker
  finished,  // reached the end time
  diverged,  // the last step diverged: Status::message says why
};
const char* run_state_name(RunState s);

// Constants of the compiled run a viewer needs (ranges, view).
struct RunConstants {
  std::string case_name;
  double spacing = 0.0;          // m
  double rest_density = 1000.0;  // kg/m^3
  double sound_speed = 0.0;      // c0, m/s
  double eos_stiffness = 0.0;    // B, Pa
  double eos_gamma = 7.0;
  double gravity = 9.81;         // |g|, m/s^2
  double water_height = 0.0;     // max - min fluid y (3D: z) at t = 0, m
  std::array<double, 2> view_min{0.0, 0.0};  // particles at t = 0 plus a fifth of
  std::array<double, 2> view_max{1.0, 1.0};  //   their height above (splashes), m
  std::size_t fluid = 0, wall = 0, body = 0;  // particles at t = 0
};

// A paddle's waves as steered (the case's values until then).
struct PaddleWaves {
  double wave_height = 0.0;  // m
  double period = 0.0;       // s
  bool steerable = true;     // false: an irregular sea (waves = {...}), not steered
};

struct Status {
  RunState state = RunState::empty;
  double time = 0.0;             // s
  std::int64_t steps = 0;
  double dt = 0.0;               // last time step, s
  double end_time = 0.0;         // s (steerable)
  double output_interval = 0.0;  // s (steerable)
  double cfl = 0.0;              // (steerable)
  double alpha = 0.0;            // artificial viscosity (steerable)
  double nu = 0.0;               // laminar viscosity, m^2/s (steerable)
  std::vector<PaddleWaves> paddles;  // [paddles] (steerable)
  double particle_steps_per_s = 0.0;  // while running
  bool recording = false;        // an OutputSink is receiving the output frames
  std::size_t frames_recorded = 0;  // frames the current (or last) recording received
  std::uint64_t generation = 0;  // +1 at every compile (start-up, reset, scene change)
  std::uint64_t commands_done = 0;    // commands the worker has processed
  std::string message;           // compile error, divergence reason or refused command
};

// What the front end reads: the latest snapshot and the status when it was taken.
struct Frame {
  Snapshot snapshot;
  // The pressure along each body's outline in this frame (measure/body_outline.hpp),
  // [bodies] as in snapshot.bodies; empty in 3D.
  std::vector<std::vector<OutlineSample>> outlines;
  Status status;
  std::shared_ptr<const RunConstants> constants;  // of this frame's generation
  std::uint64_t serial = 0;      // +1 at every publication
};

// One point of the time series (at every output time).
struct SeriesPoint {
  double time = 0.0;
  std::vector<BodyFrame> bodies;  // [bodies, then paddles] as in the snapshot
  std::vector<double> gauges;     // [gauges] elevation above each gauge's own reading at t = 0, m
  std::vector<double> probes;     // [probes] pressure, Pa (NaN in the air)
};
struct History {
  std::uint64_t generation = 0;
  std::vector<SeriesPoint> points;
};

// Receives a run's output frames in the worker thread, e.g. to record them
// (the studio's run.h5; core/session knows no HDF5). begin() gets the frame
// of the state when recording starts, frame() each output time after it,
// finish() the end: "ok" (the end time), "diverged", or "interrupted" (the
// recording was stopped, or the run restarted, before the end time). A sink
// that throws is dropped, with its message in Status::message.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void begin(const Model& model, const Scene& scene, const Snapshot& first) = 0;
  virtual void frame(const Snapshot& snapshot) = 0;
  virtual void finish(std::string_view status) = 0;
};

struct SessionOptions {
  // Publish a frame while running at least this often (wall time, s), beside
  // every output time.
  double publish_interval_s = 1.0 / 30.0;
  // Start stepping as soon as the scene has compiled.
  bool autostart = false;
};

// True for the keys set_parameter changes without a restart.
bool is_live_parameter(std::string_view key);
// The paddle a live paddle key steers ("paddle.1.period", "paddle[1].period": 1), if it is one.
std::optional<std::size_t> steered_paddle(std::string_view key);

class Session {
 public:
  explicit Session(Scene scene, SessionOptions options = {});
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();  // stops the worker (after the step it is in) and joins it

  // Commands: queued, processed by the worker in order, between steps.
  void start();
  void pause();
  void step(int steps = 1);        // this many time steps, then paused
  void reset();                    // recompile the current scene: back to t = 0, paused
  // Dotted key as in `flotsam run --set` ("fluid.cfl", "body.wedge.mass"), VALUE as TOML.
  // Live keys change the running model; others change the scene and restart it.
  // A bad key or value leaves everything as it was and sets Status::message.
  void set_parameter(std::string key, std::string value);
  void replace_scene(Scene scene);  // compile it and start from t = 0, paused
  // Send the output frames to `sink` from the current state on (null: stop
  // recording; the sink before it is finished "interrupted", or "ok" at the
  // end time). A run already finished (or diverged) gives it that one frame
  // and finishes it "ok" ("diverged").
  void record(std::shared_ptr<OutputSink> sink);

  // A future that is ready once every command sent before it has been processed.
  std::future<void> sync();

  // The latest published frame (never null after construction; before the
  // first compile its snapshot is empty and the state `empty`).
  std::shared_ptr<const Frame> latest() const;
  Status status() const;
  // The scene the worker runs (with steered values), as a copy.
  Scene scene() const;
  // Appends the body series points that `h` lacks; replaces `h` when the
  // generation changed (a reset or a new scene).
  void read_history(History& h) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flotsam::session
