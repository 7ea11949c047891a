#include "measure/dam_break_3d.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "measure/reference_header.hpp"
#include "measure/surge_front.hpp"

namespace flotsam {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double DamBreak3dReference::particle_steps_per_s(int threads) const {
  const double steps = static_cast<double>(threads == 1 ? steps_1_thread : steps_2_threads);
  const double wall = threads == 1 ? wall_s_1_thread : wall_s_2_threads;
  return wall > 0 ? static_cast<double>(particles) * steps / wall : kNaN;
}

DamBreak3dReference read_dam_break_3d_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference data " + path);
  DamBreak3dReference r;
  std::string header;  // the '#' lines, joined by spaces
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      header += line.substr(1) + ' ';
      continue;
    }
    std::istringstream s(line);
    DamBreak3dRow row;
    if (!(s >> row.t >> row.front >> row.h[0] >> row.h[1] >> row.h[2]))
      throw std::runtime_error(path + ": a data line needs 5 columns (t, front_x, h1, h2, h3): " + line);
    if (!r.rows.empty() && row.t <= r.rows.back().t) throw std::runtime_error(path + ": times must ascend");
    r.rows.push_back(row);
  }
  if (r.rows.empty()) throw std::runtime_error(path + ": no data lines");
  header = std::regex_replace(header, std::regex(R"(\s+)"), " ");  // one space between words, across lines

  // What the header states (dualsphysics_dambreak3d.txt's wording).
  r.spacing = std::stod(header_match(header, R"(dp [0-9.]+ -> ([0-9.]+))", "the spacing (dp A -> B)", path)[1]);
  r.station_radius_dp = std::stod(header_match(header, R"(within ([0-9.]+) dp)", "the stations' radius", path)[1]);
  const std::smatch st = header_match(header, R"(\(x, y\) = ([^;]*);)", "the stations (x, y) = (...)", path);
  const std::string list = st[1];
  const std::regex pair(R"(\(([0-9.]+), ([0-9.]+)\))");
  int k = 0;
  for (auto it = std::sregex_iterator(list.begin(), list.end(), pair); it != std::sregex_iterator(); ++it, ++k) {
    if (k >= kDamBreak3dStations) throw std::runtime_error(path + ": more than 3 stations");
    r.stations[static_cast<std::size_t>(k)] = {std::stod((*it)[1]), std::stod((*it)[2])};
  }
  if (k != kDamBreak3dStations) throw std::runtime_error(path + ": the header names " + std::to_string(k) + " stations, not 3");
  r.particles = static_cast<long long>(
      header_number(header_match(header, R"(= ([0-9,]+)\.\s+Settings)", "the particle count", path)[1]));
  const std::smatch two = header_match(header, R"(2 threads ([0-9,]+) steps in ([0-9.]+) s)", "the 2-thread run", path);
  r.steps_2_threads = static_cast<long long>(header_number(two[1]));
  r.wall_s_2_threads = std::stod(two[2]);
  r.sim_time_2_threads = std::stod(header_match(header, R"(TimeMax [0-9.]+ -> ([0-9.]+))", "TimeMax", path)[1]);
  const std::smatch one =
      header_match(header, R"(1 thread, first ([0-9.]+) s: ([0-9,]+) steps in ([0-9.]+) s)", "the 1-thread run", path);
  r.sim_time_1_thread = std::stod(one[1]);
  r.steps_1_thread = static_cast<long long>(header_number(one[2]));
  r.wall_s_1_thread = std::stod(one[3]);
  r.peak_rss_mb = std::stod(header_match(header, R"(peak RSS ([0-9.]+) MB)", "the peak RSS", path)[1]);
  return r;
}

DamBreak3dSample measure_dam_break_3d(const Snapshot& snap, double spacing, const DamBreak3dReference& ref,
                                      double datum_x, double datum_z) {
  DamBreak3dSample s;
  s.t = snap.time;
  // The reference's front: every fluid particle counts (a band over any
  // height, no neighbours needed), from the datum.
  s.front = surge_front(snap, spacing,
                        {.floor_y = datum_z, .back_wall_x = datum_x,
                         .band = std::numeric_limits<double>::infinity(), .min_neighbours = 0});
  // The connected sheet on the floor (3 dx band, 2 neighbours): where it
  // differs from the front above, spray leads.
  s.sheet_front = surge_front(snap, spacing, {.floor_y = datum_z, .back_wall_x = datum_x});
  for (std::size_t k = 0; k < s.h.size(); ++k)
    s.h[k] = water_height(snap, spacing, ref.stations[k], {.floor = datum_z, .radius = ref.station_radius_dp * spacing});
  return s;
}

DamBreak3dErrors compare_dam_break_3d(const std::vector<DamBreak3dSample>& samples, const DamBreak3dReference& ref) {
  DamBreak3dErrors e;
  e.wet_time.fill(kNaN);
  e.ref_wet_time.fill(kNaN);
  std::array<double, kDamBreak3dStations> height_sum{};
  double front_sum = 0;
  for (const DamBreak3dSample& s : samples) {
    // The reference row at this time (the run stops at the reference's times).
    const auto row = std::find_if(ref.rows.begin(), ref.rows.end(),
                                  [&](const DamBreak3dRow& r) { return std::abs(r.t - s.t) < 1e-9; });
    if (row == ref.rows.end()) continue;
    if (row->t > 0 && row->front > 0) {
      const double d = std::abs(s.front - row->front) / row->front;
      e.front_max = std::max(e.front_max, d);
      front_sum += d;
      ++e.front_points;
    }
    for (std::size_t k = 0; k < s.h.size(); ++k) {
      if (s.h[k] > 0 && std::isnan(e.wet_time[k])) e.wet_time[k] = s.t;
      if (row->h[k] > 0 && std::isnan(e.ref_wet_time[k])) e.ref_wet_time[k] = row->t;
      if (row->h[k] <= 0) continue;  // dry in the reference: no relative error
      const double d = std::abs(s.h[k] - row->h[k]) / row->h[k];
      e.height_max[k] = std::max(e.height_max[k], d);
      height_sum[k] += d;
      ++e.height_points[k];
    }
  }
  e.front_mean = e.front_points > 0 ? front_sum / e.front_points : kNaN;
  double sum = front_sum;
  int count = e.front_points;
  for (std::size_t k = 0; k < height_sum.size(); ++k) {
    e.height_mean[k] = e.height_points[k] > 0 ? height_sum[k] / e.height_points[k] : kNaN;
    sum += height_sum[k];
    count += e.height_points[k];
  }
  e.mean = count > 0 ? sum / count : kNaN;
  return e;
}

}  // namespace flotsam
