// `flotsam sweep`: the runs of a parameter sweep as child processes, a pool of
// them at once, a progress line, and the collected table (sweep_command.hpp).
#include "sweep_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "progress.hpp"
#include "rao_command.hpp"
#include "scene/case_file.hpp"
#include "sweep_plan.hpp"

extern char** environ;

namespace flotsam::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---- Options -------------------------------------------------------------

CLI::App* add_sweep_subcommand(CLI::App& app, SweepOptions& options) {
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a case over every combination of swept keys, several runs at once, into one table");
  sweep->add_option("CASE", options.case_path, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  sweep->add_option("--set", options.sets,
                    "A swept key: KEY=a:b:n (n values from a to b), KEY=v1,v2,... or KEY=VALUE (all runs)")
      ->type_name("KEY=SPEC")
      ->allow_extra_args(false)
      ->required();
  sweep->add_option("-o,--out", options.out_dir, "Output directory (default: out/<case name>-sweep)")
      ->type_name("OUTDIR");
  sweep->add_option("--collect", options.collect,
                    "A summary.json value to tabulate, by dotted path (bodies.buoy.mean_power, "
                    "bodies.buoy.position.1); repeatable")
      ->type_name("PATH")
      ->allow_extra_args(false);
  sweep->add_option("--jobs", options.jobs, "Runs at once (default: cores / threads)")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  sweep->add_option("--threads", options.threads, "OpenMP threads of each run (default 1)")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  sweep->add_option("--rao", options.rao,
                    "Then the response amplitude operator of BODY's DOF (default y) and its capture width: "
                    "rao.csv and plots in OUTDIR (see flotsam rao)")
      ->type_name("BODY[:DOF]");
  sweep->add_flag("--png", options.png, "Keep each run's PNG frames (default: --no-png)");
  sweep->add_flag("-q,--quiet", options.quiet, "No progress line on stderr");
  return sweep;
}

namespace {

// ---- One run as a child process ------------------------------------------

// A run of the sweep and, once started, its process
struct RunSlot {
  SweepRun plan;
  fs::path dir;
  pid_t pid = -1;
  bool started = false;
  bool finished = false;
  int exit_code = -1;  // the child's exit status, 128 + signal if killed
};

std::string run_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run_%03zu", index);
  return buf;
}

// The executable that runs each case: --flotsam-exe in tests, else this one
std::string self_executable(const SweepOptions& options) {
  if (!options.flotsam_exe.empty()) return options.flotsam_exe;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the flotsam executable (/proc/self/exe): " + ec.message());
  return self.string();
}

// `flotsam run CASE -o DIR --set ... --threads T --quiet [--no-png]`, its
// output into DIR/log.txt; returns the child's pid
pid_t spawn_run(const std::string& exe, const SweepOptions& options, const std::vector<std::string>& fixed,
                const RunSlot& slot) {
  std::vector<std::string> args = {exe, "run", options.case_path, "-o", slot.dir.string(), "--threads",
                                   std::to_string(options.threads), "--quiet"};
  if (!options.png) args.push_back("--no-png");
  for (const std::vector<std::string>* list : {&fixed, &slot.plan.overrides})
    for (const std::string& o : *list) {
      args.push_back("--set");
      args.push_back(o);
    }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log_path = (slot.dir / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  return pid;
}

// The exit code of a reaped child: its status, or 128 + the signal that killed it
int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// ---- The table -----------------------------------------------------------

// A CSV cell: quoted when it holds a comma, a quote or a line break
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The value at a dotted path in a summary ("" when absent); array elements by index
std::string json_at(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->is_object()) {
      const auto it = node->find(part);
      if (it == node->end()) return "";
      node = &*it;
    } else if (node->is_array()) {
      std::size_t i = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), i);
      if (ec != std::errc() || end != part.data() + part.size() || i >= node->size()) return "";
      node = &(*node)[i];
    } else {
      return "";
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (node->is_number()) return format_sweep_number(node->get<double>());
  if (node->is_string()) return node->get<std::string>();
  if (node->is_boolean()) return node->get<bool>() ? "true" : "false";
  return node->dump();
}

