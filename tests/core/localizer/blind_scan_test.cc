// A scan without a usable beam (laser blackout): prediction only, dead reckoning published (P15),
// never counted as lost; the localizer's pose returns with the scans. Source: core/LOCALIZER.md
// ("Blind scans").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/raycast/ray_caster.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// 6 m x 4 m, one-cell walls, a 0.8 m x 0.7 m box near the upper-right corner (no symmetry).
OccupancyGrid AsymmetricRoom() {
  constexpr double kRes = 0.05;
  OccupancyGrid g(120, 80, kRes, {}, Cell::kFree);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Vec2 c = g.CellCenter({x, y});
      const bool wall = x == 0 || y == 0 || x == g.width() - 1 || y == g.height() - 1;
      const bool box = c.x >= 4.5 && c.x <= 5.3 && c.y >= 2.6 && c.y <= 3.3;
      if (wall || box) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

LaserScan ScanFrom(const OccupancyGrid& world, const Pose2& truth) {
  LaserScan scan{-std::numbers::pi / 2, std::numbers::pi / 180.0, 0.05, 8.0, {}};
  scan.ranges.assign(181, kNoReturn);
  scan.ranges = MakeRayCaster("exact", world)->Scan(truth, FanOf(scan));
  return scan;
}

bool Marked(const LocalizerStep& s, const std::string& place) {
  return std::find(s.marking.begin(), s.marking.end(), place) != s.marking.end();
}

class BlindScan : public ::testing::Test {
 protected:
  BlindScan() : localizer_(Make()) {}
  DiscreteStatusLocalizer Make() {
    LocalizerParams p;
    p.thresholds.variance_m2 = 0.5;
    p.counts.local_samples = 200;
    p.lost.lost_after_updates = 5;  // a blind scan counted as lost would respread fast
    LoadedPetriNet net = LoadLocalizationNet();
    return DiscreteStatusLocalizer(room_, std::nullopt, std::move(net.net), std::move(net.initial),
                                   p, 3, truth_);
  }
  // Drives 2 cm along x per scan; `scan` false: a scan of the same geometry without `ranges`.
  LocalizerStep Next(bool scan, bool nan_ranges = false) {
    truth_.x += 0.02;
    LaserScan s = ScanFrom(room_, truth_);
    if (!scan) s.ranges.clear();
    if (nan_ranges) s.ranges.assign(181, std::numeric_limits<double>::quiet_NaN());
    return localizer_.Update(truth_, s);  // odometry frame = map frame, exact odometry
  }
  OccupancyGrid room_ = AsymmetricRoom();
  Pose2 truth_{1.5, 2.0, 0.0};
  DiscreteStatusLocalizer localizer_;
};

TEST_F(BlindScan, DeadReckoningIsPublishedThroughABlackoutAndTheLocalizerReturnsAfter) {
  for (int i = 0; i < 10; ++i) Next(true);
  ASSERT_TRUE(Marked(Next(true), "P16"));
  for (int i = 0; i < 40; ++i) {
    SCOPED_TRACE("blind scan " + std::to_string(i));
    const LocalizerStep s = Next(false);
    EXPECT_TRUE(Marked(s, "P15"));
    EXPECT_TRUE(Marked(s, "P11"));
    EXPECT_TRUE(Marked(s, "P5"));
    EXPECT_FALSE(s.respread);
    ASSERT_TRUE(s.position.has_value());
    EXPECT_THAT(*s.position, PoseNear(truth_, 0.1, 0.05));  // exact odometry: dead reckoning
  }
  int back = -1;
  for (int i = 0; i < 10 && back < 0; ++i) {
    if (Marked(Next(true), "P16")) back = i;
  }
  EXPECT_GE(back, 0) << "P16 did not return within 10 scans";
}

TEST_F(BlindScan, EveryReadingInvalidIsBlindToo) {
  for (int i = 0; i < 11; ++i) Next(true);
  for (int i = 0; i < 20; ++i) {
    const LocalizerStep s = Next(true, true);
    EXPECT_TRUE(Marked(s, "P15"));
    EXPECT_FALSE(s.respread);
  }
}

}  // namespace
}  // namespace dsloc
