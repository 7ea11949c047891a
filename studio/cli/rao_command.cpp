// `flotsam rao`: response amplitude and capture width from a sweep's runs
// (rao_command.hpp).
#include "rao_command.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "measure/response_amplitude.hpp"
#include "scene/case_file.hpp"
#include "sweep_plan.hpp"
#include "waves/airy_energy_flux.hpp"

#ifndef FLOTSAM_SCRIPTS_DIR
#define FLOTSAM_SCRIPTS_DIR "scripts"
#endif

namespace flotsam::cli {

namespace fs = std::filesystem;

CLI::App* add_rao_subcommand(CLI::App& app, RaoOptions& options) {
  CLI::App* rao = app.add_subcommand(
      "rao", "Response amplitude operator and capture width against wave period, from a `flotsam sweep` folder");
  rao->add_option("SWEEP_DIR", options.sweep_dir, "Folder a `flotsam sweep` wrote (sweep.json, sweep.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  rao->add_option("--body", options.body, "The body whose response is read")->required();
  rao->add_option("--dof", options.dof, "Its degree of freedom, a bodies.csv column (default y: heave in 2D)")
      ->check(CLI::IsMember({"x", "y", "z", "angle", "roll", "pitch", "yaw"}));
  rao->add_option("--from", options.from, "Window start, s (default: half the run)")->check(CLI::NonNegativeNumber);
  rao->add_option("--to", options.to, "Window end, s (default: the run's end)")->check(CLI::NonNegativeNumber);
  rao->add_option("-o,--out", options.out_dir, "Folder for rao.csv and the plots (default: SWEEP_DIR)")
      ->type_name("DIR");
  rao->add_flag("!--no-plot", options.plot, "Write rao.csv only, no PNG plots");
  return rao;
}

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One CSV line into cells (the writers here never quote)
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// A body's record of one bodies.csv column
WaveRecord body_record(const fs::path& csv_path, const std::string& body, const std::string& column) {
  std::ifstream in(csv_path);
  if (!in) throw BadInput("cannot read " + csv_path.string());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv(line);
  const auto col = std::find(header.begin(), header.end(), column);
  if (col == header.end()) throw BadInput(csv_path.string() + " has no column '" + column + "'");
  const std::size_t c = static_cast<std::size_t>(col - header.begin());
  WaveRecord r;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() <= c || cells.size() < 2) continue;
    if (cells[1] != body) {
      if (std::find(names.begin(), names.end(), cells[1]) == names.end()) names.push_back(cells[1]);
      continue;
    }
    r.time.push_back(std::stod(cells[0]));
    r.elevation.push_back(std::stod(cells[c]));
  }
  if (r.time.empty()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw BadInput(csv_path.string() + " has no body '" + body + "'" +
                   (list.empty() ? std::string(" (it has no bodies)") : " (it has " + list + ")"));
  }
  return r;
}

// One line of rao.csv
struct RaoRow {
  std::string run;
  double period = 0.0, height = 0.0, amplitude = 0.0, rao = 0.0, phase_deg = 0.0;
  double window_from = 0.0, window_to = 0.0;
  std::optional<double> mean_power, energy_flux, capture;  // W/m or W; W/m; - (2D) or m (3D)
};

std::string cell(std::optional<double> v) { return v && std::isfinite(*v) ? format_sweep_number(*v) : ""; }

// plot_csv.py (stdlib Python + ImageMagick) draws one column against the period
bool plot(const fs::path& csv, const fs::path& png, const std::string& column, const std::string& title,
          const std::string& ylabel, std::ostream& log) {
  const std::string script = std::string(FLOTSAM_SCRIPTS_DIR) + "/plot_csv.py";
  if (!fs::exists(script)) {
    log << "flotsam rao: no plot (" << script << " not found); rao.csv is written\n";
    return false;
  }
  const auto q = [](const std::string& s) {
    std::string out = "'";
    for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
  };
  const std::string cmd = "/usr/bin/python3 " + q(script) + " " + q(png.string()) + " --title " + q(title) +
                          " --xlabel 'wave period T (s)' --ylabel " + q(ylabel) + " " +
                          q(csv.string() + ":period:" + column + ":" + column + "+") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) log << "flotsam rao: the plot " << png.string() << " failed (exit " << WEXITSTATUS(rc) << ")\n";
  return rc == 0;
}

}  // namespace