std::optional<nlohmann::json> read_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// sweep.csv, rewritten whole (then renamed over the old one) after each run ends
void write_table(const fs::path& out_dir, const std::vector<SweepAxis>& axes, const std::vector<RunSlot>& slots,
                 const std::vector<std::string>& collect) {
  std::ostringstream csv;
  csv << "run";
  for (const SweepAxis& a : axes) csv << ',' << csv_cell(a.key);
  csv << ",status,exit_code,steps,sim_time,wall_s";
  for (const std::string& c : collect) csv << ',' << csv_cell(c);
  csv << '\n';
  for (const RunSlot& s : slots) {
    csv << run_name(s.plan.index);
    for (const std::string& v : s.plan.values) csv << ',' << csv_cell(v);
    const std::optional<nlohmann::json> summary = s.started ? read_summary(s.dir) : std::nullopt;
    const std::string status = !s.started ? "pending"
                               : !s.finished ? "running"
                               : summary ? json_at(*summary, "status")
                                         : "failed";
    csv << ',' << csv_cell(status) << ',' << (s.finished ? std::to_string(s.exit_code) : "");
    for (const char* key : {"steps", "sim_time", "wall_s"})
      csv << ',' << (summary ? csv_cell(json_at(*summary, key)) : "");
    for (const std::string& c : collect) csv << ',' << (summary ? csv_cell(json_at(*summary, c)) : "");
    csv << '\n';
  }
  const fs::path path = out_dir / "sweep.csv", tmp = out_dir / "sweep.csv.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << csv.str();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

// --rao BODY[:DOF] names a body of the case and a degree of freedom, and the
// case makes regular waves; else the reason, before any run starts
bool rao_request_fits(const std::string& request, const Scene& scene, std::ostream& log) {
  const std::size_t colon = request.find(':');
  const std::string body = request.substr(0, colon);
  const std::string dof = colon == std::string::npos ? "y" : request.substr(colon + 1);
  const std::vector<std::string> dofs = scene.dimension() == 3
                                            ? std::vector<std::string>{"x", "y", "z", "roll", "pitch", "yaw"}
                                            : std::vector<std::string>{"x", "y", "angle"};
  std::string names;
  bool found = false;
  for (const BodySpec& b : scene.bodies) {
    found = found || b.name == body;
    names += (names.empty() ? "" : ", ") + b.name;
  }
  if (!found) {
    log << "flotsam sweep: --rao " << request << ": the case has no body '" << body << "'"
        << (names.empty() ? std::string(" (it has no bodies)") : " (it has " + names + ")") << '\n';
    return false;
  }
  if (std::find(dofs.begin(), dofs.end(), dof) == dofs.end()) {
    std::string list;
    for (const std::string& d : dofs) list += (list.empty() ? "" : ", ") + d;
    log << "flotsam sweep: --rao " << request << ": '" << dof << "' is not a degree of freedom in "
        << scene.dimension() << "D (" << list << ")\n";
    return false;
  }
  if (scene.paddles.empty() || !scene.paddles[0].period || !scene.paddles[0].wave_height) {
    log << "flotsam sweep: --rao needs a paddle making regular waves (wave_height and period)\n";
    return false;
  }
  return true;
}

// sweep.json: what the sweep ran (the case's text as it was, the fixed and the
// swept keys), so that `flotsam rao` rebuilds each run's case from the folder alone
void write_plan(const fs::path& out_dir, const SweepOptions& options, const std::vector<SweepAxis>& axes,
                const std::vector<std::string>& fixed) {
  std::ifstream in(options.case_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::ordered_json j;
  j["case"] = fs::absolute(options.case_path).string();
  j["case_text"] = text.str();
  j["fixed"] = fixed;
  j["axes"] = nlohmann::ordered_json::array();
  for (const SweepAxis& a : axes) j["axes"].push_back({{"key", a.key}, {"values", a.values}});
  j["threads"] = options.threads;
  std::ofstream out(out_dir / "sweep.json", std::ios::binary | std::ios::trunc);
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + (out_dir / "sweep.json").string());
}

// "sweep: 3/12 done (1 not ok), 2 running  elapsed 1m02s  ETA 3m10s"
std::string progress_line(std::size_t done, std::size_t not_ok, std::size_t running, std::size_t total,
                          double elapsed_s) {
  std::ostringstream line;
  line << "sweep: " << done << '/' << total << " done";
  if (not_ok > 0) line << " (" << not_ok << " not ok)";
  line << ", " << running << " running  elapsed " << format_duration(elapsed_s);
  if (done > 0 && done < total)
    line << "  ETA " << format_duration(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done));
  return line.str();
}

}  // namespace

// ---- The sweep -------------------------------------------------------------

