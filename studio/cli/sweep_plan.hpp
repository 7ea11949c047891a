// The runs of `flotsam sweep`: each `--set KEY=SPEC` is one axis of values,
// and the runs are every combination of them (the first axis varies slowest).
// SPEC is `a:b:n` (n values evenly spaced from a to b, both included), a
// comma list `v1,v2,...` (numbers or words), or one VALUE that every run gets.
// Pure: parsing and expansion only, no files, no processes.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace flotsam::cli {

// One swept key and the text of each value it takes, as `--set KEY=VALUE` gets it.
struct SweepAxis {
  std::string key;                  // dotted case key, e.g. paddle.0.period
  std::vector<std::string> values;  // at least one
};

// One run of the sweep: its index and the overrides that make it.
struct SweepRun {
  std::size_t index = 0;                // 0-based, in expansion order
  std::vector<std::string> values;      // one per axis, the axis' value text
  std::vector<std::string> overrides;   // "KEY=VALUE", one per axis
};

// A malformed `--set` argument; what() names the argument and what was expected.
class SweepSpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parse one `KEY=SPEC` argument into an axis (throws SweepSpecError).
SweepAxis parse_sweep_axis(const std::string& argument);

// Every combination of the axes' values, first axis slowest.
std::vector<SweepRun> expand_sweep(const std::vector<SweepAxis>& axes);

// A number as the sweep writes it into a --set value: the shortest text that
// reads back to the same double ("1.5", "0.1", "2").
std::string format_sweep_number(double v);

}  // namespace flotsam::cli
