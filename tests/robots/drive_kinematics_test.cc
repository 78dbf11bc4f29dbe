// Diff-drive and omni kinematics: wheel rates from a twist and back, in-place turns, pure rotation.
// Source: robots/diff_drive.h, robots/omni_drive.h.
#include <gtest/gtest.h>

#include <numbers>

#include "robots/diff_drive.h"
#include "robots/omni_drive.h"

namespace dsloc {
namespace {

TEST(DiffDrive, InverseThenForwardIsIdentity) {
  const DiffDriveGeometry g{0.1, 0.1, 0.5};
  const Twist t{0.7, 0.0, -0.4};
  const Twist back = DiffForward(g, DiffInverse(g, t));
  EXPECT_NEAR(back.vx, t.vx, 1e-12);
  EXPECT_NEAR(back.w, t.w, 1e-12);
}

TEST(DiffDrive, TurningInPlaceSpinsWheelsOppositely) {
  const DiffDriveGeometry g{0.1, 0.1, 0.5};
  const WheelRates2 u = DiffInverse(g, {0.0, 0.0, 1.0});
  EXPECT_NEAR(u.left, -2.5, 1e-12);  // -w b / 2 / r
  EXPECT_NEAR(u.right, 2.5, 1e-12);
}

TEST(OmniDrive, ThreeAndFourWheelsRecoverAnyTwist) {
  for (int n : {3, 4}) {
    OmniGeometry g;
    g.placement_radius = 0.3;
    for (int i = 0; i < n; ++i) {
      g.angles.push_back(2 * std::numbers::pi * i / n + 0.2);
      g.radii.push_back(0.08);
    }
    const Twist t{0.3, -0.5, 0.8};
    const Twist back = OmniForward(g, OmniInverse(g, t));
    EXPECT_NEAR(back.vx, t.vx, 1e-9) << n;
    EXPECT_NEAR(back.vy, t.vy, 1e-9) << n;
    EXPECT_NEAR(back.w, t.w, 1e-9) << n;
  }
}

TEST(OmniDrive, PureRotationTurnsAllWheelsEqually) {
  OmniGeometry g{{0.0, 2.0, 4.0}, {0.1, 0.1, 0.1}, 0.25};
  for (double u : OmniInverse(g, {0.0, 0.0, 1.0})) EXPECT_NEAR(u, 2.5, 1e-12);
}

}  // namespace
}  // namespace dsloc
