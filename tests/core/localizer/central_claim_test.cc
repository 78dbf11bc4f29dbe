// The paper's central claim (Sec. II-A): with 30-50 % of the beams corrupted by unmodelled
// obstacles (a crowd on one side), RISF keeps the true pose while the product beam model does not.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "core/filter/particle_filter.h"
#include "core/filter/sample_init.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/raycast/ray_cast_exact.h"
#include "core/raycast/ray_cast_range_image.h"
#include "core/status/status_measures.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

const OccupancyGrid& Hall() {
  static const OccupancyGrid g = SyntheticHall();
  return g;
}
const RayCaster& Caster() {
  static const RangeImageRayCaster c(Hall());
  return c;
}

// A crowd standing together on the robot's left (people = discs of 0.25 m, 0.8-1.6 m away at
// bearings 0..pi/2 in its frame), added until at least `fraction` of the beams are corrupted
// (Sec. III-E definition, > 10 % range error). The corrupted beams are systematically SHORT and
// all on one side, the case where a product model can prefer a pose that explains them.
struct CrowdedWorld {
  OccupancyGrid world;
  double corruption = 0.0;  // fraction of beams with > 10 % range error
};

CrowdedWorld Crowd(const Pose2& robot, double fraction, Rng& rng) {
  CrowdedWorld out{Hall(), 0.0};
  OccupancyGrid& world = out.world;
  const ExactRayCaster clean(Hall());
  LaserScan geom = PaperScanGeometry();
  const std::vector<double> ref = clean.Scan(robot, FanOf(geom));
  for (int person = 0; person < 40 && fraction > 0.0; ++person) {
    geom.ranges = ExactRayCaster(world).Scan(robot, FanOf(geom));
    out.corruption = CorruptionPercent(geom, ref, 0.10) / 100.0;
    if (out.corruption >= fraction) break;
    const double bearing = rng.Uniform(0.0, std::numbers::pi / 2), dist = rng.Uniform(0.8, 1.6);
    FillDisc(world, robot * Vec2{dist * std::cos(bearing), dist * std::sin(bearing)}, 0.25);
  }
  return out;
}

// The sensor models compared. "product_gauss" is the pure Gaussian product the paper argues
// against; "product_amcl" is Thrun's mixture with the ROS amcl beam-model defaults.
BaselineSimilarityParams ModelParams(const std::string& label) {
  BaselineSimilarityParams p;
  if (label == "product_gauss") p.beam = {0.1, 1.0, 0.0, 0.0, 0.0, 0.1};
  if (label == "product_amcl") p.beam = {0.2, 0.95, 0.05, 0.05, 0.1, 0.1};
  return p;
}

struct Outcome {
  bool tracked = false;
  double corruption = 0.0;  // mean over the updates
};

// Tracking from a 0.3 m / 0.15 rad initial spread while the robot drives 10 steps with a crowd
// around it. Success: best sample within 0.25 m and 0.1 rad of the truth at the end.
Outcome Tracks(const std::string& model, double fraction, std::uint64_t seed, bool global,
               int global_steps) {
  const MapContext ctx{Hall(), Caster(), nullptr};
  const auto sim =
      MakeSimilarity(model == "risf" ? "risf" : "beam_product", ctx, {}, ModelParams(model));
  const std::vector<Pose2> starts = RandomFreePoses(Hall(), 200, seed);
  Pose2 truth = starts[0];
  for (const Pose2& p : starts) {  // a start with some clearance
    if (Caster().Range(p.Translation(), p.theta, 25.0) > 2.0 &&
        ExactRayCaster(Hall()).Range(p.Translation(), p.theta + 1.5, 25.0) > 1.0) {
      truth = p;
      break;
    }
  }
  Rng init = Rng::Stream(seed, "init"), motion = Rng::Stream(seed, "motion"),
      sensor = Rng::Stream(seed, "sensor"), resample = Rng::Stream(seed, "resample");
  // The filter as the localizer configures it (recursive weights, ESS-gated resampling,
  // roughening), without the net's switching.
  ParticleFilter f(FilterParamsOf(LocalizerParams{}));
  f.SetSamples(global ? InitUniformFree(Hall(), 1000, init)
                      : InitGaussian(truth, 0.3, 0.15, 300, init));
  const int steps = global ? global_steps : 10;
  Outcome out;
  Pose2 odom = truth;
  for (int step = 0; step < steps; ++step) {
    // Straight on, turning away from walls closer than 1 m.
    const double ahead = ExactRayCaster(Hall()).Range(truth.Translation(), truth.theta, 25.0);
    const Pose2 delta = ahead > 1.0 ? Pose2{0.1, 0.0, 0.02} : Pose2{0.0, 0.0, 0.3};
    const Pose2 next = truth * delta;
    f.Predict(odom, odom * delta, DiffDriveNoise{0.05, 0.05, 0.05, 0.05}, motion);
    odom = odom * delta;
    truth = next;
    // The crowd walks along with the robot (Fig. 8: people gathered around it).
    Rng crowd_step = Rng::Stream(seed, "crowd");
    const CrowdedWorld w = Crowd(truth, fraction, crowd_step);
    out.corruption += w.corruption / steps;
    f.Update(MakeObservation(SimulateScan(w.world, truth, 0.02, sensor)), *sim, resample);
  }
  if (!f.best()) return out;  // every update degenerate: not tracked
  const Pose2 best = *f.best();
  const double metres = global ? 0.5 : 0.25, radians = global ? 0.2 : 0.1;
  out.tracked = Distance(best, truth) < metres && AngleDistance(best.theta, truth.theta) < radians;
  return out;
}

