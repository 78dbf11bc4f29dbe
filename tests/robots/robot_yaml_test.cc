// Robot files: the shipped robots load, beams from resolution, bad keys and values refused.
// Source: robots/robot_yaml.h.
#include "robots/robot_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  return testing_files::WriteTemp(name, text);
}

std::string ErrorLoading(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadRobot(p); }, path);
}

const char* kMinimal =
    "name: r\nmass: 10\nfootprint: {radius: 0.3}\n"
    "limits: {max_linear: 1, max_angular: 1, max_linear_accel: 1, max_angular_accel: 1}\n"
    "wheels: {radius: 0.1, base: 0.4}\n";

TEST(RobotYaml, ShippedRobotsLoad) {
  const RobotDescription jinny = LoadRobot(DSLOC_SOURCE_DIR "/robots/jinny.yaml");
  EXPECT_EQ(jinny.drive, DriveType::kDifferential);
  ASSERT_EQ(jinny.lasers.size(), 1u);
  EXPECT_EQ(jinny.lasers[0].beams, 181);
  const RobotDescription psr1 = LoadRobot(DSLOC_SOURCE_DIR "/robots/psr1.yaml");
  EXPECT_EQ(psr1.drive, DriveType::kOmni);
  EXPECT_EQ(psr1.geometry.wheel_angles.size(), 3u);
  EXPECT_EQ(psr1.lasers.size(), 2u);
  EXPECT_EQ(LoadRobot(DSLOC_SOURCE_DIR "/robots/psr2.yaml").geometry.wheel_angles.size(), 4u);
}

TEST(RobotYaml, HalfDegreeResolutionGives361Beams) {
  const auto path = Write(
      "half.yaml", std::string(kMinimal) + "lasers: [{pose: [0, 0, 0], resolution_deg: 0.5}]\n");
  EXPECT_EQ(LoadRobot(path).lasers[0].beams, 361);
}

TEST(RobotYaml, RejectsUnknownKeyWithLine) {
  const auto path = Write("unknown.yaml", std::string(kMinimal) + "colour: red\n");
  EXPECT_THAT(ErrorLoading(path), HasSubstr("unknown.yaml:6:1: colour: unknown key"));
}

TEST(RobotYaml, RejectsNegativeMassAndWrongTypes) {
  EXPECT_THAT(ErrorLoading(Write("neg.yaml", "name: r\nmass: -3\n")),
              HasSubstr("mass: expected a finite number > 0, got '-3'"));
  const auto bad_laser =
      Write("laser.yaml", std::string(kMinimal) + "lasers: [{pose: [0, 0, 0], range_max: .nan}]\n");
  EXPECT_THAT(ErrorLoading(bad_laser), HasSubstr("lasers[0].range_max: expected"));
  const auto bad_drive = Write("drive.yaml", std::string(kMinimal) + "drive: hover\n");
  EXPECT_THAT(ErrorLoading(bad_drive), HasSubstr("drive: expected one of {differential, omni}"));
}

TEST(RobotYaml, MissingFile) {
  EXPECT_THAT(ErrorLoading("/no/such/robot.yaml"), HasSubstr("cannot open file"));
}

}  // namespace
}  // namespace dsloc
