// Test helpers for sweeps: a per-test folder, a short closed-loop scenario (3 s, two walkers) and
// a small sweep spec over it, written inline. Source: dsloc sweep tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dsloc::testing_sweep {

// A fresh folder for the running test (CTest runs test cases in parallel).
inline std::string TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "dsloc_sweep_" + info->test_suite_name() + "_" +
                          info->name() + "_" + std::to_string(getpid()) + "/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The whole file at `path` ("" when it cannot be read).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Jinny drives 0.9 m past two walkers in the exhibition hall, from a known pose.
inline std::string TinyScenario(const std::string& dir) {
  return Write(dir + "tiny.yaml",
               std::string("world: ") + DSLOC_SOURCE_DIR + "/sim/worlds/exhibition_hall.yaml\n" +
                   "robot: " + DSLOC_SOURCE_DIR + "/robots/jinny.yaml\n" +
                   "start: [5.0, 18.0, 90]\nduration: 3\n"
                   "motion:\n  segments: [{duration: 3, vx: 0.3}]\n"
                   "localization:\n  initial_pose: known\n  samples: {global: 200, local: 100}\n"
                   "pedestrians:\n  walkers:\n"
                   "    - {start: [4.0, 20.5], radius: 0.3, speed: 0.8, route: [[4.0, 25]]}\n"
                   "    - {start: [6.0, 20.5], radius: 0.3, speed: 0.8, route: [[6.0, 25]]}\n"
                   "expect:\n  pose_error: {final_below: 0.3}\n");
}

// 2 x 2 grid x 2 seeds = 8 jobs over tiny.yaml (next to the spec).
inline std::string TinySpec(const std::string& dir, const std::string& name = "spec.yaml",
                            int seeds = 2) {
  TinyScenario(dir);
  return Write(dir + name,
               "scenarios: [tiny.yaml]\n"
               "grid:\n"
               "  thresholds.corruption_percent: [30, 50]\n"
               "  crowd.size: [0, 2]\n"
               "seeds: {from: 1, count: " +
                   std::to_string(seeds) +
                   "}\n"
                   "metrics: [final_error_m, max_error_m, max_corruption_percent]\n");
}

}  // namespace dsloc::testing_sweep
