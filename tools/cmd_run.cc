// `dsloc run`: closed-loop scenarios with their expectations.
// Source: dsloc CLI (README.md).
#include "tools/cmd_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/io/input_error.h"
#include "scenarios/closed_loop.h"
#include "sim/trace.h"
#include "tools/cli_common.h"

namespace dsloc::cli {
namespace {

struct RunCliOptions {
  std::vector<std::string> scenarios;
  std::optional<std::uint64_t> seed;
  std::string trace;
  bool json = false;
  bool no_status_switching = false;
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
  std::string json;
};

Outcome RunOne(const std::string& path, const RunCliOptions& o, bool print) {
  const RunScenario s = LoadRunScenario(path);
  RunOptions ro;
  ro.seed = o.seed;
  if (o.no_status_switching) ro.status_switching = false;
  std::ostringstream trace;
  if (!o.trace.empty()) {
    ro.on_update = [&trace](const LoopRecord& r) { trace << LoopRecordJson(r) << '\n'; };
  }
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r = RunClosedLoop(s, ro);
  if (s.expect.beats_always_update) {
    RunOptions plain;
    plain.seed = o.seed;
    plain.status_switching = false;
    const RunResult without = RunClosedLoop(s, plain);
    auto windowed = [&](const RunResult& run) {
      std::vector<UpdateRecord> u;
      for (const auto& rec : run.records) u.push_back(rec.update);
      return MaxPositionError(u, s.expect.error_from, s.expect.error_until);
    };
    const double with_max = windowed(r), without_max = windowed(without);
    r.checks.push_back({"max error below the always-update run", with_max < without_max,
                        Fixed(with_max, 3) + " m with status switching vs " +
                            Fixed(without_max, 3) + " m without (t in [" +
                            Fixed(s.expect.error_from, 0) + ", " +
                            Fixed(std::min(s.expect.error_until, r.sim_seconds), 0) + "] s)"});
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.trace.empty()) WriteFileAtomically(o.trace, trace.str());
  Outcome out;
  for (const auto& c : r.checks) out.pass = out.pass && c.pass;
  const auto timeline = Timeline([&] {
    std::vector<UpdateRecord> u;
    for (const auto& rec : r.records) u.push_back(rec.update);
    return u;
  }());
  const std::uint64_t seed = o.seed.value_or(s.sim.config.seed);
  double max_corruption = 0.0;
  for (const auto& rec : r.records) {
    if (std::isfinite(rec.step.status.corruption_percent)) {
      max_corruption = std::max(max_corruption, rec.step.status.corruption_percent);
    }
  }
  const auto& last =
      r.records.empty() ? std::optional<double>() : r.records.back().update.position_error;
  if (print) {
    std::cout << "== " << s.name << "  (" << path << ", seed " << seed << ")\n";
    for (const auto& t : timeline) {
      std::cout << "  " << std::string(8 - std::min<std::size_t>(8, Fixed(t.time).size()), ' ')
                << Fixed(t.time) << " s  " << FormatMarking(t.marking) << "\n";
    }
    std::cout << "  final error " << (last ? Fixed(*last, 3) + " m" : "unknown") << ", max error "
              << Fixed(r.max_error, 3) << " m, first P16 "
              << (r.first_p16 ? Fixed(*r.first_p16) + " s" : "never") << ", max corruption "
              << Fixed(max_corruption, 1) << " %\n";
    std::cout << "  simulated " << Fixed(r.sim_seconds, 1) << " s in " << Fixed(wall, 2) << " s ("
              << Fixed(wall > 0 ? r.sim_seconds / wall : 0.0, 0) << "x real time), trace hash "
              << HexDigest(r.trace_hash) << "\n";
    for (const auto& c : r.checks) {
      std::cout << "  " << (c.pass ? "PASS " : "FAIL ") << c.name << ": " << c.detail << "\n";
    }
    std::cout << "  " << (out.pass ? "PASS" : "FAIL") << "\n";
  }
  std::string tl = "[";
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    tl += std::string(i ? "," : "") + "{\"t\":" + Fixed(timeline[i].time) + ",\"marking\":\"" +
          FormatMarking(timeline[i].marking) + "\"}";
  }
  tl += "]";
  std::string checks = "[";
  for (std::size_t i = 0; i < r.checks.size(); ++i) {
    checks += std::string(i ? "," : "") + "{\"name\":" + JsonString(r.checks[i].name) +
              ",\"pass\":" + (r.checks[i].pass ? "true" : "false") +
              ",\"detail\":" + JsonString(r.checks[i].detail) + "}";
  }
  checks += "]";
  out.json = "{\"scenario\":" + JsonString(path) + ",\"name\":" + JsonString(s.name) +
             ",\"seed\":" + std::to_string(seed) + ",\"pass\":" + (out.pass ? "true" : "false") +
             ",\"final_error_m\":" + (last ? Fixed(*last, 4) : "null") +
             ",\"max_error_m\":" + Fixed(r.max_error, 4) +
             ",\"first_p16_s\":" + (r.first_p16 ? Fixed(*r.first_p16) : "null") +
             ",\"max_corruption_percent\":" + Fixed(max_corruption, 2) +
             ",\"sim_seconds\":" + Fixed(r.sim_seconds, 2) + ",\"wall_seconds\":" + Fixed(wall, 3) +
             ",\"trace_hash\":\"" + HexDigest(r.trace_hash) + "\",\"timeline\":" + tl +
             ",\"checks\":" + checks + "}";
  return out;
}

int RunCommand(const RunCliOptions& o) {
  const std::vector<std::string> files = o.scenarios.empty() ? PaperSuite() : o.scenarios;
  if (!o.trace.empty() && files.size() != 1) {
    throw InputError("--trace: give exactly one scenario");
  }
  // Load everything first: bad input anywhere fails before anything runs.
  for (const auto& f : files) LoadRunScenario(f);
  bool all = true;
  std::string json = "[";
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files.size() > 1) {
      std::cerr << "[" << i + 1 << "/" << files.size() << "] " << files[i] << "\n";
    }
    const Outcome r = RunOne(files[i], o, !o.json);
    all = all && r.pass;
    json += (i ? "," : "") + r.json;
  }
  json += "]";
  if (o.json) std::cout << (files.size() == 1 ? json.substr(1, json.size() - 2) : json) << "\n";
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
  sub->add_option("--seed", o->seed, "Override the scenario's seed");
  sub->add_option("--trace", o->trace, "Write a JSONL trace, one line per localizer update");
  sub->add_flag("--json", o->json, "Print the result as JSON");
  sub->add_flag("--no-status-switching", o->no_status_switching,
                "Always update with RISF and publish the best sample (the paper's comparison)");
  sub->callback([o, &exit_code] { exit_code = RunCommand(*o); });
}

}  // namespace dsloc::cli
