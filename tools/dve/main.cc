// dve: the dve-harness command line. Exit codes: 0 success, 1 a run failed its pass criteria,
// 2 bad usage or bad input.
#include <malloc.h>

#include <csignal>

#include <exception>
#include <iostream>

#include "tools/dve/commands.h"

int main(int argc, char** argv) {
  // Frames, score maps and descriptor scratch are allocated and freed every camera frame. They
  // are larger than glibc's default mmap threshold, so each one would be mapped and unmapped
  // again with the page faults of fresh memory. Keeping them on the heap costs nothing to a
  // long-running process.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG instead of killing the process,
  // so the writer can say which file did not fit and leave no result.
  std::signal(SIGXFSZ, SIG_IGN);
  using namespace dve::cli;
  CLI::App app("dve-harness: simulation-in-the-loop testing of navigation in degraded visual "
               "environments",
               "dve");
  app.set_version_flag("--version", VersionText(), "Print the version of dve and its libraries");
  app.require_subcommand(1);

  int exit_code = kExitSuccess;
  AddValidateCommand(app, exit_code);
  AddRunCommand(app, exit_code);
  AddStudyCommand(app, exit_code);
  AddBenchMpcCommand(app, exit_code);
  AddBenchFlightCommand(app, exit_code);
  AddBenchSensorsCommand(app, exit_code);
  AddCalibrateCommand(app, exit_code);
  AddSensorsCommand(app, exit_code);
  AddRenderCommand(app, exit_code);
  AddScoreCommand(app, exit_code);
  AddBenchFilterCommand(app, exit_code);
  AddBenchFeaturesCommand(app, exit_code);
  AddEvalFeaturesCommand(app, exit_code);
  AddExportCommand(app, exit_code);
  AddExportBenchmarkCommand(app, exit_code);
  AddReplayCommand(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "dve: " << e.what() << "\n";
    return kExitBadInput;
  }
  return exit_code;
}
