// `dsloc run`: closed-loop scenarios with their expectations.
// Source: dsloc CLI (README.md).
#include "tools/cmd_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/io/input_error.h"
#include "scenarios/checked_run.h"
#include "scenarios/closed_loop.h"
#include "scenarios/junit_report.h"
#include "scenarios/mcap/run_mcap.h"
#include "scenarios/run_metrics.h"
#include "sim/trace.h"
#include "tools/cli_common.h"
#include "tools/cli_mcap.h"
#include "tools/cmd_run_artifacts.h"
#include "tools/cmd_run_determinism.h"
#include "tools/cmd_run_seeds.h"

namespace dsloc::cli {
namespace {

struct RunCliOptions {
  std::vector<std::string> scenarios;
  std::optional<std::uint64_t> seed;
  std::string trace;
  std::string junit;
  std::string artifacts;
  McapCliOptions mcap;
  bool json = false;
  bool no_status_switching = false;
  bool check_determinism = false;
  SeedsCliOptions seeds;  // --seeds, --jobs, --min-pass
  bool seeds_given = false, jobs_given = false, min_pass_given = false, junit_given = false,
       artifacts_given = false;
};

std::vector<std::string> PaperSuite() {
  // scenarios/paper under the working directory (a checkout), else the one this was built from.
  std::filesystem::path dir = "scenarios/paper";
  if (!std::filesystem::is_directory(dir)) {
    dir = std::filesystem::path(DSLOC_SOURCE_DIR) / "scenarios/paper";
  }
  std::vector<std::string> out;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".yaml") out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InputError(dir.string() + ": no scenarios found");
  return out;
}

struct Outcome {
  bool pass = true;
  Json json;
  JUnitSuite junit;
};

Json TimelineJson(const std::vector<TimelineEntry>& timeline) {
  Json out = Json::array();
  for (const TimelineEntry& t : timeline) {
    Json e;
    e["t"] = JsonFixed(t.time, 2);
    e["marking"] = FormatMarking(t.marking);
    out.push_back(std::move(e));
  }
  return out;
}

Json ChecksJson(const std::vector<ExpectationResult>& checks) {
  Json out = Json::array();
  for (const ExpectationResult& c : checks) {
    Json e;
    e["name"] = c.name;
    e["pass"] = c.pass;
    e["detail"] = c.detail;
    out.push_back(std::move(e));
  }
  return out;
}

Outcome RunOne(const std::string& path, const RunCliOptions& o, bool print) {
  const RunScenario s = LoadRunScenario(path);
  PrepareOutputs({o.trace, o.junit, o.mcap.file}, SimScenarioFiles(s.sim));
  RunOptions ro;
  ro.seed = o.seed;
  if (o.no_status_switching) ro.status_switching = false;
  std::ostringstream trace;
  if (!o.trace.empty()) {
    ro.on_update = [&trace](const LoopRecord& r) { trace << LoopRecordJson(r) << '\n'; };
  }
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r =
      o.mcap.file.empty() ? RunAndCheck(s, ro) : WriteRunMcap(o.mcap.file, s, ro, o.mcap.Export());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.trace.empty()) WriteFileAtomically(o.trace, trace.str());
  Outcome out;
  out.pass = AllPassed(r.checks);
  const auto timeline = Timeline([&] {
    std::vector<UpdateRecord> u;
    for (const auto& rec : r.records) u.push_back(rec.update);
    return u;
  }());
  const std::uint64_t seed = o.seed.value_or(s.sim.config.seed);
  const RunMetrics m = MeasureRun(r);
  if (print) {
    std::cout << "== " << s.name << "  (" << path << ", seed " << seed << ")\n";
    for (const auto& t : timeline) {
      std::cout << "  " << std::string(8 - std::min<std::size_t>(8, Fixed(t.time).size()), ' ')
                << Fixed(t.time) << " s  " << FormatMarking(t.marking) << "\n";
    }
    std::cout << "  final error "
              << (m.final_error_m ? Fixed(*m.final_error_m, 3) + " m" : "unknown") << ", max error "
              << Fixed(m.max_error_m, 3) << " m, first P16 "
              << (m.first_p16_s ? Fixed(*m.first_p16_s) + " s" : "never") << ", max corruption "
              << (m.max_corruption_percent ? Fixed(*m.max_corruption_percent, 1) + " %" : "unknown")
              << "\n";
    std::cout << "  " << DescribePublishedError(m.published) << "\n";
    std::cout << "  simulated " << Fixed(r.sim_seconds, 1) << " s in " << Fixed(wall, 2) << " s ("
              << Fixed(wall > 0 ? r.sim_seconds / wall : 0.0, 0) << "x real time), trace hash "
              << HexDigest(r.trace_hash) << "\n";
    for (const auto& c : r.checks) {
      std::cout << "  " << (c.pass ? "PASS " : "FAIL ") << c.name << ": " << c.detail << "\n";
    }
    std::cout << "  " << (out.pass ? "PASS" : "FAIL") << "\n";
  }
  Json& j = out.json;
  j["scenario"] = path;
  j["name"] = s.name;
  j["seed"] = seed;
  j["pass"] = out.pass;
  j["final_error_m"] = OptionalFixed(m.final_error_m, 4);
  j["max_error_m"] = JsonFixed(m.max_error_m, 4);
  j["first_p16_s"] = OptionalFixed(m.first_p16_s, 2);
  j["max_corruption_percent"] = OptionalFixed(m.max_corruption_percent, 2);
  AddPublishedErrorJson(m.published, j);
  j["sim_seconds"] = JsonFixed(r.sim_seconds, 2);
  j["wall_seconds"] = JsonFixed(wall, 3);
  j["trace_hash"] = HexDigest(r.trace_hash);
  j["timeline"] = TimelineJson(timeline);
  j["checks"] = ChecksJson(r.checks);
  out.junit.scenario_name = s.name;
  out.junit.scenario_path = path;
  out.junit.seed = seed;
  out.junit.trace_hash = HexDigest(r.trace_hash);
  out.junit.time_s = wall;
  out.junit.checks = r.checks;
  if (!out.pass && !o.artifacts.empty()) {
    const FailureArtifacts a = KeepFailedRun(o.artifacts, path, s, seed, o.no_status_switching);
    j["artifacts"] = a.written ? Json(a.folder) : Json(nullptr);
    if (print) std::cout << "  " << DescribeArtifacts(a) << "\n";
  }
  return out;
}

