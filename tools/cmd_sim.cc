// `dsloc sim`: run a scenario's simulation headless, write a trace, print summary and hash.
// Source: dsloc CLI (README.md).
#include "tools/cmd_sim.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/io/input_error.h"
#include "scenarios/mcap/run_mcap.h"
#include "scenarios/sim_run.h"
#include "scenarios/sim_scenario.h"
#include "sim/trace.h"
#include "tools/cli_common.h"
#include "tools/cli_mcap.h"

namespace dsloc::cli {
namespace {

struct SimOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  std::string trace;
  McapCliOptions mcap;
  bool json = false;
};

int RunSimCommand(const SimOptions& o) {
  PrepareOutputs({o.trace, o.mcap.file}, {o.scenario});  // before the file is read
  SimScenario s = LoadSimScenario(o.scenario);
  PrepareOutputs({o.trace, o.mcap.file}, SimScenarioFiles(s));
  if (o.seed) s.config.seed = *o.seed;
  if (o.duration) {
    const std::string bad = DurationProblem(*o.duration, s.config.physics_hz);
    if (!bad.empty()) throw InputError("--duration: expected " + bad);
    s.duration = *o.duration;
  }
  std::ostringstream trace;
  TraceSink sink = nullptr;
  if (!o.trace.empty()) sink = [&trace](const std::string& line) { trace << line << '\n'; };
  const auto t0 = std::chrono::steady_clock::now();
  const SimRunSummary r =
      o.mcap.file.empty() ? RunSim(s, sink) : WriteSimMcap(o.mcap.file, s, sink, o.mcap.Export());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.trace.empty()) WriteFileAtomically(o.trace, trace.str());
  const double rtf = wall > 0 ? r.sim_seconds / wall : 0.0;
  if (o.json) {
    Json j;
    j["scenario"] = o.scenario;
    j["seed"] = s.config.seed;
    j["sim_seconds"] = JsonFixed(r.sim_seconds, 3);
    j["ticks"] = r.ticks;
    j["scans"] = r.scans;
    j["trace_hash"] = HexDigest(r.trace_hash);
    j["final_true"] = JsonPose(r.final_true, 4);
    j["final_odometry"] = JsonPose(r.final_odometry, 4);
    j["odometry_error_m"] = JsonFixed(r.odometry_error, 4);
    j["max_pedestrians"] = r.max_pedestrians;
    j["pedestrian_hits"] = r.pedestrian_hits;
    j["wall_seconds"] = JsonFixed(wall, 4);
    j["real_time_factor"] = JsonFixed(rtf, 1);
    std::cout << JsonText(j) << "\n";
  } else {
    std::cout << "scenario      " << o.scenario << "\n"
              << "seed          " << s.config.seed << "\n"
              << "simulated     " << Fixed(r.sim_seconds, 2) << " s (" << r.ticks << " ticks at "
              << s.config.physics_hz << " Hz), " << r.scans << " scans\n"
              << "true pose     " << Fixed(r.final_true.x, 3) << " " << Fixed(r.final_true.y, 3)
              << " " << Fixed(r.final_true.theta, 3) << "\n"
              << "odometry pose " << Fixed(r.final_odometry.x, 3) << " "
              << Fixed(r.final_odometry.y, 3) << " " << Fixed(r.final_odometry.theta, 3)
              << "  (drift " << Fixed(r.odometry_error, 3) << " m)\n"
              << "pedestrians   up to " << r.max_pedestrians << ", " << r.pedestrian_hits
              << " beams hit people\n"
              << "wall time     " << Fixed(wall, 3) << " s (" << Fixed(rtf, 0) << "x real time)\n"
              << "trace hash    " << HexDigest(r.trace_hash) << "\n";
    if (!o.trace.empty()) std::cout << "trace         " << o.trace << "\n";
    if (!o.mcap.file.empty()) std::cout << "mcap          " << o.mcap.file << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddSimCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimOptions>();
  CLI::App* sub = app.add_subcommand(
      "sim", "Run a scenario's simulation headless: prints a summary and the trace hash");
  sub->add_option("scenario", opts->scenario, "Scenario YAML file")->required();
  AddSeedOption(sub, opts->seed, "Override the scenario's seed");
  sub->add_option("--duration", opts->duration, "Override the simulated duration (s)");
  sub->add_option("--trace", opts->trace, "Write a JSONL trace (one line per scan)");
  sub->add_flag("--json", opts->json, "Print the summary as one JSON object");
  AddMcapOptions(sub, opts->mcap);
  sub->callback([opts, &exit_code] { exit_code = RunSimCommand(*opts); });
}

}  // namespace dsloc::cli
