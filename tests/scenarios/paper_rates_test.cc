// Multi-seed rates of the paper scenarios (CTest label `rates`). The printed rates are the
// measured figures; the assertions are regression floors set from measurements with margin.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenarios/closed_loop.h"

namespace dsloc {
namespace {

RunScenario Paper(const std::string& name) {
  return LoadRunScenario(std::string(DSLOC_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml");
}

bool AllPass(const RunResult& r) {
  for (const auto& c : r.checks) {
    if (!c.pass) return false;
  }
  return true;
}

// Required bar: 98 of 100 seeds, every expectation including no wrong published pose (`dsloc run
// --seeds 1-100`, the `long` test, measures that; core/LOCALIZER.md has the figures). Since the
// ambiguity check seeds 1..20 all pass; the floor is that less a margin, a regression guard.
TEST(PaperRates, Fig6GlobalToLocalOverSeeds) {
  const RunScenario s = Paper("fig6_global_to_local");
  int pass = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RunOptions o;
    o.seed = seed;
    pass += AllPass(RunClosedLoop(s, o)) ? 1 : 0;
  }
  std::printf("fig6_global_to_local: %d/20 seeds pass\n", pass);
  EXPECT_GE(pass, 19);
}

// Kidnapping: tracking, carried elsewhere at 20 s, lost, respread, localised again
// with a final error below 0.10 m / 3 deg and no wrong published pose. Since the ambiguity check
// seeds 1..20 all pass (before it 10/20 with the published-error check: re-convergence on a
// look-alike place); the floor is that less a margin, a regression guard.
TEST(PaperRates, KidnappedOverSeeds) {
  const RunScenario s = Paper("kidnapped");
  int pass = 0, left_p16 = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = RunClosedLoop(s, o);
    pass += AllPass(r) ? 1 : 0;
    // The net left P16 after the kidnapping on every seed (the detector, not the re-search).
    bool left = false;
    for (const auto& rec : r.records) {
      left = left || (rec.time > 20.0 && rec.step.source == PositionSource::kUnknown);
    }
    left_p16 += left ? 1 : 0;
  }
  std::printf("kidnapped: %d/20 seeds pass, %d/20 leave P16 for P17\n", pass, left_p16);
  EXPECT_EQ(left_p16, 20);
  EXPECT_GE(pass, 19);
}

// The marking sequence of Fig. 8 holds on every seed; the comparison with always-updating is
// reported (max error in the crowd window, with and without status switching). Measured on
// seeds 1..10: lower 8/10, not higher 9/10 (RISF alone is robust enough that always updating a
// standing robot rarely hurts by much).
TEST(PaperRates, Fig8CrowdOverSeeds) {
  const RunScenario s = Paper("fig8_crowd");
  int sequence = 0, lower = 0, not_higher = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    RunOptions with, without;
    with.seed = without.seed = seed;
    without.status_switching = false;
    const RunResult a = RunClosedLoop(s, with), b = RunClosedLoop(s, without);
    sequence += a.checks.front().pass ? 1 : 0;
    auto window_max = [&](const RunResult& r) {
      std::vector<UpdateRecord> u;
      for (const auto& rec : r.records) u.push_back(rec.update);
      return MaxPositionError(u, s.expect.error_from, s.expect.error_until);
    };
    const double ea = window_max(a), eb = window_max(b);
    lower += ea < eb ? 1 : 0;
    not_higher += ea <= eb ? 1 : 0;
  }
  std::printf("fig8_crowd: sequence %d/10, max error lower %d/10, not higher %d/10\n", sequence,
              lower, not_higher);
  EXPECT_EQ(sequence, 10);
  EXPECT_GE(not_higher, 8);
  EXPECT_GE(lower, 7);
}

// Paper Sec. III-B: ASF converges faster and gives better orientation in polygonal environments.
// PSR1 in the office from a 0.4 m / 11 deg initial spread, 20 seeds, RISF alone vs RISF+ASF.
TEST(PaperRates, AsfHelpsInThePolygonalOffice) {
  double heading[2] = {0, 0}, position[2] = {0, 0}, heading_s[2] = {0, 0}, position_s[2] = {0, 0};
  for (int asf = 0; asf < 2; ++asf) {
    RunScenario s = Paper("polygonal_office");
    s.feature_map = asf == 1;
    s.localizer.initial_sd_xy = 0.4;
    s.localizer.initial_sd_theta = 0.2;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      RunOptions o;
      o.seed = seed;
      const RunResult r = RunClosedLoop(s, o);
      double h = 0, p = 0;
      int k = 0;
      // Convergence: the time from which the heading stays within 1 deg (the position within
      // 0.05 m) to the end of the run.
      double heading_from = 0.0, position_from = 0.0;
      for (const auto& rec : r.records) {
        const double dh = AngleDistance(rec.step.best.theta, rec.truth.theta);
        const double dp = Distance(rec.step.best, rec.truth);
        if (dh >= 1.0 / 57.29578) heading_from = rec.time;
        if (dp >= 0.05) position_from = rec.time;
        if (rec.time <= 2.0) continue;
        h += dh;
        p += dp;
        ++k;
      }
      heading[asf] += h / k / 20.0;
      position[asf] += p / k / 20.0;
      heading_s[asf] += heading_from / 20.0;
      position_s[asf] += position_from / 20.0;
    }
  }
  std::printf(
      "polygonal_office, mean over 20 seeds after 2 s: RISF %.3f deg / %.3f m, "
      "RISF+ASF %.3f deg / %.3f m; heading within 1 deg for good after %.2f / %.2f s, "
      "position within 0.05 m after %.2f / %.2f s (RISF / RISF+ASF)\n",
      heading[0] * 57.29578, position[0], heading[1] * 57.29578, position[1], heading_s[0],
      heading_s[1], position_s[0], position_s[1]);
  // The paper claims faster convergence and better orientation. Measured: the heading settles
  // within 1 deg after 2.2 s instead of 9.3 s and is 16 % closer after 2 s (0.282 vs 0.337 deg).
  // The position is not helped: with the estimate at the highest-weight sample, ASF's sharp
  // heading peak picks that sample, and the position along the walls is looser (0.033 vs
  // 0.017 m, within 0.05 m for good after 14.1 s instead of 1.5 s).
  EXPECT_LT(heading_s[1], 0.5 * heading_s[0]);
  EXPECT_LT(heading[1], 0.9 * heading[0]);
  // Regression guards on the position cost (measured 1.94 x RISF's).
  EXPECT_LT(position[1], 0.05);
  EXPECT_LT(position[1], 2.5 * position[0]);
}

}  // namespace
}  // namespace dsloc
