// Sim scenario files: the hall walk example expands its walkers; bad keys and values are refused.
// Source: scenarios/sim_scenario.h.
#include "scenarios/sim_scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  return testing_files::WriteTemp(name, text);
}

std::string Header() {
  return std::string("world: ") + DSLOC_SOURCE_DIR +
         "/sim/worlds/exhibition_hall.yaml\nrobot: " + DSLOC_SOURCE_DIR +
         "/robots/jinny.yaml\nstart: [5, 5, 90]\n";
}

std::string ErrorLoading(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadSimScenario(p); }, path);
}

TEST(SimScenario, ExpandsGroupsSpawnersAndGatherings) {
  const SimScenario s = LoadSimScenario(DSLOC_SOURCE_DIR "/scenarios/examples/hall_walk.yaml");
  EXPECT_EQ(s.config.crowd.walkers.size(), 3u + 3u + 5u + 4u);
  EXPECT_EQ(s.config.seed, 7u);
  EXPECT_DOUBLE_EQ(s.duration, 60.0);
  EXPECT_EQ(s.motion.segments.size(), 5u);
}

TEST(SimScenario, RejectsUnknownKeysAndBadValuesWithTheirPath) {
  EXPECT_THAT(ErrorLoading(Write("s1.yaml", Header() + "sed: 3\n")),
              HasSubstr("s1.yaml:4:1: sed: unknown key"));
  EXPECT_THAT(ErrorLoading(Write("s2.yaml", Header() + "duration: -1\n")),
              HasSubstr("duration: expected a finite number > 0"));
  EXPECT_THAT(ErrorLoading(Write("s3.yaml", Header() + "pedestrians: {walkers: [{start: [1, "
                                                       "1], speed: fast}]}\n")),
              HasSubstr("pedestrians.walkers[0].speed: expected a number in [0.1, 3]"));
  EXPECT_THAT(ErrorLoading(Write("s4.yaml", Header() + "motion: {segments: [{duration: 1, "
                                                       "vz: 1}]}\n")),
              HasSubstr("motion.segments[0].vz: unknown key"));
  EXPECT_THAT(ErrorLoading(Write("s5.yaml", Header() + "seed: -4\n")),
              HasSubstr("seed: expected an unsigned 64-bit integer seed"));
  EXPECT_THAT(
      ErrorLoading(Write("s6.yaml", "world: nowhere.yaml\nrobot: x.yaml\nstart: [0,0,0]\n")),
      HasSubstr("nowhere.yaml: cannot open file"));
}

}  // namespace
}  // namespace dsloc
