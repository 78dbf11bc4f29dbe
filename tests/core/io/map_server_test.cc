// map_server maps: trinary loading (row flip, yaw, negate, ASCII PGM), round trip, and refusals.
// Source: core/io/map_server.h.
#include "core/io/map_server.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/io/input_error.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

class MapServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("map_server_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // A 3x2 binary PGM: top row 0 254 205, bottom row 254 0 128.
  std::string WriteSmallPgm() {
    return Write("m.pgm", std::string("P5\n# comment\n3 2\n255\n") +
                              std::string("\x00\xfe\xcd\xfe\x00\x80", 6));
  }
  std::filesystem::path dir_;
};

TEST_F(MapServerTest, LoadsTrinaryMapWithRowFlipAndYaw) {
  WriteSmallPgm();
  const std::string yaml = Write("m.yaml",
                                 "image: m.pgm\nresolution: 0.5\norigin: [1.0, -2.0, 0.25]\n"
                                 "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = LoadMapServerMap(yaml);
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  EXPECT_THAT(g.origin(), PoseNear(Pose2{1.0, -2.0, 0.25}, 1e-12, 1e-12));
  // Image row 0 is grid row 1 (top).
  EXPECT_EQ(g.At({0, 1}), Cell::kOccupied);
  EXPECT_EQ(g.At({1, 1}), Cell::kFree);
  EXPECT_EQ(g.At({2, 1}), Cell::kUnknown);  // 205 -> occ 0.196, not < free_thresh
  EXPECT_EQ(g.At({0, 0}), Cell::kFree);
  EXPECT_EQ(g.At({1, 0}), Cell::kOccupied);
  EXPECT_EQ(g.At({2, 0}), Cell::kUnknown);  // 128 -> occ 0.498
}

TEST_F(MapServerTest, NegateInvertsOccupancyAndAcceptsBoolean) {
  WriteSmallPgm();
  const std::string yaml = Write("m.yaml",
                                 "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                 "negate: true\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = LoadMapServerMap(yaml);
  EXPECT_EQ(g.At({0, 1}), Cell::kFree);      // 0 -> occ 0
  EXPECT_EQ(g.At({1, 1}), Cell::kOccupied);  // 254 -> occ 0.996
  EXPECT_EQ(g.At({2, 1}), Cell::kOccupied);  // 205 -> occ 0.804
}

TEST_F(MapServerTest, AsciiPgmWithSmallMaxvalIsRescaled) {
  Write("a.pgm", "P2\n2 1\n15\n0 15\n");
  const std::string yaml = Write("a.yaml",
                                 "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                 "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = LoadMapServerMap(yaml);
  EXPECT_EQ(g.At({0, 0}), Cell::kOccupied);
  EXPECT_EQ(g.At({1, 0}), Cell::kFree);
}

TEST_F(MapServerTest, SaveThenLoadRoundTrips) {
  OccupancyGrid g(7, 4, 0.05, Pose2{-3.5, 1.25, -std::numbers::pi / 3}, Cell::kFree);
  g.Set({0, 0}, Cell::kOccupied);
  g.Set({6, 3}, Cell::kUnknown);
  g.Set({3, 2}, Cell::kOccupied);
  const std::string yaml = (dir_ / "saved.yaml").string();
  SaveMapServerMap(g, yaml);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "saved.pgm"));
  EXPECT_EQ(LoadMapServerMap(yaml), g);
}

TEST_F(MapServerTest, RejectsUnknownKeyWithKeyName) {
  WriteSmallPgm();
  const std::string yaml = Write("m.yaml",
                                 "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\nresolutoin: 1\n");
  try {
    LoadMapServerMap(yaml);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("resolutoin"));
  }
}

TEST_F(MapServerTest, RejectsBadValuesNamingTheKey) {
  WriteSmallPgm();
  const auto expect_error = [&](const std::string& body, const std::string& key) {
    const std::string yaml = Write("bad.yaml", body);
    try {
      LoadMapServerMap(yaml);
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.yaml"));
      EXPECT_THAT(e.what(), HasSubstr(key));
    }
  };
  const std::string tail = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  expect_error("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + tail, "resolution");
  expect_error("image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n" + tail, "origin");
  expect_error("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n" + tail, "negate");
  expect_error("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: scale\n" + tail, "mode");
  expect_error(
      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
      "occupied_thresh: 0.1\nfree_thresh: 0.5\n",
      "free_thresh");
  expect_error("resolution: 0.1\norigin: [0, 0, 0]\n" + tail, "image");
  expect_error(
      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n"
      "free_thresh: 0.1\n",
      "occupied_thresh");
}

TEST_F(MapServerTest, RejectsMalformedImages) {
  const std::string tail =
      "resolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const auto expect_error = [&](const std::string& pgm, const std::string& what) {
    Write("x.pgm", pgm);
    const std::string yaml = Write("x.yaml", "image: x.pgm\n" + tail);
    try {
      LoadMapServerMap(yaml);
      ADD_FAILURE() << "no InputError for " << what;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("x.pgm"));
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  expect_error("P6\n1 1\n255\n\x01\x02\x03", "magic");
  expect_error("P5\n4 4\n255\n\x01\x02", "truncated");
  expect_error("P5\n2 2\n65535\n", "maxval");
  expect_error("P5\nx 2\n255\n", "width");
  expect_error("P2\n2 1\n10\n3 11\n", "pixel 1");
  std::filesystem::remove(dir_ / "x.pgm");
  const std::string yaml = Write("y.yaml", "image: missing.pgm\n" + tail);
  EXPECT_THROW(LoadMapServerMap(yaml), InputError);
}

}  // namespace
}  // namespace dsloc
