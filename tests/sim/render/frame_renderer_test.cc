// Pixel checks of rendered frames of a known small world (within tolerance, not golden hashes).
// Source: dsloc issue 6 tests.
#include "sim/render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/frame_style.h"
#include "sim/render/world_geometry.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

constexpr int kW = 640, kH = 360;

bool Near(const cv::Mat& img, PixelPoint p, Rgba want, int tol = 40) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) return false;
  const cv::Vec3b got = img.at<cv::Vec3b>(y, x);
  return std::abs(got[2] - want.r) <= tol && std::abs(got[1] - want.g) <= tol &&
         std::abs(got[0] - want.b) <= tol;
}

class FrameRendererTest : public ::testing::Test {
 protected:
  FrameRendererTest() : physics_(testing_worlds::Room()) {
    content_.world = std::make_shared<WorldGeometry>(ExtractWorldGeometry(physics_));
  }
  PhysicsWorld physics_;
  FrameContent content_;
};

TEST_F(FrameRendererTest, DrawsWallsWhereWallsAre) {
  FrameRenderer r(kW, kH);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  ASSERT_EQ(img.cols, kW);
  ASSERT_EQ(img.rows, kH);
  EXPECT_TRUE(Near(img, l.ToPixel({0.0, 5.0}), style::kWall));
  EXPECT_TRUE(Near(img, l.ToPixel({10.0, 3.0}), style::kWall));
  EXPECT_TRUE(Near(img, l.ToPixel({5.0, 5.0}), style::kBackground, 10));
}

TEST_F(FrameRendererTest, DrawsRobotAtItsPose) {
  content_.robot = RobotDraw{{3.0, 6.0, 0.0}, 0.4, {}};
  FrameRenderer r(kW, kH);
  const cv::Mat img = r.Render(content_);
  const FrameLayout l = r.Layout(content_);
  EXPECT_TRUE(Near(img, l.ToPixel({2.8, 6.0}), style::kRobot));
  EXPECT_TRUE(Near(img, l.ToPixel({3.0, 6.3}), style::kRobot));
  EXPECT_FALSE(Near(img, l.ToPixel({3.0, 7.0}), style::kRobot));
}

}  // namespace
}  // namespace dsloc
