// Pixel checks of rendered frames of a known small world (within tolerance, not golden hashes):
// walls, exhibits, the robot, beams ending at the wall they hit, corrupted beams, particles,
// poses and people. Source: dsloc render tests.
#include "sim/render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/frame_style.h"
#include "sim/render/world_geometry.h"
#include "tests/sim/render/render_test_support.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

using testing_render::Blend;
using testing_render::ColourNear;

constexpr double kPi = std::numbers::pi;

WorldDescription RoomWithExhibit() {
  WorldDescription w = testing_worlds::Room();
  w.boxes.push_back({{7.0, 7.0}, {1.0, 1.0}, 0.0, 1.0});  // a low exhibit
  return w;
}

class FrameRendererTest : public ::testing::Test {
 protected:
  FrameRendererTest() : physics_(RoomWithExhibit()) {
    content_.world = std::make_shared<WorldGeometry>(ExtractWorldGeometry(physics_));
  }
  // A scan from (3, 6) facing +x with four beams: down, right, left and up (straight at walls).
  static ScanDraw Scan() {
    ScanDraw s;
    s.origin = {3.0, 6.0, 0.0};
    s.scan.angle_min = -kPi / 2.0;
    s.scan.angle_increment = kPi / 2.0;
    s.scan.range_min = 0.02;
    s.scan.range_max = 20.0;
    s.scan.ranges = {5.9, 6.9, 3.9, 2.9};  // to y=0.1, x=9.9, y=9.9 (up), x=0.1 (back)
    s.corrupted = {0, 0, 1, 0};            // the upward beam is corrupted
    return s;
  }
  PhysicsWorld physics_;
  FrameContent content_;
};

TEST_F(FrameRendererTest, DrawsWallsAndExhibitsWhereTheyAre) {
  FrameRenderer r(640, 360);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 360);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_TRUE(ColourNear(img, l.ToPixel({0.0, 5.0}), style::kWall));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({10.0, 3.0}), style::kWall));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({5.0, 10.0}), style::kWall));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({7.0, 7.0}), style::kExhibit));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({5.0, 5.0}), style::kBackground, 0, 6));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({-0.6, 5.0}), style::kBackground, 0, 6));
}

TEST_F(FrameRendererTest, DrawsTheRobotAtItsPoseWithItsHeading) {
  content_.robot = RobotDraw{{3.0, 6.0, kPi / 2.0}, 0.4, {}};
  FrameRenderer r(640, 360);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 5.75}), style::kRobot));  // behind the centre
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.25, 6.0}), style::kRobot));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 6.25}), style::kRobotHeading, 0, 30));  // in front
  EXPECT_FALSE(ColourNear(img, l.ToPixel({3.0, 6.7}), style::kRobot));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({3.7, 6.0}), style::kRobot));
}

TEST_F(FrameRendererTest, BeamsEndAtTheWallTheyHit) {
  content_.scans.push_back(Scan());
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  const Rgba beam = Blend(style::kBeam, style::kBackground);
  // Downward beam: drawn along its length, a hit mark at the wall face, nothing past the wall.
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 3.0}), beam, 1, 25));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 0.1}), style::kBeamHit, 1));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({3.0, -0.6}), beam, 2, 25));
  // Beam to the right wall.
  EXPECT_TRUE(ColourNear(img, l.ToPixel({8.0, 6.0}), beam, 1, 25));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({9.9, 6.0}), style::kBeamHit, 1));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({10.6, 6.0}), beam, 2, 25));
  // No beam where no beam goes.
  EXPECT_FALSE(ColourNear(img, l.ToPixel({6.0, 3.0}), beam, 1, 25));
}

TEST_F(FrameRendererTest, CorruptedBeamsTakeAnotherColour) {
  content_.scans.push_back(Scan());
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  const Rgba bad = Blend(style::kCorruptBeam, style::kBackground);
  const Rgba good = Blend(style::kBeam, style::kBackground);
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 8.0}), bad, 1, 25));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({3.0, 8.0}), good, 1, 25));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({3.0, 9.9}), style::kCorruptHit, 1));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({3.0, 3.0}), bad, 1, 25));
}

TEST_F(FrameRendererTest, DrawsParticlesWithWeightAsOpacity) {
  // Heavy particle at (6, 3), light one at (6, 5), both facing +x.
  content_.particles = {{{6.0, 3.0, 0.0}, 1.0}, {{6.0, 5.0, 0.0}, 0.0}};
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  const double back = 1.0 / l.pixels_per_metre();  // one pixel behind the centre
  EXPECT_TRUE(ColourNear(img, l.ToPixel({6.0 - back, 3.0}), style::kParticle, 1, 30));
  Rgba light = style::kParticle;
  light.a = 51;  // 0.2 opacity at weight 0
  EXPECT_TRUE(
      ColourNear(img, l.ToPixel({6.0 - back, 5.0}), Blend(light, style::kBackground), 1, 20));
  EXPECT_FALSE(ColourNear(img, l.ToPixel({6.0 - back, 5.0}), style::kParticle, 1, 30));
}

TEST_F(FrameRendererTest, DrawsEstimatedAndOdometryPosesOnlyWhenGiven) {
  FrameRenderer r(1280, 720);
  const FrameLayout l = r.Layout(content_);
  const Pose2 est{5.0, 2.0, 0.0}, odo{5.0, 8.0, 0.0};
  // The pose marker: a ring of radius 0.3 * kPosePx pixels and a shaft along the heading.
  const double shaft = 0.6 * style::kPosePx / l.pixels_per_metre();
  const cv::Mat before = r.Render(content_);
  EXPECT_FALSE(ColourNear(before, l.ToPixel({5.0 + shaft, 2.0}), style::kEstimate, 1));
  content_.estimated_pose = est;
  content_.odometry_pose = odo;
  const cv::Mat after = r.Render(content_);
  EXPECT_TRUE(ColourNear(after, l.ToPixel({5.0 + shaft, 2.0}), style::kEstimate, 1));
  EXPECT_TRUE(ColourNear(after, l.ToPixel({5.0 + shaft, 8.0}), style::kOdometry, 1));
}

TEST_F(FrameRendererTest, DrawsPeopleTrailsPathAndGoals) {
  content_.people = {{{2.0, 2.0}, 0.0, 0.3}};
  content_.true_trail = {{1.0, 8.5}, {4.0, 8.5}};
  content_.path = {{6.0, 1.0}, {6.0, 4.0}};
  content_.goals = {{8.0, 2.0}};
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  EXPECT_TRUE(ColourNear(img, l.ToPixel({1.85, 2.0}), style::kPerson));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({2.5, 8.5}), style::kTrue, 1));
  EXPECT_TRUE(
      ColourNear(img, l.ToPixel({6.0, 2.5}), Blend(style::kPath, style::kBackground), 1, 25));
  EXPECT_TRUE(ColourNear(img, l.ToPixel({8.0, 2.0}), style::kGoal, 1));
}

TEST(FrameSize, RejectsZeroOddAndHugeSizes) {
  EXPECT_EQ(FrameSizeProblem(1280, 720), "");
  EXPECT_NE(FrameSizeProblem(0, 720), "");
  EXPECT_NE(FrameSizeProblem(1281, 720), "");
  EXPECT_NE(FrameSizeProblem(1280, 721), "");
  EXPECT_NE(FrameSizeProblem(100000, 720), "");
  EXPECT_THROW(FrameRenderer(641, 360), std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
