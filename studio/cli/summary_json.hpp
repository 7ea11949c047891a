// summary.json of a run: the contract keys of design.md, in that order, then
// extras. Rewritten atomically (temp file + rename) so a killed run leaves a
// readable one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "sim/snapshot.hpp"

#include <nlohmann/json.hpp>

namespace flotsam::cli {

enum class RunStatus { running, ok, diverged, interrupted };
const char* status_name(RunStatus s);  // "running" | "ok" | "diverged" | "interrupted"

// Everything summary.json says. Contract fields first, extras after.
struct RunSummary {
  // Contract (design.md)
  std::string case_name;
  RunStatus status = RunStatus::running;
  std::int64_t steps = 0;
  double sim_time = 0.0;             // s
  double wall_s = 0.0;               // wall time of the time loop, s
  int threads = 1;
  std::size_t fluid = 0;             // particle counts at the time of writing
  std::size_t boundary = 0;          // wall particles
  std::size_t body = 0;
  double particle_steps_per_s = 0.0;
  std::vector<BodyFrame> bodies;    // at the time of writing: position, angle, velocity
  int dimension = 2;                 // the run's: 3D bodies have [x, y, z] and orientation [roll, pitch, yaw] deg
  // Extras
  std::string reason;                // why the run diverged or stopped (only written then)
  std::size_t removed = 0;           // particles that left the domain
  double end_time = 0.0;             // s
  std::size_t frames = 0;            // output frames written
  double setup_s = 0.0;              // wall time of load + compile, s
  double output_s = 0.0;             // wall time of the time loop spent writing frames (snapshot, writers, summary), s
  std::vector<std::string> stages;   // the step pipeline
  std::string flotsam_version;
  NumericsChoice numerics;           // the kind of scene the numerical defaults followed, what they set
};

// The JSON object, keys in contract order.
nlohmann::ordered_json summary_to_json(const RunSummary& s);

// Write `path` via `path.tmp` + rename. Throws std::runtime_error on failure.
void write_summary(const std::filesystem::path& path, const RunSummary& s);

}  // namespace flotsam::cli
