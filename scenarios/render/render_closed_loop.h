// Runs a closed-loop scenario exactly as RunClosedLoop does, observing the loop only, and hands out
// frames at video frame times with the live localizer state (particles, estimate, marking, ...).
// Source: sim/render/README.md (closed-loop scenarios); scenarios/closed_loop.h.
#pragma once

#include <optional>
#include <vector>

#include "scenarios/closed_loop.h"
#include "scenarios/render/render_run.h"

namespace dsloc {

// `c` with the localizer's state of update `r`: samples as particles, the best estimate, marking,
// measures against the thresholds `t`, planned path, `goals`, and `estimated_trail` (the positions
// the net published).
FrameContent WithLocalizerState(FrameContent c, const LoopRecord& r, const StatusThresholds& t,
                                const std::vector<Vec2>& estimated_trail,
                                const std::vector<Vec2>& goals);

// Frame k shows the state after the first tick whose time is >= k / fps (frame 0: after tick 1,
// the loop has no state before its first step). With a snapshot schedule the run ends right after
// the frame. trace_hash is RunClosedLoop's (rendering never changes the run).
FramedRunSummary RunClosedLoopWithFrames(const RunScenario& scenario, const FrameSchedule& schedule,
                                         const FrameCallback& on_frame,
                                         std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace dsloc
