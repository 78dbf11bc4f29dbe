// The side panel: the marked place of every category is highlighted (Fig. 3), the others are
// not, and without a localizer every place is drawn "off". Source: dsloc render tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/render/frame_renderer.h"
#include "sim/render/frame_style.h"
#include "sim/render/world_geometry.h"
#include "tests/sim/render/render_test_support.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

using testing_render::ColourNear;

// A point inside the circle of `place` but clear of its id text.
PixelPoint InsideCircle(const NetPanel& panel, const std::string& place) {
  const cv::Point c = panel.PlaceCentre(place);
  return {static_cast<double>(c.x), c.y - 0.7 * panel.place_radius()};
}

class NetPanelTest : public ::testing::Test {
 protected:
  NetPanelTest() : physics_(testing_worlds::Room()) {
    content_.world = std::make_shared<WorldGeometry>(ExtractWorldGeometry(physics_));
  }
  PhysicsWorld physics_;
  FrameContent content_;
};

TEST_F(NetPanelTest, HighlightsTheMarkedPlaceOfEachCategory) {
  // Fig. 6(c,d): {P2,P3,P5,P7,P10,P12,P16}.
  const std::vector<std::string> marked = {"P2", "P3", "P5", "P7", "P10", "P12", "P16"};
  const std::vector<std::string> unmarked = {"P1",  "P4",  "P6",  "P8",  "P9",
                                             "P11", "P13", "P14", "P15", "P17"};
  content_.marking = marked;
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const NetPanel& panel = r.overlay().panel();
  for (const std::string& p : marked) {
    ASSERT_GE(panel.PlaceCentre(p).x, r.Layout(content_).panel_x()) << p;
    EXPECT_TRUE(ColourNear(img, InsideCircle(panel, p), style::kPlaceMarked, 0, 20)) << p;
  }
  for (const std::string& p : unmarked) {
    EXPECT_TRUE(ColourNear(img, InsideCircle(panel, p), style::kPlaceEmpty, 0, 20)) << p;
  }
  // The marking changes (Fig. 8: update skipped): the highlight follows.
  content_.marking = std::vector<std::string>{"P2", "P4", "P5", "P8", "P11", "P12", "P15"};
  const cv::Mat next = r.Render(content_);
  EXPECT_TRUE(ColourNear(next, InsideCircle(panel, "P11"), style::kPlaceMarked, 0, 20));
  EXPECT_TRUE(ColourNear(next, InsideCircle(panel, "P10"), style::kPlaceEmpty, 0, 20));
}

TEST_F(NetPanelTest, WithoutALocalizerEveryPlaceIsOff) {
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(content_);
  const NetPanel& panel = r.overlay().panel();
  for (const std::string p : {"P1", "P6", "P10", "P17"}) {
    EXPECT_TRUE(ColourNear(img, InsideCircle(panel, p), style::kPlaceOff, 0, 12)) << p;
    EXPECT_FALSE(ColourNear(img, InsideCircle(panel, p), style::kPlaceMarked, 0, 20)) << p;
  }
}

TEST_F(NetPanelTest, PlacesLieInsideThePanelAtEverySize) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{1920, 1080}}) {
    FrameRenderer r(w, h);
    const FrameLayout l = r.Layout(content_);
    for (const std::string p : {"P1", "P13", "P17"}) {
      const cv::Point c = r.overlay().panel().PlaceCentre(p);
      EXPECT_GT(c.x - r.overlay().panel().place_radius(), l.panel_x()) << p << " " << w;
      EXPECT_LT(c.x + r.overlay().panel().place_radius(), w) << p << " " << w;
      EXPECT_LT(c.y + r.overlay().panel().place_radius(), h) << p << " " << w;
    }
  }
}

}  // namespace
}  // namespace dsloc
