// A scenario file to render, simulation-only or closed loop.
// Source: scenarios/README.md.
#include "scenarios/render/renderable_scenario.h"

#include "core/io/input_error.h"

namespace dsloc {

FramedRunSummary RenderableScenario::Run(const FrameSchedule& schedule,
                                         const FrameCallback& on_frame) const {
  if (!loop) return RunWithFrames(sim, schedule, on_frame);
  RunScenario s = *loop;
  s.sim.duration = sim.duration;
  return RunClosedLoopWithFrames(s, schedule, on_frame, seed);
}

RenderableScenario LoadRenderableScenario(const std::string& path) {
  RenderableScenario r;
  try {
    r.sim = LoadSimScenario(path);
    return r;
  } catch (const InputError&) {
  }
  r.loop = LoadRunScenario(path);
  r.sim = r.loop->sim;
  return r;
}

}  // namespace dsloc
