// Tests of the end-point agreement: a map built from the true poses holds more of its scans' end
// points on occupied cells than one built from drifting poses. Source: core/MAPPING.md.
#include "core/mapping/end_point_agreement.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

// A 10 m x 6 m room with a 0.5 m pillar, 0.05 m cells.
OccupancyGrid Room() {
  OccupancyGrid g = testing_rooms::Room(10.0, 6.0);
  testing_rooms::FillBox(g, 4.5, 2.5, 5.0, 3.0);
  return g;
}

// Scans of `room` taken at the true poses (181 beams, 8 m).
std::vector<MapInput> ScansAlong(const OccupancyGrid& room, const std::vector<Pose2>& truth) {
  std::vector<MapInput> inputs;
  for (const Pose2& t : truth) inputs.push_back({t, testing_rooms::ScanFrom(room, t)});
  return inputs;
}

double AgreementAt(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses) {
  MapBuilderParams p;
  const OccupancyGrid grid = GridFromPoses(inputs, poses, p);
  return EndPointAgreement(inputs, poses, grid, p.laser_mount, p.map_range);
}

TEST(EndPointAgreement, TruePosesHoldMoreEndPointsThanDriftingOnes) {
  std::vector<Pose2> truth, drift;
  for (int i = 0; i < 40; ++i) {
    truth.push_back({2.0 + 0.15 * i, 1.5 + 0.05 * i, 0.02 * i});
    drift.push_back({truth.back().x + 0.01 * i, truth.back().y, truth.back().theta + 0.004 * i});
  }
  const std::vector<MapInput> inputs = ScansAlong(Room(), truth);
  const double at_truth = AgreementAt(inputs, truth), drifting = AgreementAt(inputs, drift);
  std::cerr << "agreement true poses " << at_truth << ", drifting " << drifting << "\n";
  EXPECT_GT(at_truth, 0.8);
  EXPECT_LT(drifting, at_truth - 0.1);
}

TEST(EndPointAgreement, CountsOnlyMappedReadings) {
  const std::vector<Pose2> truth{{5.0, 3.0, 0.0}};
  std::vector<MapInput> inputs = ScansAlong(Room(), truth);
  for (double& r : inputs[0].scan.ranges) r = kNoReturn;
  EXPECT_EQ(AgreementAt(inputs, truth), 0.0);
  EXPECT_EQ(EndPointAgreement({}, {}, OccupancyGrid(1, 1, 0.05), {}, 30.0), 0.0);
}

TEST(EndPointAgreement, RefusesPosesThatDoNotMatchTheInputs) {
  const std::vector<MapInput> inputs = ScansAlong(Room(), {{5.0, 3.0, 0.0}});
  EXPECT_THROW(EndPointAgreement(inputs, {}, OccupancyGrid(1, 1, 0.05), {}, 30.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
