// Golden fingerprints of every shipped scenario, through the dsloc program: closed-loop trace
// hashes (paper), simulation trace hashes (examples, mapping), map build and replay outputs.
// Source: dsloc determinism rules (a change that moves one says why in its commit).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using testing_cli::RunCli;

const std::string kSrc = DSLOC_SOURCE_DIR;

std::string Hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// FNV-1a 64 of a byte string: the fingerprint of outputs that carry no trace hash of their own.
std::string Fingerprint(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return Hex(h);
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json RunJson(const std::string& args) {
  const auto r = RunCli(args + " --json");
  EXPECT_LE(r.exit_code, 1) << args << "\n" << r.err;
  return nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
}

struct Golden {
  const char* file;  // under scenarios/
  std::uint64_t seed;
  const char* hash;
};

class ClosedLoopGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(ClosedLoopGolden, TraceHashIsPinned) {
  const Golden g = GetParam();
  const auto j =
      RunJson("run " + kSrc + "/scenarios/" + g.file + " --seed " + std::to_string(g.seed));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["trace_hash"].get<std::string>(), g.hash) << g.file << " seed " << g.seed;
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(Paper, ClosedLoopGolden, ::testing::Values(
    Golden{"paper/fig6_global_to_local.yaml", 1, "54240555da52a3e3"},
    Golden{"paper/fig6_global_to_local.yaml", 2, "c96ea468663d83b2"},
    Golden{"paper/fig6_global_to_local.yaml", 3, "bab3292b52e1142b"},
    Golden{"paper/fig8_crowd.yaml", 1, "8d4fe9d78ba1dabd"},
    Golden{"paper/fig8_crowd.yaml", 2, "dd2fd8a781aab608"},
    Golden{"paper/fig8_crowd.yaml", 3, "216ed053fc2d766c"},
    Golden{"paper/kidnapped.yaml", 1, "6bf5f51c625a7113"},
    Golden{"paper/kidnapped.yaml", 2, "eac72918fb3b6355"},
    Golden{"paper/kidnapped.yaml", 3, "75575b145eda0b78"},
    Golden{"paper/polygonal_office.yaml", 1, "4ce1cf24f6743f4d"},
    Golden{"paper/polygonal_office.yaml", 2, "14ca1a92260aad0e"},
    Golden{"paper/polygonal_office.yaml", 3, "94eed2f6a4120f45"},
    Golden{"paper/psr2_delivery.yaml", 1, "8d71a241834a94e7"},
    Golden{"paper/psr2_delivery.yaml", 2, "1a4884f58c0946e4"},
    Golden{"paper/psr2_delivery.yaml", 3, "58d822efd84e1bee"}));
// clang-format on

class SimGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(SimGolden, TraceHashIsPinned) {
  const Golden g = GetParam();
  const auto j =
      RunJson("sim " + kSrc + "/scenarios/" + g.file + " --seed " + std::to_string(g.seed));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["trace_hash"].get<std::string>(), g.hash) << g.file << " seed " << g.seed;
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(Sim, SimGolden, ::testing::Values(
    Golden{"examples/hall_walk.yaml", 1, "9350f520c3f703ee"},
    Golden{"examples/hall_walk.yaml", 2, "b7a53b333ed4b2ae"},
    Golden{"examples/hall_walk.yaml", 3, "5c4261303e0c9ab3"},
    Golden{"mapping/fig5_map_building.yaml", 1, "84d96af15044c349"},
    Golden{"mapping/fig5_map_building.yaml", 2, "045cd22de5525ae0"},
    Golden{"mapping/fig5_map_building.yaml", 3, "5ffb0030387f7777"}));
// clang-format on

// The Fig. 5 map built by scan registration (and from odometry alone): the PGM's bytes.
TEST(MapBuildGolden, Fig5MapsArePinned) {
  const std::string dir = ::testing::TempDir();
  const std::string in = kSrc + "/scenarios/mapping/fig5_map_building.yaml";
  ASSERT_EQ(RunCli("map build " + in + " -o " + dir + "golden_reg.yaml").exit_code, 0);
  ASSERT_EQ(
      RunCli("map build " + in + " --no-registration -o " + dir + "golden_odo.yaml").exit_code, 0);
  EXPECT_EQ(Fingerprint(ReadFile(dir + "golden_reg.pgm")), "34625695a1aad30c");
  EXPECT_EQ(Fingerprint(ReadFile(dir + "golden_odo.pgm")), "0185a024e96dfd76");
}

// Replay of the simulated Fig. 5 run on its reference map with the CARMEN settings: the marking
// timeline (scan index and marking), the first P16 and the error figures, formatted canonically.
class ReplayGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(ReplayGolden, TimelineIsPinned) {
  const Golden g = GetParam();
  const std::string dir = ::testing::TempDir();
  const std::string in = kSrc + "/scenarios/mapping/fig5_map_building.yaml";
  const std::string map = dir + "golden_ref_" + std::to_string(g.seed) + ".yaml";
  ASSERT_EQ(RunCli("map build " + in + " --poses reference -o " + map).exit_code, 0);
  const auto j = RunJson("replay " + in + " --map " + map + " --quiet --localization " + kSrc +
                         "/scenarios/" + g.file + " --seed " + std::to_string(g.seed));
  ASSERT_TRUE(j.is_object());
  std::string canon = std::to_string(j["scans"].get<int>());
  canon += j["first_p16_s"].is_null() ? "|never" : "|" + Fixed(j["first_p16_s"], 3);
  for (const char* block : {"error_after_p16", "error_in_p16"}) {
    for (const char* k : {"mean", "rmse", "max"}) canon += "|" + Fixed(j[block][k], 4);
    canon += "|" + std::to_string(j[block]["count"].get<int>());
  }
  for (const auto& e : j["timeline"]) {
    canon += "|" + std::to_string(e["scan"].get<int>()) + ":" + e["marking"].get<std::string>();
  }
  EXPECT_EQ(Fingerprint(canon), g.hash) << canon.substr(0, 300);
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(Replay, ReplayGolden, ::testing::Values(
    Golden{"replay/carmen_logs.yaml", 1, "653add620c94699c"},
    Golden{"replay/carmen_logs.yaml", 2, "1e3a87ad67cc53f9"},
    Golden{"replay/carmen_logs.yaml", 3, "5aab53f0d5a33a86"}));
// clang-format on

}  // namespace
}  // namespace dsloc
