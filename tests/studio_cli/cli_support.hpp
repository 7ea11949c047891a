// Shared by the end-to-end tests of the flotsam binary: run it in a folder,
// capture its output and exit code; a fresh folder per test.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace cli_test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Single-quoted for the shell (built with += : g++ 12 -Wrestrict misfires on "'" + s + "'")
// A CSV file as rows of cells, split at every comma (for the tests' own
// tables, which never quote a cell); a trailing comma keeps its empty cell
inline std::vector<std::vector<std::string>> read_csv_rows(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

inline std::string quoted(const std::filesystem::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

// A fresh directory per test: TempDir/PREFIX_SUITE_NAME_TREE, TREE a hash of
// the source tree's path, so that two checkouts (worktrees, a CI clone) running
// the same test at once do not empty each other's folder mid-run
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  char tree[17];
  std::snprintf(tree, sizeof tree, "%016zx", std::hash<std::string>{}(FLOTSAM_SOURCE_DIR));
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    (prefix + "_" + info->test_suite_name() + "_" + info->name() + "_" + tree);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Run `EXE ARGS` in `cwd`, capturing stdout, stderr and the exit code
inline CliResult run_in(const std::string& exe, const std::string& args, const std::filesystem::path& cwd) {
  const std::string cmd = "cd " + quoted(cwd) + " && " + quoted(std::filesystem::path(exe)) + " " + args + " >" +
                          quoted(cwd / "stdout.txt") + " 2>" + quoted(cwd / "stderr.txt");
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(cwd / "stdout.txt");
  r.err = slurp(cwd / "stderr.txt");
  return r;
}

// Start `EXE ARGS...` in `cwd` as a child process (not through a shell, so it
// gets signals as they are sent), OMP_NUM_THREADS=1, stdout and stderr into
// cwd/stdout.txt and cwd/stderr.txt. Returns its pid (-1 when fork fails).
inline pid_t spawn_in(const std::string& exe, const std::vector<std::string>& args,
                      const std::filesystem::path& cwd) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // The child: only async-signal-safe calls until exec
  if (chdir(cwd.c_str()) != 0) _exit(127);
  const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(127);
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  setenv("OMP_NUM_THREADS", "1", 1);
  execv(exe.c_str(), argv.data());
  _exit(127);
}

// Wait for a child: its exit code, or 128 + the signal that killed it
inline int wait_exit_code(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A small dam break: 150 water particles, 4 frames (end_time 0.15, output_interval 0.05)
inline constexpr const char* kTinyDam = R"([case]
name = "tiny-dam"
end_time = 0.15
output_interval = 0.05

[fluid]
spacing = 0.02

[tank]
size = [0.6, 0.4]
water_depth = 0.0

[[water]]
min = [0.0, 0.0]
max = [0.2, 0.3]
)";

// A box dropped beside the tiny dam's water (append to kTinyDam)
inline constexpr const char* kDroppedBox = R"(
[[body]]
name = "box"
shape = { type = "box", size = [0.1, 0.08] }
position = [0.45, 0.25]
density = 600.0
)";

// kTinyDam with its end time and output interval replaced
inline std::string tiny_dam(const std::string& end_time, const std::string& output_interval = "0.05") {
  std::string text = kTinyDam;
  text.replace(text.find("0.15"), 4, end_time);
  text.replace(text.find("0.05"), 4, output_interval);
  return text;
}

// DIR/case.toml run whole (to its end_time, END, into DIR/whole) and in two
// parts (to HALF into DIR/part, then --restart from its run.h5 to END), each
// with `options`; each run must end with exit 0 (gtest failures otherwise).
inline void run_whole_and_restarted(const std::string& exe, const std::filesystem::path& dir, const std::string& half,
                                    const std::string& end, const std::string& options) {
  auto r = run_in(exe, "run case.toml -o whole" + options, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_in(exe, "run case.toml -o part --set case.end_time=" + half + options, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_in(exe, "run --restart part/run.h5 --set case.end_time=" + end + options, dir);
  ASSERT_EQ(r.code, 0) << r.err;
}

}  // namespace cli_test
