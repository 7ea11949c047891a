// Parsing `--set KEY=SPEC` into sweep axes, and their combinations.
#include "sweep_plan.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <system_error>

namespace flotsam::cli {

namespace {

// A whole string as a finite double, or nothing
bool read_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* first = text.data();
  if (*first == '+') ++first;  // from_chars takes no leading '+'
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && end == last && std::isfinite(out);
}

// Split on ',' keeping empty pieces (they are reported, not dropped)
std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

// `a:b:n` into n evenly spaced values from a to b
std::vector<std::string> range_values(const std::string& argument, const std::string& spec) {
  const std::size_t c1 = spec.find(':');
  const std::size_t c2 = spec.find(':', c1 + 1);
  const auto fail = [&](const std::string& why) {
    throw SweepSpecError("--set " + argument + ": " + why +
                         " (expected KEY=a:b:n, n values from a to b, e.g. paddle.0.period=1.2:2.4:7)");
  };
  if (c2 == std::string::npos || spec.find(':', c2 + 1) != std::string::npos) fail("a range has three parts a:b:n");
  double a = 0.0, b = 0.0, n_real = 0.0;
  if (!read_number(spec.substr(0, c1), a)) fail("'" + spec.substr(0, c1) + "' is not a number");
  if (!read_number(spec.substr(c1 + 1, c2 - c1 - 1), b)) fail("'" + spec.substr(c1 + 1, c2 - c1 - 1) + "' is not a number");
  const std::string n_text = spec.substr(c2 + 1);
  if (!read_number(n_text, n_real) || n_real != std::floor(n_real) || n_real < 1 || n_real > 10000)
    fail("the count '" + n_text + "' is not a whole number from 1 to 10000");
  const int n = static_cast<int>(n_real);
  if (n == 1 && a != b) fail("one value from a range needs a == b (or give the single value)");
  std::vector<std::string> values;
  for (int i = 0; i < n; ++i) {
    // End points exact; interior points a + i (b - a) / (n - 1), rounded to 12
    // significant digits so that 1.2:2.4:7 reads 1.6, not 1.5999999999999999
    const double v = i == n - 1 ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
    char rounded[32];
    std::snprintf(rounded, sizeof rounded, "%.12g", v);
    values.push_back(format_sweep_number(std::strtod(rounded, nullptr)));
  }
  return values;
}

}  // namespace

std::string format_sweep_number(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  if (ec != std::errc()) return std::to_string(v);
  return std::string(buf, end);
}

SweepAxis parse_sweep_axis(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SweepSpecError("--set " + argument + ": expected KEY=a:b:n, KEY=v1,v2,... or KEY=VALUE");
  SweepAxis axis;
  axis.key = argument.substr(0, eq);
  const std::string spec = argument.substr(eq + 1);
  if (spec.empty()) throw SweepSpecError("--set " + argument + ": no value after '='");
  // A TOML array or inline table is one value, whatever commas or colons it holds
  const char open = spec.front();
  if (open == '[' || open == '{' || open == '"' || open == '\'') {
    axis.values = {spec};
  } else if (spec.find(':') != std::string::npos) {
    axis.values = range_values(argument, spec);
  } else {
    axis.values = split_commas(spec);
    for (const std::string& v : axis.values)
      if (v.empty()) throw SweepSpecError("--set " + argument + ": an empty value in the list");
  }
  return axis;
}

std::vector<SweepRun> expand_sweep(const std::vector<SweepAxis>& axes) {
  std::size_t total = 1;
  for (const SweepAxis& a : axes) {
    if (a.values.empty()) throw SweepSpecError("--set " + a.key + ": no values");
    if (total > std::numeric_limits<std::size_t>::max() / a.values.size())
      throw SweepSpecError("the sweep has too many runs");
    total *= a.values.size();
  }
  std::vector<SweepRun> runs(total);
  for (std::size_t i = 0; i < total; ++i) {
    // Mixed-radix digits of i, the last axis fastest
    std::size_t rest = i;
    SweepRun& run = runs[i];
    run.index = i;
    run.values.resize(axes.size());
    run.overrides.resize(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      const std::size_t n = axes[k].values.size();
      run.values[k] = axes[k].values[rest % n];
      run.overrides[k] = axes[k].key + "=" + run.values[k];
      rest /= n;
    }
  }
  return runs;
}

}  // namespace flotsam::cli
