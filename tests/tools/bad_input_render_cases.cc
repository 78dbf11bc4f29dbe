// Bad-input table, the outputs of `dsloc render`: a video onto its input, into a FIFO, and the
// encoder's options out of range, with no file left behind. Source: sim/render/video_file.h.
#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {

std::vector<Case> RenderCases() {
  return {{"output",
           "render_video_onto_scenario",
           {},
           "",
           "render sim.yaml -o sim.yaml",
           2,
           "is the input file",
           {"sim.yaml"}},
          {"output",
           "render_video_into_fifo",
           {},
           "mkfifo v.mp4",
           "render sim.yaml -o v.mp4",
           2,
           "not a device or FIFO",
           {"v.mp4"}},
          {"output",
           "render_unknown_preset",
           {},
           "",
           "render sim.yaml -o v.mp4 --preset quick",
           2,
           "unknown H.264 preset 'quick'",
           {},
           {"v.mp4"}},
          {"output",
           "render_negative_encoder_threads",
           {},
           "",
           "render sim.yaml -o v.mp4 --encoder-threads -1",
           2,
           "encoder threads must be an integer in [0, 64]",
           {},
           {"v.mp4"}}};
}

}  // namespace dsloc::bad_input