int rao_command(const RaoOptions& options, std::ostream& log) {
  const fs::path dir(options.sweep_dir);
  try {
    // The sweep: its case text, fixed keys and axes
    std::ifstream plan_in(dir / "sweep.json");
    if (!plan_in) throw BadInput(dir.string() + " has no sweep.json: run `flotsam sweep` into it first");
    const nlohmann::json plan = nlohmann::json::parse(plan_in);
    const std::string case_text = plan.at("case_text").get<std::string>();
    const std::string case_name = plan.at("case").get<std::string>();
    const std::vector<std::string> fixed = plan.at("fixed").get<std::vector<std::string>>();
    std::vector<std::string> keys;
    for (const auto& a : plan.at("axes")) keys.push_back(a.at("key").get<std::string>());

    // Its runs, from sweep.csv: the swept values and the status of each
    std::ifstream table(dir / "sweep.csv");
    std::string line;
    if (!table || !std::getline(table, line)) throw BadInput(dir.string() + " has no sweep.csv");
    const std::vector<std::string> header = split_csv(line);
    const auto status_col = std::find(header.begin(), header.end(), "status");
    if (status_col == header.end() || header.size() < keys.size() + 1)
      throw BadInput((dir / "sweep.csv").string() + " is not a sweep table");
    std::vector<RaoRow> rows;
    int dimension = 2;
    while (std::getline(table, line)) {
      const std::vector<std::string> cells = split_csv(line);
      if (cells.size() < header.size()) continue;
      const std::string& run = cells[0];
      if (cells[static_cast<std::size_t>(status_col - header.begin())] != "ok") {
        log << "flotsam rao: " << run << " left out (its status is not ok)\n";
        continue;
      }
      // The run's case, rebuilt as the sweep made it
      std::vector<std::string> overrides = fixed;
      for (std::size_t k = 0; k < keys.size(); ++k) overrides.push_back(keys[k] + "=" + cells[k + 1]);
      const Scene scene = load_case_string(case_text, case_name, overrides);
      dimension = scene.dimension();
      if (scene.paddles.empty() || !scene.paddles[0].period || !scene.paddles[0].wave_height)
        throw BadInput(case_name + ": `flotsam rao` needs a paddle making regular waves (wave_height, period)");
      RaoRow row;
      row.run = run;
      row.period = *scene.paddles[0].period;
      row.height = *scene.paddles[0].wave_height;
      // The response over the window
      const WaveRecord rec = body_record(dir / run / "bodies.csv", options.body, options.dof);
      const double end = rec.time.back();
      const double from = options.from >= 0.0 ? options.from : 0.5 * end;
      const double to = options.to >= 0.0 ? options.to : end;
      const ResponseAmplitude ra = response_amplitude(rec, row.period, from, to);
      if (ra.periods < 1) {
        log << "flotsam rao: " << run << " left out (no whole period of T = " << row.period << " s in [" << from
            << ", " << to << "] s)\n";
        continue;
      }
      row.amplitude = ra.amplitude;
      row.rao = ra.amplitude / (0.5 * row.height);
      row.phase_deg = ra.phase * 180.0 / M_PI;
      row.window_from = ra.from;
      row.window_to = ra.to;
      // Capture width, when the body's summary has a mean power
      std::ifstream sum_in(dir / run / "summary.json");
      if (sum_in) {
        const nlohmann::json summary = nlohmann::json::parse(sum_in, nullptr, false);
        if (!summary.is_discarded() && summary.contains("bodies") && summary["bodies"].contains(options.body) &&
            summary["bodies"][options.body].contains("mean_power") &&
            summary["bodies"][options.body]["mean_power"].is_number()) {
          const Vec3d& gv = scene.fluid.gravity;
          const double g = std::sqrt(gv[0] * gv[0] + gv[1] * gv[1] + gv[2] * gv[2]);
          row.mean_power = summary["bodies"][options.body]["mean_power"].get<double>();
          row.energy_flux = linear_energy_flux(scene.fluid.density, g, row.height, 2.0 * M_PI / row.period,
                                               scene.tank.water_depth);
          row.capture = *row.mean_power / *row.energy_flux;
        }
      }
      rows.push_back(row);
    }
    if (rows.empty()) throw BadInput("no run in " + dir.string() + " gave a response to read");
    std::sort(rows.begin(), rows.end(), [](const RaoRow& a, const RaoRow& b) { return a.period < b.period; });

    // rao.csv
    const fs::path out_dir = options.out_dir.empty() ? dir : fs::path(options.out_dir);
    fs::create_directories(out_dir);
    const bool has_power = std::any_of(rows.begin(), rows.end(), [](const RaoRow& r) { return r.mean_power; });
    const std::string capture_col = dimension == 2 ? "capture_width_ratio" : "capture_width";
    const fs::path csv_path = out_dir / "rao.csv";
    {
      std::ofstream csv(csv_path, std::ios::binary | std::ios::trunc);
      csv << "run,period,wave_height,amplitude,rao,phase_deg,window_from,window_to";
      if (has_power) csv << ",mean_power,energy_flux," << capture_col;
      csv << '\n';
      for (const RaoRow& r : rows) {
        csv << r.run << ',' << format_sweep_number(r.period) << ',' << format_sweep_number(r.height) << ','
            << format_sweep_number(r.amplitude) << ',' << format_sweep_number(r.rao) << ','
            << format_sweep_number(r.phase_deg) << ',' << format_sweep_number(r.window_from) << ','
            << format_sweep_number(r.window_to);
        if (has_power) csv << ',' << cell(r.mean_power) << ',' << cell(r.energy_flux) << ',' << cell(r.capture);
        csv << '\n';
      }
      if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
    }
    log << "flotsam rao: " << rows.size() << " periods from " << rows.front().period << " to " << rows.back().period
        << " s into " << csv_path.string() << '\n';

    // The plots
    if (options.plot) {
      const bool rotation = options.dof == "angle" || options.dof == "roll" || options.dof == "pitch" ||
                            options.dof == "yaw";
      plot(csv_path, out_dir / "rao.png", "rao", "RAO of " + options.body + " (" + options.dof + ")",
           rotation ? "amplitude / (H/2) (rad/m)" : "amplitude / (H/2) (m/m)", log);
      if (std::all_of(rows.begin(), rows.end(), [](const RaoRow& r) { return r.capture.has_value(); }))
        plot(csv_path, out_dir / "capture_width.png", capture_col, "Capture width of " + options.body,
             dimension == 2 ? "P / J (-)" : "P / J (m)", log);
    }
    return kExitOk;
  } catch (const BadInput& e) {
    log << "flotsam rao: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const CaseError& e) {
    log << e.what() << '\n';
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {
    log << "flotsam rao: " << (dir / "sweep.json").string() << " is not readable: " << e.what() << '\n';
    return kExitBadInput;
  }
}

}  // namespace flotsam::cli
