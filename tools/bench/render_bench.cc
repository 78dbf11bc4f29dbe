// Benchmark: frames per second of render + MP4 (H.264, MPEG-4 Part 2) encode at 1280x720 of the
// closed-loop fig6_global_to_local state: 1000 samples (global search), Jinny's 181-beam scan with
// corrupted flags, marking, measures, goals (figures in PERFORMANCE.md). Source: dsloc.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/png_image.h"
#include "scenarios/render/render_closed_loop.h"
#include "sim/render/frame_pipeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/video_file.h"

namespace dsloc {

constexpr int kW = 1280, kH = 720, kFrames = 90;
constexpr double kFps = 30.0, kFrom = 4.0;  // 90 frames from 4 s: 1000 samples, net in P17

// 90 consecutive video frames (3 s at 30 fps) of the fig6 closed loop, as `dsloc render` builds
// them.
const std::vector<FrameContent>& Contents() {
  static const std::vector<FrameContent> contents = [] {
    RunScenario s = LoadRunScenario(DSLOC_SOURCE_DIR "/scenarios/paper/fig6_global_to_local.yaml");
    const double until = kFrom + kFrames / kFps;
    s.sim.duration = until;
    std::vector<FrameContent> out;
    RunClosedLoopWithFrames(s, VideoSchedule(until, kFps), [&](std::int64_t k, FrameContent c) {
      if (k >= static_cast<std::int64_t>(kFrom * kFps)) out.push_back(std::move(c));
    });
    std::size_t particles = 0, beams = 0, corrupted = 0;
    for (const FrameContent& c : out) {
      particles += c.particles.size();
      for (const ScanDraw& d : c.scans) {
        beams += d.scan.ranges.size();
        for (auto f : d.corrupted) corrupted += f;
      }
    }
    std::fprintf(
        stderr, "fig6 frames %zu, per frame: %.0f particles, %.0f beams (%.1f corrupted)\n",
        out.size(), static_cast<double>(particles) / out.size(),
        static_cast<double>(beams) / out.size(), static_cast<double>(corrupted) / out.size());
    return out;
  }();
  return contents;
}

namespace {

std::string TempVideo() {
  return (std::filesystem::temp_directory_path() /
          ("dsloc_render_bench_" + std::to_string(::getpid()) + ".mp4"))
      .string();
}

void SetFps(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// GL scene + read-back only (no overlay, no encoding).
void BM_Scene(benchmark::State& state) {
  FrameRenderer r(kW, kH);
  cv::Mat bgra;
  std::size_t i = 0;
  for (auto _ : state) r.RenderScene(Contents()[i++ % kFrames], bgra);
  SetFps(state);
}

// BGRA -> BGR conversion plus panel, legend and scale bar.
void BM_Overlay(benchmark::State& state) {
  FrameRenderer r(kW, kH);
  cv::Mat bgra, bgr;
  r.RenderScene(Contents()[0], bgra);
  std::size_t i = 0;
  for (auto _ : state) {
    cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
    r.overlay().Paint(Contents()[i++ % kFrames], bgr);
  }
  SetFps(state);
}

// Encoding of already rendered frames.
void BM_Encode(benchmark::State& state, const char* codec, const char* preset) {
  FrameRenderer r(kW, kH);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 30; ++k) frames.push_back(r.Render(Contents()[static_cast<std::size_t>(k)]));
  const std::string path = TempVideo();
  {
    VideoFile video({path, codec, 30.0, kW, kH, preset, static_cast<int>(state.range(0))});
    std::size_t i = 0;
    for (auto _ : state) video.Write(frames[i++ % frames.size()]);
  }
  SetFps(state);
}

// Everything on one thread: render, overlay, encode.
void BM_RenderEncodeSerial(benchmark::State& state, const char* codec, const char* preset) {
  FrameRenderer r(kW, kH);
  const std::string path = TempVideo();
  {
    VideoFile video({path, codec, 30.0, kW, kH, preset, static_cast<int>(state.range(0))});
    std::size_t i = 0;
    for (auto _ : state) video.Write(r.Render(Contents()[i++ % kFrames]));
  }
  SetFps(state);
}

// The dsloc render path: GL on this thread, overlay + encode on the pipeline's worker.
void BM_RenderEncodePipelined(benchmark::State& state, const char* codec, const char* preset) {
  FrameRenderer r(kW, kH);
  const std::string path = TempVideo();
  {
    VideoFile video({path, codec, 30.0, kW, kH, preset, static_cast<int>(state.range(0))});
    FramePipeline pipeline(
        r, [&](std::int64_t, const cv::Mat& bgr) { video.Write(bgr); },
        static_cast<int>(state.range(1)));
    std::size_t i = 0;
    for (auto _ : state) pipeline.Submit(Contents()[i++ % kFrames]);
    pipeline.Finish();
  }
  SetFps(state);
}

BENCHMARK(BM_Scene)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Overlay)->Unit(benchmark::kMillisecond)->UseRealTime();
// Arguments: encoder threads (0: the encoder chooses), then the pipeline depth.
#define DSLOC_VIDEO_BENCH(fn, name, codec, preset, ...) \
  BENCHMARK_CAPTURE(fn, name, codec, preset)            \
      ->Args(__VA_ARGS__)                               \
      ->Unit(benchmark::kMillisecond)                   \
      ->UseRealTime()
DSLOC_VIDEO_BENCH(BM_Encode, avc1_superfast, "avc1", "superfast", {0});
DSLOC_VIDEO_BENCH(BM_Encode, avc1_ultrafast, "avc1", "ultrafast", {0});
DSLOC_VIDEO_BENCH(BM_Encode, avc1_medium, "avc1", "medium", {0});
DSLOC_VIDEO_BENCH(BM_Encode, mp4v, "mp4v", "superfast", {0});
DSLOC_VIDEO_BENCH(BM_RenderEncodeSerial, avc1_superfast, "avc1", "superfast", {0});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, avc1_superfast, "avc1", "superfast", {0, 3});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, avc1_superfast, "avc1", "superfast", {1, 3});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, avc1_superfast, "avc1", "superfast", {2, 3});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, avc1_ultrafast, "avc1", "ultrafast", {0, 3});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, avc1_medium, "avc1", "medium", {0, 3});
DSLOC_VIDEO_BENCH(BM_RenderEncodePipelined, mp4v, "mp4v", "superfast", {0, 3});

}  // namespace
}  // namespace dsloc

int main(int argc, char** argv) {
  // DSLOC_RENDER_BENCH_PNG=file.png writes one of the measured frames, to see what is drawn.
  if (const char* png = std::getenv("DSLOC_RENDER_BENCH_PNG")) {
    dsloc::FrameRenderer r(dsloc::kW, dsloc::kH);
    const cv::Mat f = r.Render(dsloc::Contents()[45]);
    dsloc::WriteFileAtomically(
        png, dsloc::EncodePng(f.cols, f.rows, dsloc::PngPixels::kBgr, f.data, f.step[0]));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
