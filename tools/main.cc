// dsloc: the command-line program (run, sim, render, net, map, replay, sweep, keys).
// Source: README.md (Using it; exit 0 ok, 1 expectation failed, 2 bad input).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "core/io/input_error.h"
#include "tools/cli_common.h"
#include "tools/cmd_keys.h"
#include "tools/cmd_map.h"
#include "tools/cmd_net.h"
#include "tools/cmd_render.h"
#include "tools/cmd_replay.h"
#include "tools/cmd_run.h"
#include "tools/cmd_sim.h"
#include "tools/cmd_sweep.h"

int main(int argc, char** argv) {
  CLI::App app{"dsloc: discrete-status-based localization test bench (Lee & Chung 2006)"};
  app.require_subcommand(1);
  int exit_code = dsloc::cli::kExitOk;
  dsloc::cli::AddSimCommand(app, exit_code);
  dsloc::cli::AddRenderCommand(app, exit_code);
  dsloc::cli::AddNetCommand(app, exit_code);
  dsloc::cli::AddRunCommand(app, exit_code);
  dsloc::cli::AddMapCommand(app, exit_code);
  dsloc::cli::AddReplayCommand(app, exit_code);
  dsloc::cli::AddSweepCommand(app, exit_code);
  dsloc::cli::AddKeysCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return dsloc::cli::kExitBadInput;
  } catch (const dsloc::InputError& e) {
    std::cerr << "dsloc: error: " << e.what() << "\n";
    return dsloc::cli::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "dsloc: error: " << e.what() << "\n";
    return dsloc::cli::kExitBadInput;
  } catch (const std::exception& e) {
    // Anything else (a malformed net, a file system or YAML library error): still no crash.
    std::cerr << "dsloc: error: " << e.what() << "\n";
    return dsloc::cli::kExitBadInput;
  }
  return exit_code;
}
