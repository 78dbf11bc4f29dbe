// The folder of a failed run: trace, clip before the first failed check, README.txt.
// Source: scenarios/artifacts/failure_artifacts.h; sim/render (FrameRenderer, VideoFile).
#include "scenarios/artifacts/failure_artifacts.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/input_error.h"
#include "scenarios/checked_run.h"
#include "scenarios/mcap/run_mcap.h"
#include "scenarios/render/render_closed_loop.h"
#include "sim/render/frame_pipeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/video_file.h"
#include "sim/trace.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError("cannot write " + path.string());
}

// Renders [from, to) s of the run into `path`; returns the frame count.
std::int64_t RenderClip(const RunScenario& scenario, std::uint64_t seed, double from, double to,
                        const ArtifactOptions& o, const std::filesystem::path& path) {
  VideoFile video({path.string(), "avc1", o.fps, o.width, o.height});
  FrameRenderer renderer(o.width, o.height);
  FramePipeline pipeline(renderer, [&](std::int64_t, const cv::Mat& bgr) { video.Write(bgr); });
  RunClosedLoopWithFrames(
      scenario, ClipSchedule(from, to, o.fps),
      [&](std::int64_t, FrameContent c) { pipeline.Submit(c); }, seed);
  pipeline.Finish();
  video.Commit();
  return video.frames();
}

std::string Readme(const ArtifactRun& run, const RunResult& r, const FirstFailure& first,
                   const FailureArtifacts& a, std::size_t rows, std::int64_t frames,
                   const ArtifactOptions& o) {
  std::ostringstream s;
  s << "dsloc run failed: " << run.scenario.name << ", seed " << run.seed << "\n"
    << "scenario: " << run.scenario_path << "\n"
    << "trace hash: " << HexDigest(r.trace_hash) << "\n\n"
    << "Reproduce (from the folder the run was started in):\n  " << run.command << "\n\n"
    << "Failed checks (the check names the expected value, after the colon the actual one):\n";
  for (const ExpectationResult& c : r.checks) {
    if (c.pass) continue;
    s << "  FAIL " << c.name << ": " << c.detail << "  ("
      << (c.failed_at_s ? "failed at " + FormatFixed(*c.failed_at_s) + " s"
                        : std::string("judged at the end of the run"))
      << ")\n";
  }
  s << "Passed checks:\n";
  for (const ExpectationResult& c : r.checks) {
    if (c.pass) s << "  PASS " << c.name << ": " << c.detail << "\n";
  }
  s << "\nFiles:\n"
    << "  trace.jsonl  " << rows
    << " rows, one JSON object per localizer update (as dsloc run --trace writes it)\n"
    << "  clip.mp4     H.264, " << o.width << "x" << o.height << ", " << FormatFixed(o.fps, 0)
    << " fps, " << frames << " frames: simulated time " << FormatFixed(a.clip_from_s) << " - "
    << FormatFixed(a.clip_to_s) << " s, the " << FormatFixed(o.clip_seconds, 0)
    << " s before the first failed check (" << r.checks[first.index].name << ", at "
    << FormatFixed(first.time_s) << " s)\n"
    << "  run.mcap     the whole run for Foxglove or Lichtblick (map, scans, poses, samples,\n"
    << "               transforms, pedestrians, marking and measures, net firings)\n";
  return s.str();
}

}  // namespace

std::string ArtifactFolderName(const std::string& scenario_path, std::uint64_t seed) {
  return std::filesystem::path(scenario_path).stem().string() + "_seed" + std::to_string(seed);
}

std::optional<FirstFailure> FirstFailedCheck(const std::vector<ExpectationResult>& checks,
                                             double run_end) {
  std::optional<FirstFailure> out;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    if (checks[i].pass) continue;
    const double t = std::clamp(checks[i].failed_at_s.value_or(run_end), 0.0, run_end);
    if (!out || t < out->time_s) out = FirstFailure{i, t};
  }
  return out;
}

FailureArtifacts WriteFailureArtifacts(const std::string& dir, const ArtifactRun& run,
                                       const ArtifactOptions& o) {
  if (!(o.clip_seconds > 0.0) || o.clip_seconds > 120.0) {
    throw InputError("artifacts: the clip length must be in (0, 120] s");
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0) {
    throw InputError("--artifacts " + dir + ": cannot create or write the folder");
  }
  RunScenario scenario = run.scenario;
  if (run.status_switching) scenario.localizer.status_switching = *run.status_switching;
  RunOptions ro;
  ro.seed = run.seed;
  const std::string name = ArtifactFolderName(run.scenario_path, run.seed);
  // The run again, recorded as MCAP on the way (the recorder only observes: the same run).
  const std::filesystem::path mcap =
      std::filesystem::path(dir) / ("." + name + ".mcap-" + std::to_string(::getpid()));
  RunResult r;
  try {
    r = WriteRunMcap(mcap.string(), scenario, ro);
  } catch (...) {
    std::filesystem::remove(mcap, ec);
    throw;
  }
  FailureArtifacts a;
  const std::optional<FirstFailure> first = FirstFailedCheck(r.checks, r.sim_seconds);
  if (!first) {
    std::filesystem::remove(mcap, ec);
    return a;
  }
  a.first_failed = r.checks[first->index].name;
  a.clip_to_s = first->time_s;
  a.clip_from_s = std::max(0.0, first->time_s - o.clip_seconds);
  const std::filesystem::path target = std::filesystem::path(dir) / name;
  const std::filesystem::path temp =
      std::filesystem::path(dir) / ("." + name + ".partial-" + std::to_string(::getpid()));
  std::filesystem::remove_all(temp, ec);
  std::filesystem::create_directory(temp);
  try {
    std::string trace;
    for (const LoopRecord& rec : r.records) trace += LoopRecordJson(rec) + "\n";
    WriteText(temp / "trace.jsonl", trace);
    std::filesystem::rename(mcap, temp / "run.mcap");
    // Frames of at least one frame period, so a failure at the very start still has a clip.
    const double to = std::max(a.clip_to_s, a.clip_from_s + 1.0 / o.fps);
    const std::int64_t frames =
        RenderClip(scenario, run.seed, a.clip_from_s, to, o, temp / "clip.mp4");
    std::string readme = Readme(run, r, *first, a, r.records.size(), frames, o);
    if (o.add_files) o.add_files(temp, run);
    for (const auto& e : std::filesystem::directory_iterator(temp)) {
      a.files.push_back(e.path().filename().string());
    }
    a.files.push_back("README.txt");
    std::sort(a.files.begin(), a.files.end());
    for (const std::string& f : a.files) {
      if (f != "trace.jsonl" && f != "clip.mp4" && f != "run.mcap" && f != "README.txt") {
        readme +=
            "  " + f + "  (" + std::to_string(std::filesystem::file_size(temp / f)) + " bytes)\n";
      }
    }
    WriteText(temp / "README.txt", readme);
    std::filesystem::remove_all(target, ec);
    std::filesystem::rename(temp, target);
  } catch (...) {
    std::filesystem::remove_all(temp, ec);
    std::filesystem::remove(mcap, ec);
    throw;
  }
  a.written = true;
  a.folder = target.string();
  return a;
}

}  // namespace dsloc
