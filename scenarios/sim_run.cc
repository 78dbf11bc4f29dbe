// Runs the simulation part of a scenario headless.
// Source: dsloc `sim` command.
#include "scenarios/sim_run.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/trace.h"

namespace dsloc {

SimRunSummary RunSim(const SimScenario& scenario, const TraceSink& sink,
                     const ScanObserver& observe) {
  Simulation sim(scenario.config);
  SimRunSummary out;
  TraceHash hash;
  const auto total_ticks =
      static_cast<std::int64_t>(std::llround(scenario.duration * sim.physics_hz()));
  hash.AddRun(scenario.config.seed, sim.physics_hz(), total_ticks);
  const auto& lasers = scenario.config.robot.lasers;
  while (sim.tick() < total_ticks) {
    sim.Command(scenario.motion.At(sim.time()));
    const std::vector<ScanEvent> events = sim.Step();
    hash.AddTick(sim);
    for (const ScanEvent& e : events) {
      const int people = sim.crowd().ActiveCount();
      hash.AddScan(e);
      ++out.scans;
      out.pedestrian_hits += e.scan.stats.pedestrian_hits;
      if (sink)
        sink(TraceLine(e, lasers[static_cast<std::size_t>(e.laser)].name, sim.time(), people));
      if (observe) observe(sim, e);
    }
    out.max_pedestrians = std::max(out.max_pedestrians, sim.crowd().ActiveCount());
  }
  out.ticks = sim.tick();
  out.sim_seconds = sim.time();
  out.trace_hash = hash.Digest();
  out.final_true = sim.robot().TruePose();
  out.final_odometry = sim.robot().OdometryPose();
  out.odometry_error = Distance(out.final_true, out.final_odometry);
  return out;
}

}  // namespace dsloc
