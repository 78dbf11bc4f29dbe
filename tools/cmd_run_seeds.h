// `dsloc run --seeds`: the scenarios on many seeds in forked workers, a line per failing seed
// with the command that reproduces it, the pass count per scenario against --min-pass.
// Source: README.md (`dsloc run --seeds`); scenarios/seed_runs.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dsloc::cli {

struct SeedsCliOptions {
  std::string seeds;            // "1-100", "1-10,15"
  int jobs = 1;                 // worker processes
  std::optional<int> min_pass;  // per scenario; default: every seed
  std::string junit;            // --junit FILE; empty: none
  std::string artifacts;        // --artifacts DIR; empty: none
  bool json = false;
  bool no_status_switching = false;
};

// Exit 0 when every scenario passed on at least min_pass seeds, 1 otherwise; InputError for bad
// options (exit 2 in main).
int RunSeedsCommand(const std::vector<std::string>& files, const SeedsCliOptions& options);

}  // namespace dsloc::cli
