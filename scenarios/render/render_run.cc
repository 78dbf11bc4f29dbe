// Runs a scenario's simulation as RunSim does and hands out frames at video frame times.
// Source: dsloc rendering rules (video time follows simulation time).
#include "scenarios/render/render_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "sim/render/sim_frame_recorder.h"
#include "sim/trace.h"

namespace dsloc {
namespace {

// The first tick at or after time t (a hair of tolerance for k / fps landing on a tick).
std::int64_t TickAtOrAfter(double t, int hz) {
  return static_cast<std::int64_t>(std::ceil(t * hz - 1e-9));
}

}  // namespace

FrameSchedule VideoSchedule(double duration, double fps) {
  FrameSchedule s;
  s.fps = fps;
  s.frames = static_cast<std::int64_t>(std::llround(duration * fps));
  return s;
}

FrameSchedule SnapshotSchedule(double time) {
  FrameSchedule s;
  s.frames = 1;
  s.only_at = time;
  return s;
}

FrameSchedule ClipSchedule(double from, double to, double fps) {
  FrameSchedule s;
  s.fps = fps;
  s.start = from;
  s.frames = std::max<std::int64_t>(1, std::llround((to - from) * fps));
  s.stop_after_last = true;
  return s;
}

FramedRunSummary RunWithFrames(const SimScenario& scenario, const FrameSchedule& schedule,
                               const FrameCallback& on_frame) {
  Simulation sim(scenario.config);
  const int hz = sim.physics_hz();
  TraceHash hash;
  const auto total_ticks = static_cast<std::int64_t>(std::llround(scenario.duration * hz));
  hash.AddRun(scenario.config.seed, hz, total_ticks);
  SimFrameRecorder recorder(sim.world(), scenario.config.robot, scenario.config.seed,
                            std::filesystem::path(scenario.file).filename().string());
  auto frame_tick = [&](std::int64_t k) {
    if (schedule.only_at) return TickAtOrAfter(*schedule.only_at, hz);
    return TickAtOrAfter(schedule.start + static_cast<double>(k) / schedule.fps, hz);
  };
  FramedRunSummary out;
  auto emit = [&] {
    while (out.frames < schedule.frames && frame_tick(out.frames) <= sim.tick()) {
      // The recorder only reads the robot and the crowd.
      const RobotBody& robot = sim.robot();
      if (on_frame) on_frame(out.frames, recorder.Frame(robot, sim.crowd(), sim.time()));
      ++out.frames;
    }
  };
  emit();
  while (sim.tick() < total_ticks) {
    if ((schedule.only_at || schedule.stop_after_last) && out.frames >= schedule.frames) break;
    sim.Command(scenario.motion.At(sim.time()));
    const std::vector<ScanEvent> events = sim.Step();
    hash.AddTick(sim);
    for (const ScanEvent& e : events) {
      hash.AddScan(e);
      recorder.OnScan(e);
    }
    emit();
  }
  out.ticks = sim.tick();
  out.trace_hash = hash.Digest();
  return out;
}

}  // namespace dsloc
