// Benchmark: frames per second of render + MP4 (mp4v) encode at 1280x720 in the exhibition hall
// with 1000 particles and Jinny's 181-beam scan (issue 6: bar >= 100 fps, target >= 200 fps).
// The particles are synthetic (around the robot) until the localizer fills them. Source: dsloc.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/random.h"
#include "robots/robot_yaml.h"
#include "sim/render/frame_pipeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/sim_frame_recorder.h"
#include "sim/render/video_file.h"
#include "sim/simulation.h"
#include "sim/world_yaml.h"

namespace dsloc {

constexpr int kW = 1280, kH = 720, kFrames = 90;

// 90 consecutive frames (3 s at 30 fps) of Jinny driving through the hall among 12 walkers, each
// with 1000 particles scattered around the true pose and a marking and measures to draw.
const std::vector<FrameContent>& Contents() {
  static const std::vector<FrameContent> contents = [] {
    SimConfig c;
    c.world = LoadWorld(DSLOC_SOURCE_DIR "/sim/worlds/exhibition_hall.yaml");
    c.robot = LoadRobot(DSLOC_SOURCE_DIR "/robots/jinny.yaml");
    c.start = {4.0, 6.5, 1.5707963};
    c.seed = 3;
    for (int i = 0; i < 12; ++i) {
      WalkerSpec w;
      const double lane = 1.2 + 7.6 * ((i * 37) % 100) / 100.0;
      w.start = {lane, 2.0 + 2.6 * i};
      w.route = {{lane, 33.5}, {10.0 - lane, 33.5}, {10.0 - lane, 1.5}, {lane, 1.5}};
      c.crowd.walkers.push_back(w);
    }
    Simulation sim(c);
    SimFrameRecorder recorder(sim.world(), c.robot, c.seed, "render_bench");
    Rng rng(11);
    std::vector<FrameContent> out;
    sim.Command({0.6, 0.0, 0.15});
    while (static_cast<int>(out.size()) < kFrames) {
      for (const ScanEvent& e : sim.Step()) recorder.OnScan(e);
      if (sim.tick() % 3 != 0) continue;  // 100 Hz physics, 33.3 Hz frames
      const RobotBody& robot = sim.robot();
      FrameContent f = recorder.Frame(robot, sim.crowd(), sim.time());
      const Pose2 p = robot.TruePose();
      for (int i = 0; i < 1000; ++i) {
        f.particles.push_back({{p.x + rng.Normal(0.0, 0.8), p.y + rng.Normal(0.0, 0.8),
                                p.theta + rng.Normal(0.0, 0.4)},
                               rng.Uniform()});
      }
      f.estimated_pose = Pose2{p.x + 0.1, p.y - 0.05, p.theta + 0.05};
      f.marking = std::vector<std::string>{"P2", "P3", "P5", "P7", "P10", "P12", "P16"};
      f.measures.variance_m2 = 1.44;
      f.measures.reliability = 0.99;
      f.measures.corruption = 0.013;
      if (!f.scans.empty()) {
        f.scans[0].corrupted.assign(f.scans[0].scan.ranges.size(), 0);
        for (std::size_t b = 0; b < f.scans[0].corrupted.size(); b += 7)
          f.scans[0].corrupted[b] = 1;
      }
      out.push_back(std::move(f));
    }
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

// mp4v encoding of already rendered frames.
void BM_Encode(benchmark::State& state) {
  FrameRenderer r(kW, kH);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 30; ++k) frames.push_back(r.Render(Contents()[static_cast<std::size_t>(k)]));
  const std::string path = TempVideo();
  {
    VideoFile video({path, "mp4v", 30.0, kW, kH});
    std::size_t i = 0;
    for (auto _ : state) video.Write(frames[i++ % frames.size()]);
  }
  SetFps(state);
}

// Everything on one thread: render, overlay, encode.
void BM_RenderEncodeSerial(benchmark::State& state) {
  FrameRenderer r(kW, kH);
  const std::string path = TempVideo();
  {
    VideoFile video({path, "mp4v", 30.0, kW, kH});
    std::size_t i = 0;
    for (auto _ : state) video.Write(r.Render(Contents()[i++ % kFrames]));
  }
  SetFps(state);
}

// The dsloc render path: GL on this thread, overlay + encode on the pipeline's worker.
void BM_RenderEncodePipelined(benchmark::State& state) {
  FrameRenderer r(kW, kH);
  const std::string path = TempVideo();
  {
    VideoFile video({path, "mp4v", 30.0, kW, kH});
    FramePipeline pipeline(
        r, [&](std::int64_t, const cv::Mat& bgr) { video.Write(bgr); },
        static_cast<int>(state.range(0)));
    std::size_t i = 0;
    for (auto _ : state) pipeline.Submit(Contents()[i++ % kFrames]);
    pipeline.Finish();
  }
  SetFps(state);
}

BENCHMARK(BM_Scene)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Overlay)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Encode)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderEncodeSerial)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderEncodePipelined)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dsloc

int main(int argc, char** argv) {
  // DSLOC_RENDER_BENCH_PNG=file.png writes one of the measured frames, to see what is drawn.
  if (const char* png = std::getenv("DSLOC_RENDER_BENCH_PNG")) {
    dsloc::FrameRenderer r(dsloc::kW, dsloc::kH);
    cv::imwrite(png, r.Render(dsloc::Contents()[45]));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
