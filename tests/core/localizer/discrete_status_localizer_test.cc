// Tests of the discrete-status localizer's estimate (tracking, after a spread) and lost detector.
// Source: core/localizer/discrete_status_localizer.h, core/LOCALIZER.md ("Choices beyond the
// paper").
#include "core/localizer/discrete_status_localizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/io/petri_net_yaml.h"
#include "core/localizer/localizer_params.h"
#include "core/map/occupancy_grid.h"
#include "core/raycast/ray_caster.h"
#include "tests/support/localizer_steps.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

using testing_rooms::AsymmetricRoom;
using testing_rooms::FillBox;
using testing_rooms::Room;
using testing_rooms::ScanFrom;

// 3 m x 2 m with a 1.1 m x 0.8 m block filling the upper-right corner (an L-shaped room): small
// and without a 180-degree twin, so a global search converges within a few scans.
OccupancyGrid SmallLRoom() {
  OccupancyGrid grid = Room(3.0, 2.0);
  FillBox(grid, 1.8, 1.1, 2.9, 1.9);
  return grid;
}

// Small rooms: a uniform spread over them has v(s) of a few m^2, so the global/local threshold
// (30 m^2 for the paper's hall) is scaled down to tell a spread from a converged cloud.
LocalizerParams RoomParams() {
  LocalizerParams p;
  p.thresholds.variance_m2 = 0.5;
  p.counts.global_samples = 1000;
  p.counts.local_samples = 200;
  return p;
}

DiscreteStatusLocalizer MakeLocalizer(const OccupancyGrid& map, const LocalizerParams& params,
                                      std::optional<Pose2> initial_pose, std::uint64_t seed = 7) {
  LoadedPetriNet net = LoadLocalizationNet();
  return DiscreteStatusLocalizer(map, std::nullopt, std::move(net.net), std::move(net.initial),
                                 params, seed, initial_pose);
}

using testing_steps::Marked;

// The odometry frame differs from the map frame: odometry = kOdomInMap^-1 * truth.
const Pose2 kOdomInMap{-2.0, 5.0, 1.2};
Pose2 OdometryOf(const Pose2& truth) { return kOdomInMap.Inverse() * truth; }

TEST(DiscreteStatusLocalizerEstimate, StandingStillAtAKnownPoseStaysOnTheTruthAndIsPublished) {
  const OccupancyGrid room = AsymmetricRoom();
  const Pose2 truth{1.6, 1.3, 0.5};
  LocalizerParams params = RoomParams();
  params.update_every_scans = 1;  // weigh (and resample when due) on every scan
  DiscreteStatusLocalizer localizer = MakeLocalizer(room, params, truth);
  const LaserScan scan = ScanFrom(room, truth);
  bool published = false;
  for (int i = 0; i < 25; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const LocalizerStep step = localizer.Update(OdometryOf(truth), scan);
    EXPECT_THAT(step.best, PoseNear(truth, 0.05, 0.02));
    EXPECT_FALSE(step.respread);
    if (step.source == PositionSource::kLocalizer) {
      published = true;
      ASSERT_TRUE(step.position.has_value());
      EXPECT_EQ(*step.position, step.best);
    }
  }
  EXPECT_TRUE(published) << "the net never reached P16";
}

TEST(DiscreteStatusLocalizerEstimate, AfterResamplingARoughCloudTheEstimateKeepsItsBestSample) {
  // A rough initial pose: the cloud (0.3 m, 0.3 rad) is wider than the estimate's 0.5 m x
  // 0.35 rad neighbourhood, so after resampling an arbitrary equal-weight sample would be far
  // from the robot; the highest-weight sample of the weighting before is not.
  const OccupancyGrid room = AsymmetricRoom();
  const Pose2 truth{1.6, 1.3, 0.5};
  LocalizerParams params = RoomParams();
  params.update_every_scans = 1;
  params.initial_sd_xy = 0.3;
  params.initial_sd_theta = 0.3;
  DiscreteStatusLocalizer localizer = MakeLocalizer(room, params, truth);
  const LaserScan scan = ScanFrom(room, truth);
  std::optional<Pose2> previous;
  for (int i = 0; i < 25; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const LocalizerStep step = localizer.Update(OdometryOf(truth), scan);
    EXPECT_THAT(step.best, PoseNear(truth, 0.1, 0.06));
    // Standing still, the estimate creeps; it does not jump with every resampling.
    if (previous) {
      EXPECT_THAT(step.best, PoseNear(*previous, 0.03, 0.02));
    }
    previous = step.best;
  }
}

TEST(DiscreteStatusLocalizerEstimate, BetweenFilterUpdatesTheEstimateMovesWithTheOdometry) {
  const OccupancyGrid room = AsymmetricRoom();
  Pose2 truth{1.2, 1.0, 0.3};
  LocalizerParams params = RoomParams();
  // The drive below weighs the samples every 12-13 scans (0.5 m); in between only odometry moves
  // the estimate.
  params.update_min_translation = 0.5;
  params.update_min_rotation = 0.5;
  params.update_every_scans = 1000;
  DiscreteStatusLocalizer localizer = MakeLocalizer(room, params, truth);
  // 40 scans of 4 cm forward and 0.02 rad left each: an arc of 1.6 m through the room, with
  // odometry that matches the truth.
  const Pose2 per_scan{0.04, 0.0, 0.02};
  for (int i = 0; i < 40; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    if (i > 0) truth = truth * per_scan;
    const LocalizerStep step = localizer.Update(OdometryOf(truth), ScanFrom(room, truth));
    EXPECT_THAT(step.best, PoseNear(truth, 0.05, 0.03));
    EXPECT_EQ(step.source, PositionSource::kLocalizer);
    if (step.position) {
      EXPECT_EQ(*step.position, step.best);
    }
  }
}

