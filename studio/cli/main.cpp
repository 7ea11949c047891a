// flotsam: the command-line front end. Parse, dispatch, exit code; the
// commands themselves live in the flotsam_cli library.
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "exit_codes.hpp"
#include "run_command.hpp"
#include "rao_command.hpp"
#include "sweep_command.hpp"
#include "validate_command.hpp"
#include "scene/nearest_key.hpp"
#ifdef FLOTSAM_HAVE_RECORD
#include "info_command.hpp"
#include "record/reader.hpp"
#endif
#ifdef FLOTSAM_HAVE_RENDER
#include "render_command.hpp"
#endif

namespace {

// `flotsam WORD ...` where WORD is no subcommand: CLI11 would only say that a
// subcommand is required. Names the word and the subcommands (nearest first).
bool refuse_unknown_subcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return false;
  const std::string_view word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == word) return false;
    names.push_back(sub->get_name());
  }
  const std::vector<std::string_view> candidates(names.begin(), names.end());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::cerr << "flotsam: unknown subcommand '" << word << "'";
  if (const auto near = flotsam::nearest_key(word, candidates)) std::cerr << " (did you mean '" << *near << "'?)";
  std::cerr << "; the subcommands are " << list << " (flotsam --help)\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flotsam::cli;
#ifdef FLOTSAM_HAVE_RECORD
  // Every run.h5 is closed by its owner before main returns; HDF5's own
  // cleanup at exit only printed noise after a damaged file (reader.hpp)
  flotsam::record::skip_hdf5_cleanup_at_exit();
#endif

  // Command line: one subcommand, --version at the top
  CLI::App app{"Flotsam: WCSPH simulation of floating and impacting bodies in water",
               "flotsam"};
  app.set_version_flag("--version", std::string("flotsam ") + FLOTSAM_VERSION);
  app.require_subcommand(1);
  RunOptions run_options;
  CLI::App* run = add_run_subcommand(app, run_options);
  BenchOptions bench_options;
  CLI::App* bench = add_bench_subcommand(app, bench_options);
  SweepOptions sweep_options;
  CLI::App* sweep = add_sweep_subcommand(app, sweep_options);
  RaoOptions rao_options;
  CLI::App* rao = add_rao_subcommand(app, rao_options);
  ValidateOptions validate_options;
  CLI::App* validate = add_validate_subcommand(app, validate_options);
#ifdef FLOTSAM_HAVE_RECORD
  InfoOptions info_options;
  CLI::App* info = add_info_subcommand(app, info_options);
#endif
#ifdef FLOTSAM_HAVE_RENDER
  RenderOptions render_options;
  CLI::App* render = add_render_subcommand(app, render_options);
#endif

  // CLI11 errors exit 1 (its own codes are 100+); --help and --version exit 0
  if (refuse_unknown_subcommand(app, argc, argv)) return kExitBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }

  // Dispatch
  try {
    if (run->parsed()) {
      const InterruptGuard interrupt;  // SIGINT/SIGTERM: finish the step, keep the output
      return run_case(run_options, std::cerr, isatty(fileno(stderr)) != 0, interrupt.stop_check());
    }
    if (bench->parsed()) return bench_command(bench_options, std::cout, std::cerr);
    if (sweep->parsed()) {
      const InterruptGuard interrupt;  // SIGINT/SIGTERM: stop the runs, keep the table
      return sweep_command(sweep_options, std::cerr, isatty(fileno(stderr)) != 0, interrupt.stop_check());
    }
    if (rao->parsed()) return rao_command(rao_options, std::cerr);
    if (validate->parsed()) return validate_command(validate_options, std::cout, std::cerr);
#ifdef FLOTSAM_HAVE_RECORD
    if (info->parsed()) return info_command(info_options, std::cout, std::cerr);
#endif
#ifdef FLOTSAM_HAVE_RENDER
    if (render->parsed()) return render_command(render_options, std::cerr);
#endif
  } catch (const std::exception& e) {
    std::cerr << "flotsam: error: " << e.what() << '\n';
    return kExitBadInput;
  }
  return kExitBadInput;
}
