// Rendering never changes the simulation: the trace hash of a run with frames equals RunSim's
// and the run's without frames; video time follows simulation time. Source:
// scenarios/render/render_run.h.
#include "scenarios/render/render_run.h"

#include <gtest/gtest.h>

#include "scenarios/sim_run.h"
#include "sim/render/frame_renderer.h"

namespace dsloc {
namespace {

const std::string kHall = std::string(DSLOC_SOURCE_DIR) + "/scenarios/examples/hall_walk.yaml";

TEST(RenderRun, TraceHashIsTheSameWithAndWithoutRendering) {
  SimScenario s = LoadSimScenario(kHall);
  s.duration = 3.0;
  const SimRunSummary plain = RunSim(s);
  const FramedRunSummary none = RunWithFrames(s, VideoSchedule(s.duration, 10.0), nullptr);
  FrameRenderer renderer(320, 180);
  std::int64_t rendered = 0;
  double last_time = -1.0;
  const FramedRunSummary drawn =
      RunWithFrames(s, VideoSchedule(s.duration, 10.0), [&](std::int64_t k, FrameContent c) {
        EXPECT_EQ(k, rendered);
        EXPECT_GT(c.time, last_time);
        EXPECT_NEAR(c.time, k / 10.0, 0.01);  // within one 100 Hz tick of k / fps
        EXPECT_FALSE(c.scans.empty() && k > 2);
        EXPECT_FALSE(c.marking.has_value());  // no localizer yet: panel says off
        last_time = c.time;
        renderer.Render(c);
        ++rendered;
      });
  EXPECT_EQ(plain.trace_hash, none.trace_hash);
  EXPECT_EQ(plain.trace_hash, drawn.trace_hash);
  EXPECT_EQ(plain.ticks, drawn.ticks);
  EXPECT_EQ(drawn.frames, 30);
  EXPECT_EQ(rendered, 30);
}

TEST(RenderRun, VideoTimeFollowsSimulationTime) {
  EXPECT_EQ(VideoSchedule(60.0, 30.0).frames, 1800);
  EXPECT_EQ(VideoSchedule(10.0, 25.0).frames, 250);
  SimScenario s = LoadSimScenario(kHall);
  s.duration = 2.0;
  std::vector<double> times;
  RunWithFrames(s, VideoSchedule(s.duration, 30.0),
                [&](std::int64_t, FrameContent c) { times.push_back(c.time); });
  ASSERT_EQ(times.size(), 60u);
  EXPECT_DOUBLE_EQ(times[0], 0.0);
  EXPECT_NEAR(times[30], 1.0, 1e-9);
  EXPECT_NEAR(times[59], 59.0 / 30.0, 0.01);
}

TEST(RenderRun, SnapshotIsOneFrameAtTheRequestedTime) {
  SimScenario s = LoadSimScenario(kHall);
  std::vector<double> times;
  const FramedRunSummary r = RunWithFrames(
      s, SnapshotSchedule(1.234), [&](std::int64_t, FrameContent c) { times.push_back(c.time); });
  ASSERT_EQ(times.size(), 1u);
  EXPECT_NEAR(times[0], 1.24, 1e-9);  // the first 100 Hz tick at or after 1.234 s
  EXPECT_EQ(r.ticks, 124);            // and the run stops there
}

}  // namespace
}  // namespace dsloc
