#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/case_file.hpp"

namespace flotsam::validation {
namespace {

// A target may run its validations with one more --set (e.g. the 3D floating
// cases with the automatic speed of sound: body_validation_3d_defaults_tests).
std::vector<std::string> with_target_override(std::vector<std::string> overrides) {
#ifdef FLOTSAM_VALIDATION_EXTRA_OVERRIDE
  overrides.emplace_back(FLOTSAM_VALIDATION_EXTRA_OVERRIDE);
#endif
  return overrides;
}

}  // namespace

Compiled load_case(const std::string& name, const std::vector<std::string>& overrides) {
  const std::string path = std::string(FLOTSAM_SOURCE_DIR) + "/cases/" + name + ".toml";
  return compile(load_case_file(path, with_target_override(overrides)));
}

Compiled load_case_touching_surface(const std::string& name, const std::string& body,
                                    std::vector<std::string> overrides) {
  const std::string path = std::string(FLOTSAM_SOURCE_DIR) + "/cases/" + name + ".toml";
  Scene scene = load_case_file(path, with_target_override(overrides));
  const Compiled first = compile(scene);
  const double surface = first.model.still_water_surface;
  const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(),
                               [&](const BodySpec& b) { return b.name == body; });
  EXPECT_NE(it, scene.bodies.end()) << "no body " << body << " in " << name;
  if (it == scene.bodies.end()) return first;
  std::printf("%s: %s's keel placed at the sampled surface, y = %.4f m (case: %.4f m)\n", name.c_str(), body.c_str(),
              surface, it->position[1]);
  it->position[1] = surface;
  return compile(scene);
}

std::vector<double> sample_times(double interval, double end) {
  std::vector<double> times;
  for (double t = interval; t <= end + 1e-9; t += interval) times.push_back(t);
  return times;
}

void run_to(Compiled& c, const std::vector<double>& times,
            const std::function<void(double, const Snapshot&)>& at) {
  for (double t : times) {
    while (c.state.time < t) {
      const StepResult r = step(c.model, c.state, t);
      ASSERT_TRUE(r.ok) << "diverged: " << r.reason;
    }
    at(t, make_snapshot(c.model, c.state));
  }
}

std::vector<std::pair<double, double>> read_refdata(const std::string& file) {
  std::ifstream in(std::string(FLOTSAM_REFDATA_DIR) + "/" + file);
  EXPECT_TRUE(in) << "cannot open reference data " << file;
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double a = 0, b = 0;
    if (s >> a >> b) rows.emplace_back(a, b);
  }
  return rows;
}

std::string write_csv(const std::string& file, const std::string& header,
                      const std::vector<std::vector<double>>& rows) {
  std::filesystem::create_directories(FLOTSAM_VALIDATION_OUT);
  const std::string path = std::string(FLOTSAM_VALIDATION_OUT) + "/" + file;
  std::ofstream out(path);
  out << header << "\n";
  out.precision(10);
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) out << (k ? "," : "") << r[k];
    out << "\n";
  }
  return path;
}

}  // namespace flotsam::validation