TEST(DiscreteStatusLocalizerEstimate, UnknownStartReachesP16OnTheRobotAndStaysThere) {
  const OccupancyGrid room = SmallLRoom();
  const Pose2 truth{0.7, 1.3, -0.5};
  LocalizerParams params = RoomParams();
  params.spread_candidates = 20;
  params.update_every_scans = 1;
  DiscreteStatusLocalizer localizer = MakeLocalizer(room, params, std::nullopt);
  const LaserScan scan = ScanFrom(room, truth);
  std::optional<int> p16_at;
  for (int i = 0; i < 30; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const LocalizerStep step = localizer.Update(OdometryOf(truth), scan);
    if (i == 0) {
      EXPECT_TRUE(Marked(step, "P17"));  // the spread itself does not publish a position
      EXPECT_FALSE(step.position.has_value());
    }
    if (!p16_at && step.source == PositionSource::kLocalizer) p16_at = i;
    if (p16_at) {
      EXPECT_EQ(step.source, PositionSource::kLocalizer);
      EXPECT_THAT(step.best, PoseNear(truth, 0.1, 0.1));
      ASSERT_TRUE(step.position.has_value());
      EXPECT_EQ(*step.position, step.best);
    }
  }
  ASSERT_TRUE(p16_at.has_value()) << "no P16 within 30 scans";
  EXPECT_LE(*p16_at, 5);
}

TEST(DiscreteStatusLocalizerEstimate, RightAfterASpreadTheEstimateIsWhereTheSamplesAreDensest) {
  // After the spread every weight is equal: the estimate must come from the samples' density,
  // not from whichever sample is first. The spread is random, so this counts over seeds: a
  // sample picked arbitrarily lies within 0.5 m of the robot about once in six.
  const OccupancyGrid room = SmallLRoom();
  const Pose2 truth{0.7, 1.3, -0.5};
  LocalizerParams params = RoomParams();
  params.spread_candidates = 20;
  const LaserScan scan = ScanFrom(room, truth);
  int near = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    DiscreteStatusLocalizer localizer = MakeLocalizer(room, params, std::nullopt, seed);
    const LocalizerStep first = localizer.Update(OdometryOf(truth), scan);
    if (Distance(first.best, truth) <= 0.5) ++near;
  }
  EXPECT_GE(near, 5) << "the first estimate was within 0.5 m in " << near << " of 10 seeds";
}

// The map the localizer is given has a 0.5 m x 1.6 m obstacle 1.5 m ahead of the robot that the
// world lacks: about a third of the beams read through it, the rest agree with the map.
struct PhantomObstacle {
  OccupancyGrid world = AsymmetricRoom();
  OccupancyGrid map = [] {
    OccupancyGrid m = AsymmetricRoom();
    FillBox(m, 2.5, 1.2, 3.0, 2.8);
    return m;
  }();
  Pose2 truth{1.0, 2.0, 0.0};
};

TEST(DiscreteStatusLocalizerLost, ManyLongerBeamsRespreadEvenWhileReliable) {
  const PhantomObstacle s;
  LocalizerParams params = RoomParams();
  ASSERT_EQ(params.lost.lost_long_percent, 20.0);
  const int lost_after = params.lost.lost_after_updates;
  DiscreteStatusLocalizer localizer = MakeLocalizer(s.map, params, s.truth);
  const LaserScan scan = ScanFrom(s.world, s.truth);
  std::optional<int> respread_on;  // 1-based scan count
  for (int i = 1; i <= lost_after + 3 && !respread_on; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const LocalizerStep step = localizer.Update(OdometryOf(s.truth), scan);
    if (step.respread) {
      respread_on = i;
      EXPECT_TRUE(Marked(step, "P6"));
      EXPECT_TRUE(Marked(step, "P17"));
      EXPECT_FALSE(step.position.has_value());
    } else {
      // The situation the rule is for: local, reliable, and more than 20 % longer beams.
      EXPECT_TRUE(Marked(step, "P5"));
      EXPECT_TRUE(Marked(step, "P7"));
      EXPECT_GT(step.long_percent, 20.0);
    }
  }
  ASSERT_TRUE(respread_on.has_value()) << "no respread within " << lost_after + 3 << " scans";
  EXPECT_GE(*respread_on, lost_after);  // consecutive scans: not before lost_after_updates
}

TEST(DiscreteStatusLocalizerLost, LongerBeamsBelowLostLongPercentDoNotRespread) {
  const PhantomObstacle s;
  LocalizerParams params = RoomParams();
  params.lost.lost_long_percent = 100.0;  // no share of longer beams is "very inconsistent"
  DiscreteStatusLocalizer localizer = MakeLocalizer(s.map, params, s.truth);
  const LaserScan scan = ScanFrom(s.world, s.truth);
  for (int i = 0; i < 3 * params.lost.lost_after_updates; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const LocalizerStep step = localizer.Update(OdometryOf(s.truth), scan);
    EXPECT_FALSE(step.respread);
    // Reliable throughout, so the unreliable-and-inconsistent rule is not what stays quiet.
    EXPECT_TRUE(Marked(step, "P7"));
    EXPECT_GT(step.long_percent, 20.0);
  }
}

}  // namespace
}  // namespace dsloc
