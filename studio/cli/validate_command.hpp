// `flotsam validate [NAME...] [-o REPORT_DIR] [--list] [--threads N] [--refdata DIR]`:
// runs the named validation cases (validation_case.hpp; none named: every
// CI-sized one), prints a table of case, criterion, measured, tolerance and
// pass, and writes REPORT_DIR (default out/validate): report.md, report.json
// and, per comparison, NAME.csv and NAME.png. Exit 0 when every criterion
// passes, 3 (kExitValidationFailed) when one fails or a case could not run,
// 1 for bad usage (an unknown name). docs/validation.md.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace flotsam::cli {

struct ValidateOptions {
  std::vector<std::string> names;  // empty: the CI set
  std::string report_dir = "out/validate";
  bool list = false;
  int threads = 0;                 // 0 = the OpenMP default
  std::string refdata_dir;         // "" = the source tree's tests/validation/refdata
  std::string source_dir;          // "" = the source tree (its cases/)
};

CLI::App* add_validate_subcommand(CLI::App& app, ValidateOptions& options);

int validate_command(const ValidateOptions& options, std::ostream& out, std::ostream& log);

}  // namespace flotsam::cli
