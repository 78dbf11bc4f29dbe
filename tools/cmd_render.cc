// `dsloc render`: a scenario's run rendered off-screen to MP4, PNG frames or one PNG snapshot.
// Source: sim/render/README.md (headless rendering and video).
#include "tools/cmd_render.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/png_image.h"
#include "scenarios/render/renderable_scenario.h"
#include "sim/render/frame_pipeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/video_file.h"
#include "sim/trace.h"
#include "tools/cli_common.h"

namespace dsloc::cli {
namespace {

struct RenderOptions {
  std::string scenario;
  std::string output;
  double fps = 30.0;
  std::string size = "1280x720";
  int every = 1;
  std::string frames_dir;
  std::optional<double> snapshot;
  std::string codec = "avc1";
  std::string preset = VideoSpec{}.preset;
  int encoder_threads = 0;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  bool no_progress = false;
};

std::pair<int, int> ParseSize(const std::string& text) {
  static const std::regex kSize("^([0-9]{1,5})x([0-9]{1,5})$");
  std::smatch m;
  if (!std::regex_match(text, m, kSize)) {
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  const int w = std::stoi(m[1].str()), h = std::stoi(m[2].str());
  const std::string problem = FrameSizeProblem(w, h);
  if (!problem.empty()) throw InputError("--size " + text + ": " + problem);
  return {w, h};
}

void RequireWritableFolder(const std::filesystem::path& file) {
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec) || ::access(dir.c_str(), W_OK) != 0) {
    throw InputError("cannot write " + file.string() + ": folder " + dir.string() +
                     " is missing or not writable");
  }
}

class ProgressBar {
 public:
  ProgressBar(std::int64_t total, bool on) : total_(total), on_(on && total > 1) {}
  void Update(std::int64_t done) {
    if (!on_) return;
    const int pct = static_cast<int>(100 * done / total_);
    if (pct == last_) return;
    last_ = pct;
    const int filled = pct * 30 / 100;
    std::fprintf(stderr, "\rrender [%s%s] %3d%% %lld/%lld frames", std::string(filled, '#').c_str(),
                 std::string(30 - filled, '.').c_str(), pct, static_cast<long long>(done),
                 static_cast<long long>(total_));
    if (done >= total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::int64_t total_;
  bool on_;
  int last_ = -1;
};

int Snapshot(const RenderOptions& o, const RenderableScenario& scenario, int w, int h) {
  const SimScenario& s = scenario.sim;
  const double t = *o.snapshot;
  if (!std::isfinite(t) || t < 0.0 || t > s.duration) {
    throw InputError("--snapshot: time must be within the run, 0 .. " + std::to_string(s.duration) +
                     " s");
  }
  if (o.output.empty() || std::filesystem::path(o.output).extension() != ".png") {
    throw InputError("--snapshot writes one PNG: give -o FILE.png");
  }
  if (!o.frames_dir.empty()) throw InputError("--snapshot and --frames-dir do not go together");
  RequireWritableFolder(o.output);
  FrameRenderer renderer(w, h);
  cv::Mat frame;
  double shown = 0.0;
  scenario.Run(SnapshotSchedule(t), [&](std::int64_t, FrameContent c) {
    shown = c.time;
    frame = renderer.Render(c);
  });
  if (frame.empty()) throw InputError("--snapshot: no frame at " + std::to_string(t) + " s");
  WriteFileAtomically(
      o.output, EncodePng(frame.cols, frame.rows, PngPixels::kBgr, frame.data, frame.step[0]));
  std::cout << "snapshot      " << o.output << " at t = " << shown << " s (" << w << "x" << h
            << ")\n";
  return kExitOk;
}

int RunRenderCommand(const RenderOptions& o) {
  const auto [w, h] = ParseSize(o.size);
  if (o.every < 1) throw InputError("--every: expected an integer >= 1");
  RenderableScenario scenario = LoadRenderableScenario(o.scenario);
  SimScenario& s = scenario.sim;
  PrepareOutputs({o.output}, SimScenarioFiles(s));
  if (o.seed) s.config.seed = *o.seed;
  scenario.seed = o.seed;
  if (o.duration) {
    const std::string bad = DurationProblem(*o.duration, s.config.physics_hz);
    if (!bad.empty()) throw InputError("--duration: expected " + bad);
    s.duration = *o.duration;
  }
  if (o.snapshot) return Snapshot(o, scenario, w, h);
  if (o.output.empty() && o.frames_dir.empty()) {
    throw InputError("nothing to write: give -o VIDEO.mp4 and/or --frames-dir DIR");
  }
  const VideoSpec spec{o.output, o.codec, o.fps, w, h, o.preset, o.encoder_threads};
  if (!o.output.empty()) {
    const std::string problem = VideoSpecProblem(spec);
    if (!problem.empty()) throw InputError(problem);
  } else if (!(o.fps > 0.0) || !std::isfinite(o.fps) || o.fps > 1000.0) {
    throw InputError("--fps must be a finite number in (0, 1000]");
  }
  if (!o.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames_dir, ec);
    RequireWritableFolder(std::filesystem::path(o.frames_dir) / "frame.png");
  }
  std::unique_ptr<VideoFile> video;
  if (!o.output.empty()) video = std::make_unique<VideoFile>(spec);
  const FrameSchedule schedule = VideoSchedule(s.duration, o.fps);
  ProgressBar progress(schedule.frames, !o.no_progress);
  FrameRenderer renderer(w, h);
  const std::string frames_dir = o.frames_dir;
  const int every = o.every;
  FramePipeline pipeline(renderer, [&](std::int64_t i, const cv::Mat& bgr) {
    if (video) video->Write(bgr);
    if (!frames_dir.empty() && i % every == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(i));
      const std::string path = (std::filesystem::path(frames_dir) / name).string();
      WriteFileAtomically(path,
                          EncodePng(bgr.cols, bgr.rows, PngPixels::kBgr, bgr.data, bgr.step[0]));
    }
    progress.Update(i + 1);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const FramedRunSummary r =
      scenario.Run(schedule, [&](std::int64_t, FrameContent c) { pipeline.Submit(c); });
  pipeline.Finish();
  if (video) video->Commit();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "scenario      " << o.scenario << "\n"
            << "seed          " << s.config.seed << "\n"
            << "frames        " << r.frames << " at " << o.fps << " fps, " << w << "x" << h << "\n";
  if (video)
    std::cout << "video         " << o.output << " (" << o.codec << ": "
              << CodecDescription(o.codec) << ")\n";
  if (!frames_dir.empty())
    std::cout << "png frames    " << frames_dir << " (every " << every << ")\n";
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.3f s (%.1f frames/s)", wall,
                wall > 0 ? r.frames / wall : 0.0);
  std::cout << "wall time     " << rate << "\n"
            << "trace hash    " << HexDigest(r.trace_hash) << "\n";
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a scenario's run off-screen (OSMesa) to MP4, PNG frames or a snapshot");
  sub->add_option("scenario", opts->scenario, "Scenario YAML file")->required();
  sub->add_option("-o,--output", opts->output,
                  "Video file (.mp4/.mkv/.avi), or the PNG of --snapshot");
  sub->add_option("--fps", opts->fps, "Video frames per second of simulated time (default 30)");
  sub->add_option("--size", opts->size, "Frame size WIDTHxHEIGHT, even numbers (default 1280x720)");
  sub->add_option("--every", opts->every, "With --frames-dir: write every N-th frame as PNG");
  sub->add_option("--frames-dir", opts->frames_dir, "Also write frames as PNG into this folder");
  sub->add_option("--snapshot", opts->snapshot, "Write one PNG (-o FILE.png) at this time (s)");
  sub->add_option("--codec", opts->codec,
                  "avc1 (default: H.264, plays in browsers), mp4v (MPEG-4 Part 2) or mjpg");
  sub->add_option("--preset", opts->preset,
                  "H.264 speed preset, ultrafast ... veryslow: slower compresses better (default " +
                      VideoSpec{}.preset + ")");
  sub->add_option("--encoder-threads", opts->encoder_threads,
                  "Encoder threads, 0 (default): the encoder chooses");
  AddSeedOption(sub, opts->seed, "Override the scenario's seed");
  sub->add_option("--duration", opts->duration, "Override the simulated duration (s)");
  sub->add_flag("--no-progress", opts->no_progress, "No progress bar on stderr");
  sub->callback([opts, &exit_code] {
    try {
      exit_code = RunRenderCommand(*opts);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&
                 e) {  // OSMesa, FFmpeg or OpenCV failures, a library that cannot be loaded
      throw InputError(std::string("render: ") + e.what());
    }
  });
}

}  // namespace dsloc::cli
