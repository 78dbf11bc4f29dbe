// Runs a scenario's simulation exactly as RunSim does and hands out a frame per video frame time,
// observing the Simulation (never mutating it): the trace hash does not depend on rendering.
// Source: sim/render/README.md (rendering only reads the simulation); README.md (Determinism).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "scenarios/sim_scenario.h"
#include "sim/render/frame_content.h"

namespace dsloc {

// Frame k shows the state at the first tick whose time is >= start + k / fps.
struct FrameSchedule {
  double fps = 30.0;
  std::int64_t frames = 0;        // frames 0 .. frames-1
  std::optional<double> only_at;  // a single frame at this time (s); the run stops after it
  double start = 0.0;             // s, the time of frame 0
  bool stop_after_last = false;   // the run stops after the last frame (a clip)
};

// A video of the whole run: round(duration * fps) frames (60 s at 30 fps = 1800).
FrameSchedule VideoSchedule(double duration, double fps);
FrameSchedule SnapshotSchedule(double time);
// A clip of [from, to) s: round((to - from) * fps) frames (at least 1) from `from`, the run
// stopped after the last one.
FrameSchedule ClipSchedule(double from, double to, double fps);

struct FramedRunSummary {
  std::int64_t ticks = 0;
  std::int64_t frames = 0;
  std::uint64_t trace_hash = 0;  // as RunSim's (same scans, same order)
};

// `on_frame` may be null (no frames built at all).
using FrameCallback = std::function<void(std::int64_t index, FrameContent content)>;
FramedRunSummary RunWithFrames(const SimScenario& scenario, const FrameSchedule& schedule,
                               const FrameCallback& on_frame);

}  // namespace dsloc
