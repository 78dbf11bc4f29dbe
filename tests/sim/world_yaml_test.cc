// World files: the shipped worlds load as described, bad keys and values refused, bitmap worlds.
// Source: sim/world_yaml.h.
#include "sim/world_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/map_server.h"
#include "sim/physics_world.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  return testing_files::WriteTemp(name, text);
}

std::string ErrorLoading(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadWorld(p); }, path);
}

TEST(WorldYaml, ExhibitionHallIs10By35MetresAndNonPolygonal) {
  const WorldDescription w = LoadWorld(DSLOC_SOURCE_DIR "/sim/worlds/exhibition_hall.yaml");
  EXPECT_GE(w.circles.size(), 8u);
  EXPECT_GE(w.arcs.size(), 1u);
  PhysicsWorld world(w);
  const Bounds b = world.StaticBounds();
  EXPECT_NEAR(b.max.x - b.min.x, 10.2, 0.05);
  EXPECT_NEAR(b.max.y - b.min.y, 35.2, 0.05);
  const OccupancyGrid g = world.Rasterize(0.05, 0.0);
  EXPECT_EQ(g.At(g.WorldToCell({2.5, 5.5})), Cell::kOccupied);  // a pillar
  EXPECT_EQ(g.At(g.WorldToCell({5.0, 12.0})), Cell::kFree);
}

TEST(WorldYaml, OfficeIsPolygonal) {
  const WorldDescription w = LoadWorld(DSLOC_SOURCE_DIR "/sim/worlds/office.yaml");
  EXPECT_TRUE(w.circles.empty());
  EXPECT_TRUE(w.arcs.empty());
  for (const Box& b : w.boxes) EXPECT_EQ(b.angle, 0.0);
  EXPECT_GE(w.walls.size(), 9u);
}

TEST(WorldYaml, RejectsUnknownKeysBadValuesAndDoorsOffTheWall) {
  EXPECT_THAT(ErrorLoading(Write("w1.yaml", "name: x\nwals: []\n")),
              HasSubstr("w1.yaml:2:1: wals: unknown key"));
  EXPECT_THAT(ErrorLoading(Write("w2.yaml",
                                 "name: x\nwalls: [{from: [0, 0], to: [1, 0], thickness: -1}]\n")),
              HasSubstr("walls[0].thickness: expected a finite number > 0"));
  EXPECT_THAT(ErrorLoading(Write("w3.yaml",
                                 "name: x\nwalls: [{from: [0, 0], to: [2, 0], "
                                 "doors: [{at: 1.9, width: 0.9}]}]\n")),
              HasSubstr("walls[0].doors[0].at: expected a number in [0.45, 1.55]"));
  EXPECT_THAT(ErrorLoading(Write("w4.yaml", "name: x\ncircles: [{center: [0, 0], radius: 1}]\n")),
              HasSubstr("a world needs walls"));
  EXPECT_THAT(ErrorLoading(Write("w5.yaml", "name: x\nwalls: [{from: [0, 0], to: [0, 0]}]\n")),
              HasSubstr("walls[0].to: expected a point different from 'from'"));
  EXPECT_THAT(
      ErrorLoading(Write("w6.yaml", "name: x\nboundary: [[11, 0], [10, 8], [0, 8], [0, 8]]\n")),
      HasSubstr("boundary: expected a polygon without repeated consecutive points (point 2"));
  EXPECT_THAT(ErrorLoading("/missing/world.yaml"), HasSubstr("/missing/world.yaml: cannot open"));
}

TEST(WorldYaml, BitmapWorldResolvesItsMapBesideTheFile) {
  OccupancyGrid map(20, 20, 0.1, Pose2{}, Cell::kFree);
  for (int i = 0; i < 20; ++i) map.Set({i, 0}, Cell::kOccupied);
  const std::string dir = testing::TempDir();
  SaveMapServerMap(map, dir + "tiny_map.yaml");
  const WorldDescription w =
      LoadWorld(Write("bitmap_world.yaml", "name: b\nbitmap: {map: tiny_map.yaml}\n"));
  EXPECT_EQ(w.bitmap_yaml, dir + "tiny_map.yaml");
  const OccupancyGrid back = LoadMapServerMap(w.bitmap_yaml);
  PhysicsWorld world(w, back);
  EXPECT_NEAR(world.RayCast({1.0, 1.0}, -std::numbers::pi / 2, 5.0, 0.3, nullptr).range, 0.9, 1e-4);
}

TEST(WorldYaml, MalformedBitmapMapIsRejected) {
  const std::string dir = testing::TempDir();
  Write("broken.pgm", "P5\n10 10\n255\nshort");
  Write("broken.yaml",
        "image: broken.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  std::string err = "no error";
  try {
    LoadMapServerMap(dir + "broken.yaml");
  } catch (const InputError& e) {
    err = e.what();
  }
  EXPECT_THAT(err, HasSubstr("broken.pgm"));
}

}  // namespace
}  // namespace dsloc