struct Rate {
  int ok = 0, n = 0;
  double mean_corruption = 0.0;
};

Rate SuccessRate(const std::string& model, double fraction, int seeds, bool global,
                 int global_steps = 15) {
  Rate r;
  for (int s = 0; s < seeds; ++s) {
    const Outcome o =
        Tracks(model, fraction, 1000 + static_cast<std::uint64_t>(s), global, global_steps);
    r.ok += o.tracked ? 1 : 0;
    r.mean_corruption += o.corruption / seeds;
    ++r.n;
  }
  std::printf("central claim (%s): %-12s corruption target %.0f%% (measured mean %.1f%%): %d/%d\n",
              global ? "global" : "tracking", model.c_str(), 100 * fraction,
              100 * r.mean_corruption, r.ok, r.n);
  return r;
}

// Tracking from a 0.3 m / 0.15 rad spread, 10 updates, the crowd on the robot's left, with the
// filter update the localizer runs (recursive weights, ESS-gated resampling, roughening; the
// estimate is the best sample of the last weighting). Measured (N = 20 seeds, range_image
// reference ranges), successes at 0 % / 30 % / 50 % target corruption (measured means
// 0 / 35.9 / 52.4 %): RISF 20 / 20 / 20, pure Gaussian product 20 / 9 / 3, amcl mixture
// 20 / 20 / 18. So the claim holds against the pure Gaussian product (overconfident: it collapses
// onto poses that explain the shortened beams) but NOT against Thrun's mixture with the amcl
// parameters, whose z_short / z_rand terms bound each corrupted beam's cost just as RISF's floor
// does; that model is recorded, not asserted to fail. (With the former test-only update, no prior
// weight and resampling at every step, RISF missed 4/20 even without corruption: its flat sum of
// bounded terms let the best sample of an equal-weight set wander.)
TEST(CentralClaim, TrackingWithCorruptedBeams) {
  constexpr int kSeeds = 20;
  for (double fraction : {0.0, 0.3, 0.5}) {
    const Rate risf = SuccessRate("risf", fraction, kSeeds, false);
    const Rate gauss = SuccessRate("product_gauss", fraction, kSeeds, false);
    const Rate amcl = SuccessRate("product_amcl", fraction, kSeeds, false);
    RecordProperty("risf_" + std::to_string(fraction), risf.ok);
    RecordProperty("product_gauss_" + std::to_string(fraction), gauss.ok);
    RecordProperty("product_amcl_" + std::to_string(fraction), amcl.ok);
    EXPECT_GE(risf.ok, 12) << "RISF success " << risf.ok << "/" << kSeeds;
    if (fraction >= 0.3) {
      EXPECT_GT(risf.ok, gauss.ok) << "RISF " << risf.ok << " vs Gaussian product " << gauss.ok;
    }
    if (fraction >= 0.5) {
      EXPECT_GE(risf.ok, gauss.ok + 6) << "RISF " << risf.ok << " vs " << gauss.ok;
      EXPECT_LE(gauss.ok, kSeeds / 4) << "the Gaussian product should lose the pose";
    }
  }
}

// Global localisation from 1000 uniform samples, 40 updates of 0.1 m; success = best sample
// within 0.5 m and 0.2 rad. Measured (N = 5): clean RISF 2/5, Gaussian product 2/5; at 30 %
// RISF 2/5, product 0/5. Neither converges reliably here even on clean scans (about 0.2 samples
// start within the success region; the motion noise is small), so this is a recorded measurement
// with no assertion (open: a longer, more exploratory global experiment).
TEST(CentralClaim, GlobalLocalisationWithCorruptedBeams) {
  constexpr int kSeeds = 5;
  for (double fraction : {0.0, 0.3}) {
    const Rate risf = SuccessRate("risf", fraction, kSeeds, true, 40);
    const Rate gauss = SuccessRate("product_gauss", fraction, kSeeds, true, 40);
    RecordProperty("global_risf_" + std::to_string(fraction), risf.ok);
    RecordProperty("global_product_gauss_" + std::to_string(fraction), gauss.ok);
  }
}

}  // namespace
}  // namespace dsloc
