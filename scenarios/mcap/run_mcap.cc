// MCAP export of closed-loop runs, simulation-only runs and log replays.
// Source: scenarios/mcap/run_mcap.h.
#include "scenarios/mcap/run_mcap.h"

#include <memory>
#include <utility>

#include "scenarios/checked_run.h"

namespace dsloc {
namespace {

constexpr double kSimMapResolution = 0.05;  // m, as a closed-loop scenario's default
constexpr double kMapMargin = 0.5;          // m, as RunClosedLoop rasterises

}  // namespace

void RecordClosedLoop(McapRecorder& recorder, const RunScenario& scenario, RunOptions& options) {
  auto before = std::move(options.on_observe);
  auto first = std::make_shared<bool>(true);
  const Pose2 laser = scenario.sim.config.robot.lasers.front().pose;
  options.on_observe = [&recorder, before, first, laser](const LoopRecord& r, const LoopView& v) {
    if (before) before(r, v);
    if (*first) {
      recorder.Map(v.map);
      *first = false;
    }
    const std::uint64_t ns = TickNs(r.tick, v.sim.physics_hz());
    recorder.Localizer(ns, r.step, v.localizer, r.odometry);
    recorder.Pose(ns, "/pose/true", r.truth);
    recorder.Pose(ns, "/pose/odometry", r.odometry);
    recorder.Transforms(ns, r.odometry, laser);
    recorder.Scan(ns, v.event.scan.scan);
    recorder.Pedestrians(ns, v.sim.crowd().States());
  };
}

RunResult WriteRunMcap(const std::string& path, const RunScenario& scenario, RunOptions options,
                       const McapExportOptions& mcap) {
  McapRecorder recorder(path, mcap);
  RecordClosedLoop(recorder, scenario, options);
  RunResult result = RunAndCheck(scenario, options);
  recorder.Close();
  return result;
}

SimRunSummary WriteSimMcap(const std::string& path, const SimScenario& scenario,
                           const TraceSink& sink, const McapExportOptions& mcap) {
  McapRecorder recorder(path, mcap);
  const Pose2 laser = scenario.config.robot.lasers.front().pose;
  bool first = true;
  const SimRunSummary summary =
      RunSim(scenario, sink, [&](const Simulation& sim, const ScanEvent& e) {
        if (first) {
          recorder.Map(sim.world().Rasterize(kSimMapResolution, kMapMargin));
          first = false;
        }
        if (e.laser != 0) return;
        const std::uint64_t ns = TickNs(e.tick, sim.physics_hz());
        recorder.Pose(ns, "/pose/true", e.true_pose);
        recorder.Pose(ns, "/pose/odometry", e.odometry_pose);
        recorder.Transforms(ns, e.odometry_pose, laser);
        recorder.Scan(ns, e.scan.scan);
        recorder.Pedestrians(ns, sim.crowd().States());
      });
  recorder.Close();
  return summary;
}

ReplayResult WriteReplayMcap(const std::string& path, const MapSource& source,
                             const OccupancyGrid& map, ReplayOptions options,
                             const McapExportOptions& mcap) {
  McapRecorder recorder(path, mcap);
  recorder.Map(map);
  auto before = std::move(options.on_scan);
  options.on_scan = [&](std::size_t i, const Pose2& odometry, const LocalizerStep& step,
                        const DiscreteStatusLocalizer& loc) {
    if (before) before(i, odometry, step, loc);
    const std::uint64_t ns = SecondsNs(source.times[i]);
    recorder.Localizer(ns, step, loc, odometry);
    recorder.Pose(ns, "/pose/reference", source.reference[i]);
    recorder.Pose(ns, "/pose/odometry", odometry, "odom");
    recorder.Transforms(ns, odometry, source.laser_mount);
    recorder.Scan(ns, source.inputs[i].scan);
  };
  ReplayResult result = ReplayLog(source, map, options);
  recorder.Close();
  return result;
}

}  // namespace dsloc
