// A scenario file to render: simulation-only (as `dsloc sim` runs it) or closed loop (as
// `dsloc run` does), loaded once and run with frames at video frame times.
// Source: scenarios/README.md (the two kinds of scenario files).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scenarios/render/render_closed_loop.h"
#include "scenarios/render/render_run.h"

namespace dsloc {

struct RenderableScenario {
  SimScenario sim;                  // the simulation part (duration, seed, physics rate)
  std::optional<RunScenario> loop;  // set for closed-loop files
  std::optional<std::uint64_t> seed;

  // The run with `sim`'s duration; a closed loop with `seed` when set.
  FramedRunSummary Run(const FrameSchedule& schedule, const FrameCallback& on_frame) const;
};

// Simulation-only files load as such; any other file must be a closed-loop scenario (its error is
// the one reported: it knows every key).
RenderableScenario LoadRenderableScenario(const std::string& path);

}  // namespace dsloc
