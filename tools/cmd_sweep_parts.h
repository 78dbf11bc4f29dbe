// The pieces `dsloc sweep`'s subcommands share: their options, progress on stderr, the store's
// metadata of a spec and running pending jobs. Source: dsloc CLI conventions; scenarios/sweeps/.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_runner.h"
#include "scenarios/sweep/sweep_spec.h"
#include "scenarios/sweep/sweep_store.h"

namespace dsloc::cli {

struct SweepCliOptions {
  std::string spec;
  std::string out;
  std::string shard;
  int jobs = 1;
  bool json = false;
  bool quiet = false;
  std::vector<std::string> inputs;
  std::string csv, plot, metric, html;
  std::int64_t job_id = -1;
  std::string axis;
  double step = 0.0, min_change = 0.2, max_width = 0.3;
  int max_seeds = 0, max_rounds = 20;
};

// Progress with ETA on stderr: rewritten in place on a terminal, else a line at most every second.
SweepProgress StderrProgress();
// The store's metadata for a spec of `jobs` planned jobs (its text and this build's commit too).
SweepMeta MetaOf(const SweepSpec& spec, std::size_t jobs);
// Runs `pending` (jobs of `spec`) into the store at `out`; prints the throughput unless quiet.
// False when a worker failed.
bool RunPending(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                const std::vector<SweepJob>& pending, const SweepCliOptions& o);

// `dsloc sweep report` and `dsloc sweep job` (cmd_sweep_report.cc).
void AddSweepReportCommands(CLI::App* sweep, const std::shared_ptr<SweepCliOptions>& o,
                            int& exit_code);
// `dsloc sweep refine` (cmd_sweep_refine.cc).
void AddSweepRefineCommand(CLI::App* sweep, const std::shared_ptr<SweepCliOptions>& o,
                           int& exit_code);

}  // namespace dsloc::cli