int RunCommand(const RunCliOptions& o) {
  if (!o.seeds_given && (o.jobs_given || o.min_pass_given)) {
    throw InputError(std::string(o.jobs_given ? "--jobs" : "--min-pass") + ": goes with --seeds");
  }
  if (o.seeds_given && (o.seed || !o.trace.empty() || !o.mcap.file.empty())) {
    throw InputError(std::string(o.seed             ? "--seed"
                                 : !o.trace.empty() ? "--trace"
                                                    : "--mcap") +
                     ": not with --seeds (run one seed with --seed N)");
  }
  if (o.check_determinism &&
      (o.seeds_given || !o.trace.empty() || o.junit_given || o.artifacts_given)) {
    throw InputError(std::string("--check-determinism: not with ") +
                     (o.seeds_given      ? "--seeds"
                      : !o.trace.empty() ? "--trace"
                      : o.junit_given    ? "--junit"
                                         : "--artifacts") +
                     " (it compares the traces of two runs of one seed)");
  }
  if (o.artifacts_given) PrepareArtifactsFolder(o.artifacts);
  const std::vector<std::string> files = o.scenarios.empty() ? PaperSuite() : o.scenarios;
  if (o.check_determinism) {
    return RunDeterminismCommand(files, {o.seed, o.no_status_switching, o.json});
  }
  if (!o.junit.empty() || o.junit_given) {
    std::vector<std::string> inputs = files;
    if (!o.trace.empty()) inputs.push_back(o.trace);
    CheckJUnitPath(o.junit, inputs);
  }
  // Load everything first: bad input anywhere fails before anything runs.
  for (const auto& f : files) RequireExpectations(LoadRunScenario(f));
  if (o.seeds_given) {
    SeedsCliOptions so = o.seeds;
    so.junit = o.junit;
    so.artifacts = o.artifacts;
    so.json = o.json;
    so.no_status_switching = o.no_status_switching;
    return RunSeedsCommand(files, so);
  }
  if (!o.trace.empty() && files.size() != 1) {
    throw InputError("--trace: give exactly one scenario");
  }
  if (!o.mcap.file.empty() && files.size() != 1) {
    throw InputError("--mcap: give exactly one scenario");
  }
  bool all = true;
  Json json = Json::array();
  std::vector<JUnitSuite> suites;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files.size() > 1) {
      std::cerr << "[" << i + 1 << "/" << files.size() << "] " << files[i] << "\n";
    }
    std::optional<Outcome> done;
    try {
      done = RunOne(files[i], o, !o.json);
    } catch (const std::exception& e) {
      // A run that could not be done (e.g. a goal outside the map, found when it starts): the
      // report gets it as an <error>, then the error goes on to main (exit 2).
      if (o.junit.empty()) throw;
      const RunScenario scenario = LoadRunScenario(files[i]);
      JUnitSuite s;
      s.scenario_name = scenario.name;
      s.scenario_path = files[i];
      s.seed = o.seed.value_or(scenario.sim.config.seed);
      s.error = e.what();
      suites.push_back(std::move(s));
      WriteJUnit(o.junit, suites, BuildCommit());
      throw;
    }
    Outcome& r = *done;
    all = all && r.pass;
    json.push_back(std::move(r.json));
    suites.push_back(std::move(r.junit));
  }
  if (!o.junit.empty()) WriteJUnit(o.junit, suites, BuildCommit());
  if (o.json) std::cout << JsonText(files.size() == 1 ? json.front() : json) << "\n";
  return all ? kExitOk : kExitFailed;
}

}  // namespace

void AddRunCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run closed-loop scenarios (default: the paper suite in scenarios/paper) and check "
      "their expectations; exit 1 when one fails");
  sub->add_option("scenario", o->scenarios, "Scenario YAML files");
  AddSeedOption(sub, o->seed, "Override the scenario's seed");
  sub->add_option("--trace", o->trace, "Write a JSONL trace, one line per localizer update");
  sub->add_flag("--json", o->json, "Print the result as JSON");
  AddMcapOptions(sub, o->mcap);
  CLI::Option* junit = sub->add_option(
      "--junit", o->junit,
      "Write a JUnit XML report: a testsuite per scenario and seed, a testcase per expectation");
  CLI::Option* artifacts = sub->add_option(
      "--artifacts", o->artifacts,
      "For every failing run write DIR/<scenario>_seed<N>/: trace.jsonl, run.mcap, clip.mp4 "
      "(H.264, the 10 s before the first failed check) and README.txt (the command reproducing "
      "it, the failed checks); passing runs write nothing");
  sub->add_flag("--no-status-switching", o->no_status_switching,
                "Always update with RISF and publish the best sample (the paper's comparison)");
  sub->add_flag("--check-determinism", o->check_determinism,
                "Run each scenario twice in separate processes and compare the traces; exit 1 "
                "naming the first differing trace row (line and field) when they differ");
  CLI::Option* seeds = sub->add_option(
      "--seeds", o->seeds.seeds,
      "Run every scenario on these seeds (e.g. 1-100 or 1-10,15) in forked workers; prints the "
      "command reproducing each failing seed and the pass count");
  CLI::Option* jobs =
      sub->add_option("--jobs", o->seeds.jobs, "With --seeds: worker processes (default 1)");
  CLI::Option* min_pass = sub->add_option(
      "--min-pass", o->seeds.min_pass,
      "With --seeds: exit 1 when a scenario passes on fewer seeds (default: all of them)");
  sub->callback([o, seeds, jobs, min_pass, junit, artifacts, &exit_code] {
    o->junit_given = junit->count() > 0;
    o->artifacts_given = artifacts->count() > 0;
    o->seeds_given = seeds->count() > 0;
    o->jobs_given = jobs->count() > 0;
    o->min_pass_given = min_pass->count() > 0;
    exit_code = RunCommand(*o);
  });
}

}  // namespace dsloc::cli
