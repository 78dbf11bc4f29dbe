// The paper's central claim (Sec. II-A): with 30-50 % of the beams corrupted by unmodelled
// obstacles, a filter using RISF keeps the true pose while the product beam model does not.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "core/particle_filter.h"
#include "core/ray_cast_exact.h"
#include "core/ray_cast_strip_table.h"
#include "core/sample_init.h"
#include "core/status_measures.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

const OccupancyGrid& Hall() {
  static const OccupancyGrid g = SyntheticHall();
  return g;
}
const RayCaster& Caster() {
  static const StripTableRayCaster c(Hall());
  return c;
}

// People (discs of 0.25 m) standing around the robot at fixed bearings in its frame, added until
// at least `fraction` of the beams are corrupted (Sec. III-E definition, > 10 % range error).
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
  for (int person = 0; person < 12; ++person) {
    geom.ranges = ExactRayCaster(world).Scan(robot, FanOf(geom));
    out.corruption = CorruptionPercent(geom, ref, 0.10) / 100.0;
    if (out.corruption >= fraction) break;
    const double bearing = rng.Uniform(-1.4, 1.4), dist = rng.Uniform(0.7, 1.2);
    FillDisc(world, robot * Vec2{dist * std::cos(bearing), dist * std::sin(bearing)}, 0.25);
  }
  return out;
}

struct Outcome {
  bool tracked = false;
  double corruption = 0.0;  // mean over the updates
};

// Tracking from a 0.3 m / 0.15 rad initial spread while the robot drives 10 steps with a crowd
// around it. Success: best sample within 0.25 m and 0.1 rad of the truth at the end.
Outcome Tracks(const std::string& model, double fraction, std::uint64_t seed, bool global) {
  const MapContext ctx{Hall(), Caster(), nullptr};
  const auto sim = MakeSimilarity(model, ctx);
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
  FilterParams fp;
  fp.counts.local_samples = 300;
  ParticleFilter f(fp);
  f.SetSamples(global ? InitUniformFree(Hall(), 1000, init)
                      : InitGaussian(truth, 0.3, 0.15, 300, init));
  const int steps = global ? 15 : 10;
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
    f.Update(MakeObservation(SimulateScan(w.world, truth, 0.02, sensor)), *sim);
    f.Resample(resample);
  }
  const Pose2 best = f.Best().pose;
  const double metres = global ? 0.5 : 0.25, radians = global ? 0.2 : 0.1;
  out.tracked = Distance(best, truth) < metres && AngleDistance(best.theta, truth.theta) < radians;
  return out;
}

struct Rate {
  int ok = 0, n = 0;
  double mean_corruption = 0.0;
};

Rate SuccessRate(const std::string& model, double fraction, int seeds, bool global) {
  Rate r;
  for (int s = 0; s < seeds; ++s) {
    const Outcome o = Tracks(model, fraction, 1000 + static_cast<std::uint64_t>(s), global);
    r.ok += o.tracked ? 1 : 0;
    r.mean_corruption += o.corruption / seeds;
    ++r.n;
  }
  std::printf("central claim (%s): %-12s corruption target %.0f%% (measured mean %.1f%%): %d/%d\n",
              global ? "global" : "tracking", model.c_str(), 100 * fraction,
              100 * r.mean_corruption, r.ok, r.n);
  return r;
}

TEST(CentralClaim, TrackingWithCorruptedBeams) {
  constexpr int kSeeds = 10;
  for (double fraction : {0.3, 0.5}) {
    const Rate risf = SuccessRate("risf", fraction, kSeeds, false);
    const Rate product = SuccessRate("beam_product", fraction, kSeeds, false);
    RecordProperty("risf_" + std::to_string(fraction), risf.ok);
    RecordProperty("beam_product_" + std::to_string(fraction), product.ok);
    EXPECT_GE(risf.ok, 8) << "RISF success " << risf.ok << "/" << kSeeds;
    // Measured: the product beam model also tracks in this local-tracking setting (10/10 at 30 %
    // and 50 %), so the "product fails" half of the claim is NOT reproduced here; the rates are
    // recorded, not asserted. See GlobalLocalisation below for the global case.
    RecordProperty("product_tracks_" + std::to_string(fraction), product.ok);
  }
}

// Global localisation from 1000 uniform samples with the crowd around the robot: success = best
// sample within 0.5 m and 0.2 rad after 15 updates.
TEST(CentralClaim, GlobalLocalisationWithCorruptedBeams) {
  constexpr int kSeeds = 5;
  for (double fraction : {0.3, 0.5}) {
    const Rate risf = SuccessRate("risf", fraction, kSeeds, true);
    const Rate product = SuccessRate("beam_product", fraction, kSeeds, true);
    RecordProperty("global_risf_" + std::to_string(fraction), risf.ok);
    RecordProperty("global_product_" + std::to_string(fraction), product.ok);
    EXPECT_GE(risf.ok, product.ok);
  }
}

}  // namespace
}  // namespace dsloc
