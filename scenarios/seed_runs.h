// Seed rates as one run: closed-loop scenarios with their expectations checked on many seeds, in
// forked worker processes (one child per seed, at most `jobs` at once, each reporting its result
// to the parent through a pipe); results in scenario and seed order whatever `jobs` is.
// Source: POSIX fork/pipe/poll/waitpid; scenarios/checked_run.h (the verdict of `dsloc run`).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/published_error.h"
#include "scenarios/run_scenario.h"

namespace dsloc {

// One seed's verdict and figures.
struct SeedRun {
  std::uint64_t seed = 0;
  bool pass = true;
  std::vector<ExpectationResult> failed;  // the checks that failed, in the run's order
  std::vector<ExpectationResult> checks;  // every check, in the run's order
  double wall_seconds = 0.0;              // the child's run time
  // With SeedRunOptions::keep_errors: why the run could not be done (an input error or a crashed
  // worker); pass is false and the figures are empty.
  std::optional<std::string> error;
  PublishedErrorFigures published;
  std::optional<double> first_p16_s;
  std::optional<double> final_error_m;
  std::string trace_hash;
};

// The figures of one scenario over its seeds.
struct SeedRunTotals {
  int seeds = 0;
  int passed = 0;
  int published_scans = 0;
  int wrong_published_scans = 0;
  int seeds_with_wrong = 0;             // seeds that published a wrong pose
  std::optional<double> worst_error_m;  // over every seed's judged P16 scans
  std::optional<double> worst_angle_deg;
  std::optional<double> median_first_correct_s;  // over the seeds that had one
  int never_correct = 0;                         // seeds without a correct publication
  int p16_left_count = 0;
};

struct SeedRunOptions {
  int jobs = 1;                          // worker processes at once
  std::optional<bool> status_switching;  // override the scenarios'
  // A child's input error or crash becomes that seed's SeedRun::error instead of an exception.
  bool keep_errors = false;
  // Called in the parent after each finished seed (in completion order).
  std::function<void(int done, int total, const RunScenario& scenario, const SeedRun& run)>
      progress;
};

// result[i][k]: scenarios[i] on seeds[k]. A child's input error (e.g. a goal inside an obstacle)
// is rethrown as InputError, a crashed child as std::runtime_error (unless keep_errors).
std::vector<std::vector<SeedRun>> RunSeeds(const std::vector<RunScenario>& scenarios,
                                           const std::vector<std::uint64_t>& seeds,
                                           const SeedRunOptions& options);

SeedRunTotals TotalOverSeeds(const std::vector<SeedRun>& runs);

}  // namespace dsloc
