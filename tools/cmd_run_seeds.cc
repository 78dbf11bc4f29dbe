// `dsloc run --seeds`: parses nothing further, runs scenarios/seed_runs and prints.
// Source: README.md (`dsloc run --seeds`); scenarios/seed_runs.h.
#include "tools/cmd_run_seeds.h"

#include <chrono>
#include <iostream>
#include <optional>

#include "core/io/input_error.h"
#include "scenarios/junit_report.h"
#include "scenarios/seed_list.h"
#include "scenarios/seed_runs.h"
#include "tools/cli_common.h"
#include "tools/cmd_run_artifacts.h"

namespace dsloc::cli {
namespace {

std::string Reproduce(const std::string& file, std::uint64_t seed, const SeedsCliOptions& o) {
  return ReproduceCommand(file, seed, o.no_status_switching);
}

std::string FailedNames(const SeedRun& r) {
  std::string s;
  for (const ExpectationResult& c : r.failed) s += (s.empty() ? "" : "; ") + c.name;
  return s;
}

std::string TotalsLine(const SeedRunTotals& t) {
  std::string s = "published (P16) over " + std::to_string(t.seeds) +
                  " seeds: " + std::to_string(t.wrong_published_scans) + " of " +
                  std::to_string(t.published_scans) + " scans wrong on " +
                  std::to_string(t.seeds_with_wrong) + " seeds";
  if (t.worst_error_m) {
    s += ", worst " + Fixed(*t.worst_error_m, 3) + " m / " + Fixed(*t.worst_angle_deg, 1) + " deg";
  }
  s += ", first correct publication median " +
       (t.median_first_correct_s ? Fixed(*t.median_first_correct_s) + " s" : "never") +
       (t.never_correct ? " (never on " + std::to_string(t.never_correct) +
                              (t.never_correct == 1 ? " seed)" : " seeds)")
                        : "") +
       ", P16 left " + std::to_string(t.p16_left_count) + " times";
  return s;
}

Json RunJson(const std::string& file, const SeedRun& r, const SeedsCliOptions& o) {
  Json j;
  j["seed"] = r.seed;
  j["pass"] = r.pass;
  j["reproduce"] = Reproduce(file, r.seed, o);
  Json failed = Json::array();
  for (const ExpectationResult& c : r.failed)
    failed.push_back({{"name", c.name}, {"detail", c.detail}});
  j["failed_checks"] = std::move(failed);
  AddPublishedErrorJson(r.published, j);
  j["first_p16_s"] = OptionalFixed(r.first_p16_s, 2);
  j["final_error_m"] = OptionalFixed(r.final_error_m, 4);
  j["trace_hash"] = r.trace_hash;
  return j;
}

Json TotalsJson(const SeedRunTotals& t) {
  Json j;
  j["published_scans"] = t.published_scans;
  j["wrong_published_scans"] = t.wrong_published_scans;
  j["seeds_with_wrong_publication"] = t.seeds_with_wrong;
  j["worst_published_error_m"] = OptionalFixed(t.worst_error_m, 4);
  j["worst_published_angle_deg"] = OptionalFixed(t.worst_angle_deg, 2);
  j["median_first_correct_publication_s"] = OptionalFixed(t.median_first_correct_s, 3);
  j["seeds_never_correct"] = t.never_correct;
  j["p16_left_count"] = t.p16_left_count;
  return j;
}

}  // namespace

int RunSeedsCommand(const std::vector<std::string>& files, const SeedsCliOptions& o) {
  const std::vector<std::uint64_t> seeds = ParseSeedList(o.seeds);
  const int count = static_cast<int>(seeds.size());
  if (o.jobs < 1 || o.jobs > 256) {
    throw InputError("--jobs: expected an integer in [1, 256], got " + std::to_string(o.jobs));
  }
  const int min_pass = o.min_pass.value_or(count);
  if (min_pass < 0 || min_pass > count) {
    throw InputError("--min-pass: expected an integer in [0, " + std::to_string(count) +
                     "] (the number of seeds), got " + std::to_string(min_pass));
  }
  std::vector<RunScenario> scenarios;
  for (const auto& f : files) scenarios.push_back(LoadRunScenario(f));
  SeedRunOptions ro;
  ro.jobs = o.jobs;
  if (o.no_status_switching) ro.status_switching = false;
  ro.keep_errors = !o.junit.empty();  // errors become <error> testcases, then exit 2
  const auto t0 = std::chrono::steady_clock::now();
  ro.progress = [t0](int done, int total, const RunScenario& s, const SeedRun& r) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "[" << done << "/" << total << "] " << s.name << " seed " << r.seed << " "
              << (r.error  ? "ERROR"
                  : r.pass ? "PASS"
                           : "FAIL")
              << " (" << Fixed(wall, 1) << " s)\n";
  };
  const auto results = RunSeeds(scenarios, seeds, ro);
  if (!o.junit.empty()) {
    std::vector<JUnitSuite> suites;
    std::string first_error;
    for (std::size_t i = 0; i < files.size(); ++i) {
      for (const SeedRun& r : results[i]) {
        suites.push_back(
            {scenarios[i].name, files[i], r.seed, r.trace_hash, r.wall_seconds, r.checks, r.error});
        if (r.error && first_error.empty()) first_error = *r.error;
      }
    }
    WriteJUnit(o.junit, suites, BuildCommit());
    if (!first_error.empty())
      throw InputError(first_error + " (report written to " + o.junit + ")");
  }
  // The folder of each failing seed (run again here, in seed order); not for runs that could not
  // be done (an <error>).
  std::vector<std::vector<std::optional<FailureArtifacts>>> kept(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    kept[i].resize(results[i].size());
    if (o.artifacts.empty()) continue;
    for (std::size_t k = 0; k < results[i].size(); ++k) {
      const SeedRun& r = results[i][k];
      if (r.pass || r.error) continue;
      kept[i][k] =
          KeepFailedRun(o.artifacts, files[i], scenarios[i], r.seed, o.no_status_switching);
    }
  }
  bool all = true;
  Json list = Json::array();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const SeedRunTotals t = TotalOverSeeds(results[i]);
    const bool pass = t.passed >= min_pass;
    all = all && pass;
    if (o.json) {
      Json j;
      j["scenario"] = files[i];
      j["name"] = scenarios[i].name;
      j["seeds"] = t.seeds;
      j["passed"] = t.passed;
      j["min_pass"] = min_pass;
      j["pass"] = pass;
      j["published"] = TotalsJson(t);
      Json runs = Json::array();
      for (std::size_t k = 0; k < results[i].size(); ++k) {
        Json run = RunJson(files[i], results[i][k], o);
        if (kept[i][k]) run["artifacts"] = kept[i][k]->written ? Json(kept[i][k]->folder) : Json();
        runs.push_back(std::move(run));
      }
      j["runs"] = std::move(runs);
      list.push_back(std::move(j));
      continue;
    }
    std::cout << "== " << scenarios[i].name << "  (" << files[i] << ", seeds " << o.seeds << ")\n";
    for (std::size_t k = 0; k < results[i].size(); ++k) {
      const SeedRun& r = results[i][k];
      if (r.pass) continue;
      std::cout << "  FAIL seed " << r.seed << ": " << Reproduce(files[i], r.seed, o) << "  ["
                << FailedNames(r) << "]\n";
      if (kept[i][k]) std::cout << "    " << DescribeArtifacts(*kept[i][k]) << "\n";
    }
    std::cout << "  " << TotalsLine(t) << "\n";
    std::cout << "  " << t.passed << "/" << t.seeds << " seeds pass (at least " << min_pass
              << " required): " << (pass ? "PASS" : "FAIL") << "\n";
  }
  if (o.json) {
    Json j;
    j["seeds"] = o.seeds;
    j["seed_count"] = count;
    j["min_pass"] = min_pass;
    j["pass"] = all;
    j["scenarios"] = std::move(list);
    std::cout << JsonText(j) << "\n";
  }
  return all ? kExitOk : kExitFailed;
}

}  // namespace dsloc::cli
