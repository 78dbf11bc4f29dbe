// `dsloc run --check-determinism`: calls scenarios/determinism_check and prints.
// Source: README.md (Determinism); scenarios/determinism_check.h.
#include "tools/cmd_run_determinism.h"

#include <filesystem>
#include <iostream>

#include "scenarios/determinism_check.h"
#include "scenarios/run_scenario.h"
#include "tools/cli_common.h"

namespace dsloc::cli {

int RunDeterminismCommand(const std::vector<std::string>& files, const DeterminismCliOptions& o) {
  std::vector<RunScenario> scenarios;
  for (const auto& f : files) scenarios.push_back(LoadRunScenario(f));  // bad input fails first
  DeterminismCheckOptions dc;
  dc.program = std::filesystem::read_symlink("/proc/self/exe").string();
  dc.seed = o.seed;
  dc.no_status_switching = o.no_status_switching;
  bool all = true;
  Json list = Json::array();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::uint64_t seed = o.seed.value_or(scenarios[i].sim.config.seed);
    std::cerr << "[" << i + 1 << "/" << files.size() << "] " << files[i]
              << ": two runs in separate processes\n";
    const DeterminismReport r = CheckDeterminism(files[i], dc);
    const bool same = !r.difference;
    all = all && same;
    if (o.json) {
      Json j;
      j["scenario"] = files[i];
      j["name"] = scenarios[i].name;
      j["seed"] = seed;
      j["identical"] = same;
      j["rows"] = {r.rows_first, r.rows_second};
      if (r.difference) {
        j["first_difference"] = {{"line", r.difference->line},
                                 {"field", r.difference->field},
                                 {"run1", r.difference->first},
                                 {"run2", r.difference->second}};
      }
      list.push_back(std::move(j));
      continue;
    }
    std::cout << "== " << scenarios[i].name << "  (" << files[i] << ", seed " << seed << ")\n"
              << "  two runs in separate processes: " << r.rows_first << " and " << r.rows_second
              << " trace rows\n";
    if (same) {
      std::cout << "  IDENTICAL: the two traces are byte for byte the same\n";
    } else {
      const TraceDifference& d = *r.difference;
      std::cout << "  DIFFER: first difference at trace row " << d.line << ", field " << d.field
                << ": run 1 " << d.first << ", run 2 " << d.second << "\n"
                << "  (each run: " << DeterminismRunCommand(files[i], dc) << " --trace FILE)\n";
    }
  }
  if (o.json) std::cout << JsonText(files.size() == 1 ? list.front() : list) << "\n";
  return all ? kExitOk : kExitFailed;
}

}  // namespace dsloc::cli
