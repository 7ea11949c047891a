// summary.json: build the ordered object and write it atomically.
#include "summary_json.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace flotsam::cli {

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::running: return "running";
    case RunStatus::ok: return "ok";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
  }
  return "running";
}

namespace {
// JSON has no inf/NaN (nlohmann would write null): keep numbers numbers.
double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }
}  // namespace

nlohmann::ordered_json summary_to_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  // Contract keys, in the order design.md lists them
  j["case"] = s.case_name;
  j["status"] = status_name(s.status);
  j["steps"] = s.steps;
  j["sim_time"] = finite_or_zero(s.sim_time);
  j["wall_s"] = finite_or_zero(s.wall_s);
  j["threads"] = s.threads;
  j["particles"] = {{"fluid", s.fluid}, {"boundary", s.boundary}, {"body", s.body}};
  j["particle_steps_per_s"] = finite_or_zero(s.particle_steps_per_s);
  j["bodies"] = nlohmann::ordered_json::object();
  for (const BodyFrame& b : s.bodies) {
    if (s.dimension == 3) {
      j["bodies"][b.name] = {
          {"position", {finite_or_zero(b.x), finite_or_zero(b.y), finite_or_zero(b.z)}},
          {"orientation", {finite_or_zero(b.roll), finite_or_zero(b.pitch), finite_or_zero(b.yaw)}},
          {"velocity", {finite_or_zero(b.vx), finite_or_zero(b.vy), finite_or_zero(b.vz)}}};
    } else {
      j["bodies"][b.name] = {{"position", {finite_or_zero(b.x), finite_or_zero(b.y)}},
                             {"angle", finite_or_zero(b.angle)},
                             {"velocity", {finite_or_zero(b.vx), finite_or_zero(b.vy)}}};
    }
    // A body with a PTO: its mean power and energy over the window (so far), and the window
    if (!b.has_pto) continue;
    j["bodies"][b.name]["mean_power"] = finite_or_zero(b.pto_mean_power);
    j["bodies"][b.name]["energy"] = finite_or_zero(b.pto_energy);
    j["bodies"][b.name]["pto_window"] = {finite_or_zero(b.pto_window_from), finite_or_zero(b.pto_window_to)};
  }
  // Extras, after the contract
  if (s.status == RunStatus::diverged || s.status == RunStatus::interrupted) j["reason"] = s.reason;
  j["removed"] = s.removed;
  j["end_time"] = finite_or_zero(s.end_time);
  j["frames"] = s.frames;
  j["setup_s"] = finite_or_zero(s.setup_s);
  j["output_s"] = finite_or_zero(s.output_s);
  j["stages"] = s.stages;
  j["flotsam_version"] = s.flotsam_version;
  // The numerical defaults: the scene's kind, why, and each key they set (TOML strings as strings)
  nlohmann::ordered_json applied = nlohmann::ordered_json::object();
  for (const auto& [key, text] : s.numerics.applied) {
    if (!text.empty() && text.front() == '"') applied[key] = text.substr(1, text.size() - 2);
    else applied[key] = std::stod(text);
  }
  j["numerics"] = {{"profile", s.numerics.profile}, {"reason", s.numerics.reason}, {"applied", applied}};
  return j;
}

void write_summary(const std::filesystem::path& path, const RunSummary& s) {
  // Write the whole file next to the target, then rename over it (atomic on POSIX)
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << summary_to_json(s).dump(2) << '\n';
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() +
                                   ": " + ec.message());
}

}  // namespace flotsam::cli
