// Runs a closed-loop scenario and hands out frames with the live localizer state.
// Source: scenarios/closed_loop.h (the loop observed, never changed).
#include "scenarios/render/render_closed_loop.h"

#include <cmath>
#include <filesystem>

#include "sim/render/sim_frame_recorder.h"

namespace dsloc {
namespace {

constexpr double kTrailStep = 0.02;  // m between two stored trail points, as SimFrameRecorder
constexpr double kTrailJump = 1.0;   // m; a longer step between two updates starts a new trail

std::int64_t TickAtOrAfter(double t, int hz) {
  return static_cast<std::int64_t>(std::ceil(t * hz - 1e-9));
}

std::optional<double> Fraction(double percent) {
  if (!std::isfinite(percent)) return std::nullopt;
  return percent / 100.0;
}

}  // namespace

FrameContent WithLocalizerState(FrameContent c, const LoopRecord& r, const StatusThresholds& t,
                                const std::vector<Vec2>& estimated_trail,
                                const std::vector<Vec2>& goals) {
  c.particles.reserve(r.samples.size());
  for (const Sample& s : r.samples) c.particles.push_back({s.pose, s.weight});
  c.estimated_pose = r.step.best;
  c.estimated_trail = estimated_trail;
  c.path = r.path;
  c.goals = goals;
  c.marking = r.step.marking;
  c.measures.variance_m2 = r.step.status.variance_m2;
  c.measures.reliability = Fraction(r.step.status.reliability_percent);
  c.measures.corruption = Fraction(r.step.status.corruption_percent);
  c.measures.variance_threshold_m2 = t.variance_m2;
  c.measures.reliability_threshold = t.reliability_percent / 100.0;
  c.measures.corruption_threshold = t.corruption_percent / 100.0;
  return c;
}

FramedRunSummary RunClosedLoopWithFrames(const RunScenario& scenario, const FrameSchedule& schedule,
                                         const FrameCallback& on_frame,
                                         std::optional<std::uint64_t> seed) {
  RunScenario s = scenario;
  const int hz = s.sim.config.physics_hz;
  if (schedule.only_at) {
    s.sim.duration = std::min(s.sim.duration, (TickAtOrAfter(*schedule.only_at, hz) + 1.0) / hz);
  } else if (schedule.stop_after_last && schedule.frames > 0) {
    const double last = schedule.start + static_cast<double>(schedule.frames - 1) / schedule.fps;
    s.sim.duration = std::min(s.sim.duration, (TickAtOrAfter(last, hz) + 1.0) / hz);
  }
  const std::uint64_t shown_seed = seed.value_or(s.sim.config.seed);
  const std::string title = std::filesystem::path(s.sim.file).filename().string();
  auto frame_tick = [&](std::int64_t k) {
    if (schedule.only_at) return TickAtOrAfter(*schedule.only_at, hz);
    return TickAtOrAfter(schedule.start + static_cast<double>(k) / schedule.fps, hz);
  };
  std::optional<SimFrameRecorder> recorder;
  std::optional<LoopRecord> latest;
  std::vector<Vec2> estimated_trail;
  FramedRunSummary out;
  RunOptions options;
  options.seed = seed;
  options.record_samples = on_frame != nullptr;
  options.on_update = [&](const LoopRecord& r) {
    if (!on_frame) return;
    latest = r;
    // The trail follows the published position: while it is unknown (P17) the best sample
    // jumps between look-alike places, and a jump (kidnapping, respread) starts a new trail.
    if (!r.step.position) return;
    const Vec2 p = r.step.position->Translation();
    if (!estimated_trail.empty() && (estimated_trail.back() - p).Norm() > kTrailJump) {
      estimated_trail.clear();
    }
    if (estimated_trail.empty() || (estimated_trail.back() - p).Norm() >= kTrailStep) {
      estimated_trail.push_back(p);
    }
  };
  options.on_step = [&](const Simulation& sim, const std::vector<ScanEvent>& events) {
    out.ticks = sim.tick();
    if (!on_frame) {
      while (out.frames < schedule.frames && frame_tick(out.frames) <= sim.tick()) ++out.frames;
      return;
    }
    if (!recorder) recorder.emplace(sim.world(), s.sim.config.robot, shown_seed, title);
    for (const ScanEvent& e : events) {
      recorder->OnScan(e);
      if (e.laser == 0 && latest && latest->tick == e.tick) {
        recorder->MarkCorrupted(0, latest->corrupted);
      }
    }
    while (out.frames < schedule.frames && frame_tick(out.frames) <= sim.tick()) {
      FrameContent c = recorder->Frame(sim.robot(), sim.crowd(), sim.time());
      if (latest) {
        c = WithLocalizerState(std::move(c), *latest, s.localizer.thresholds, estimated_trail,
                               s.behaviour.goals);
      }
      on_frame(out.frames, std::move(c));
      ++out.frames;
    }
  };
  const RunResult r = RunClosedLoop(s, options);
  out.trace_hash = r.trace_hash;
  return out;
}

}  // namespace dsloc
