// Odometry motion sampling: exact without noise, analytic moments (diff, omni), Predict's weights.
// Source: core/filter/motion_model.h.
#include "core/filter/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

struct Moments {
  double mx = 0, my = 0, mt = 0, vx = 0, vy = 0, vt = 0;
};

Moments SampleMoments(const Pose2& start, const Pose2& prev, const Pose2& now, const MotionModel& m,
                      int n) {
  Rng rng(42);
  std::vector<Pose2> p;
  for (int i = 0; i < n; ++i) p.push_back(SampleMotion(start, prev, now, m, rng));
  Moments r;
  for (const Pose2& q : p) {
    r.mx += q.x / n;
    r.my += q.y / n;
    r.mt += q.theta / n;
  }
  for (const Pose2& q : p) {
    r.vx += (q.x - r.mx) * (q.x - r.mx) / n;
    r.vy += (q.y - r.my) * (q.y - r.my) / n;
    r.vt += (q.theta - r.mt) * (q.theta - r.mt) / n;
  }
  return r;
}

TEST(MotionModel, ZeroNoiseDiffDriveIsExact) {
  Rng rng(1);
  const Pose2 prev{1.0, 2.0, 0.3}, now{1.5, 2.4, 0.9};
  const Pose2 sample{-3.0, 4.0, -1.2};
  // The sample moves by the same increment expressed in its own frame.
  const Pose2 expected = sample * Between(prev, now);
  EXPECT_THAT(SampleMotion(sample, prev, now, DiffDriveNoise{0, 0, 0, 0}, rng),
              PoseNear(expected, 1e-12, 1e-12));
}

TEST(MotionModel, ZeroNoiseOmniIsExact) {
  Rng rng(1);
  const Pose2 prev{1.0, 2.0, 0.3}, now{0.6, 2.5, -0.4};  // sideways and backwards
  const Pose2 sample{-3.0, 4.0, 2.0};
  EXPECT_THAT(SampleMotion(sample, prev, now, OmniNoise{0, 0, 0, 0, 0}, rng),
              PoseNear(sample * Between(prev, now), 1e-12, 1e-12));
}

// Pure translation d along x: rot1 = rot2 = 0, so sd_rot = sqrt(a2) d, sd_trans = sqrt(a3) d and
// x = t cos(r1), y = t sin(r1), theta = r1 + r2 have closed-form moments.
TEST(MotionModel, DiffDriveMomentsMatchAnalytic) {
  const double d = 1.0, a2 = 0.01, a3 = 0.04;
  const Moments m = SampleMoments({}, {}, {d, 0, 0}, DiffDriveNoise{0.0, a2, a3, 0.0}, 200000);
  const double s_r = std::sqrt(a2) * d, s_t = std::sqrt(a3) * d;
  EXPECT_NEAR(m.mx, d * std::exp(-s_r * s_r / 2), 0.002);
  EXPECT_NEAR(m.my, 0.0, 0.002);
  EXPECT_NEAR(m.vt, 2 * s_r * s_r, 0.02 * 2 * s_r * s_r);
  EXPECT_NEAR(m.vy, (d * d + s_t * s_t) * (1 - std::exp(-2 * s_r * s_r)) / 2, 0.03 * 0.0104);
}

// Holonomic pure translation: x, y, theta are linear in independent Gaussians.
TEST(MotionModel, OmniMomentsMatchAnalytic) {
  const double d = 2.0, a2 = 0.01, a3 = 0.04, a5 = 0.02;
  const Moments m = SampleMoments({}, {}, {d, 0, 0}, OmniNoise{0, a2, a3, 0, a5}, 200000);
  EXPECT_NEAR(m.mx, d, 0.003);
  EXPECT_NEAR(m.my, 0.0, 0.003);
  EXPECT_NEAR(m.vx, a3 * d * d, 0.02 * a3 * d * d);
  EXPECT_NEAR(m.vy, a5 * d * d, 0.02 * a5 * d * d);
  EXPECT_NEAR(m.vt, a2 * d * d, 0.02 * a2 * d * d);
}

TEST(MotionModel, PredictKeepsWeightsAndIsDeterministic) {
  SampleSet s = {{{0, 0, 0}, 0.25}, {{1, 1, 1}, 0.75}};
  Rng a(9), b(9);
  const SampleSet pa = Predict(s, {}, {0.3, 0.1, 0.2}, DiffDriveNoise{}, a);
  const SampleSet pb = Predict(s, {}, {0.3, 0.1, 0.2}, DiffDriveNoise{}, b);
  EXPECT_EQ(HashSamples(pa), HashSamples(pb));
  EXPECT_EQ(pa[1].weight, 0.75);
}

}  // namespace
}  // namespace dsloc