int sweep_command(const SweepOptions& options, std::ostream& log, bool log_is_tty, const StopCheck& stop) {
  // Axes: a spec with one value is a fixed override, the others are swept
  std::vector<SweepAxis> axes;
  std::vector<std::string> fixed;
  try {
    for (const std::string& s : options.sets) {
      SweepAxis a = parse_sweep_axis(s);
      if (a.values.size() == 1 && s.find(':') == std::string::npos) fixed.push_back(a.key + "=" + a.values[0]);
      else axes.push_back(std::move(a));
    }
  } catch (const SweepSpecError& e) {
    log << "flotsam sweep: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (axes.empty()) {
    log << "flotsam sweep: nothing is swept: give at least one --set KEY=a:b:n or KEY=v1,v2,...\n";
    return kExitBadInput;
  }
  const std::vector<SweepRun> plan = expand_sweep(axes);

  // Every combination must load before any run starts (a bad key or value is exit 1 now)
  for (const SweepRun& r : plan) {
    std::vector<std::string> overrides = fixed;
    overrides.insert(overrides.end(), r.overrides.begin(), r.overrides.end());
    try {
      const Scene scene = load_case_file(options.case_path, overrides);
      if (!options.rao.empty() && r.index == 0 && !rao_request_fits(options.rao, scene, log)) return kExitBadInput;
    } catch (const CaseError& e) {
      log << e.what() << "\nflotsam sweep: " << run_name(r.index) << " (";
      for (std::size_t i = 0; i < r.overrides.size(); ++i) log << (i ? ", " : "") << r.overrides[i];
      log << ") is not a valid case; no run started\n";
      return kExitBadInput;
    }
  }

  // Output folder: one sub-folder per run
  const fs::path out_dir =
      options.out_dir.empty() ? fs::path("out") / (fs::path(options.case_path).stem().string() + "-sweep")
                              : fs::path(options.out_dir);
  std::vector<RunSlot> slots(plan.size());
  try {
    fs::create_directories(out_dir);
    for (std::size_t i = 0; i < plan.size(); ++i) {
      slots[i].plan = plan[i];
      slots[i].dir = out_dir / run_name(i);
      fs::create_directories(slots[i].dir);
    }
  } catch (const fs::filesystem_error& e) {
    log << "flotsam sweep: cannot create the output folders under " << out_dir.string() << ": "
        << e.code().message() << '\n';
    return kExitBadInput;
  }
  const std::string exe = self_executable(options);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs)
                                            : std::max<std::size_t>(1, cores / static_cast<unsigned>(options.threads));
  if (!options.quiet)
    log << "flotsam sweep: " << plan.size() << " runs of " << options.case_path << ", " << jobs << " at once, "
        << options.threads << " thread" << (options.threads == 1 ? "" : "s") << " each, into " << out_dir.string()
        << '\n';
  write_plan(out_dir, options, axes, fixed);
  write_table(out_dir, axes, slots, options.collect);

  // The pool: start runs while slots are free, reap them as they end
  const Clock::time_point t0 = Clock::now();
  std::size_t next = 0, running = 0, done = 0, not_ok = 0;
  int stopped_by = 0;
  double last_line = -1.0;
  std::map<pid_t, std::size_t> by_pid;
  while (done < slots.size()) {
    if (!stopped_by && stop) {
      if (const int sig = stop()) {
        // Stop: no new runs; the running ones get the signal and close their output
        stopped_by = sig;
        for (const auto& [pid, i] : by_pid) kill(pid, sig);
        if (!options.quiet) log << (log_is_tty ? "\n" : "") << "flotsam sweep: " << signal_label(sig)
                                << ": stopping " << running << " running run(s)\n";
      }
    }
    while (!stopped_by && running < jobs && next < slots.size()) {
      RunSlot& s = slots[next++];
      s.pid = spawn_run(exe, options, fixed, s);
      s.started = true;
      by_pid[s.pid] = s.plan.index;
      ++running;
    }
    if (stopped_by && running == 0) break;
    // Reap whatever has ended; otherwise wait a little
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && by_pid.count(pid)) {
      RunSlot& s = slots[by_pid[pid]];
      by_pid.erase(pid);
      s.finished = true;
      s.exit_code = exit_code_of(status);
      --running;
      ++done;
      if (s.exit_code != kExitOk) ++not_ok;
      write_table(out_dir, axes, slots, options.collect);
      if (!options.quiet && !log_is_tty && s.exit_code != kExitOk)
        log << "flotsam sweep: " << run_name(s.plan.index) << " ended with exit code " << s.exit_code << " (see "
            << (s.dir / "log.txt").string() << ")\n";
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    // Progress: redrawn on a TTY, a line per finished run otherwise
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!options.quiet && (log_is_tty ? elapsed - last_line >= 0.5 : pid > 0)) {
      log << (log_is_tty ? "\r" : "") << progress_line(done, not_ok, running, slots.size(), elapsed)
          << (log_is_tty ? "\x1b[K" : "\n") << std::flush;
      last_line = elapsed;
    }
  }
  write_table(out_dir, axes, slots, options.collect);
  if (!options.quiet) {
    if (log_is_tty) log << '\n';
    log << "flotsam sweep: " << done << " of " << slots.size() << " runs ended, " << (done - not_ok) << " ok; table in "
        << (out_dir / "sweep.csv").string() << '\n';
  }
  if (stopped_by) return kExitInterrupted + stopped_by;
  if (not_ok != 0 || done != slots.size()) return kExitDiverged;
  // The response curves, when asked for
  if (!options.rao.empty()) {
    RaoOptions rao;
    rao.sweep_dir = out_dir.string();
    const std::size_t colon = options.rao.find(':');
    rao.body = options.rao.substr(0, colon);
    if (colon != std::string::npos) rao.dof = options.rao.substr(colon + 1);
    return rao_command(rao, log);
  }
  return kExitOk;
}

}  // namespace flotsam::cli
