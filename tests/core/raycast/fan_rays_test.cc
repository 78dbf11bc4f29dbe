// The fan's rotated rays: every kernel equals RotatedRay bit for bit, edges and axes included.
// Source: core/raycast/internal/fan_rays.h.
#include "core/raycast/internal/fan_rays.h"

#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <optional>
#include <vector>

#include "core/common/random.h"

namespace dsloc::raycast_internal {
namespace {

struct FanCase {
  Vec2 o, rot;
  std::vector<double> ux, uy;
  FanClip clip;
};

// Fans of 1 to 41 beams (tails of every length) from origins inside, on the edges of and outside
// a 300 x 200 cell grid; every fifth fan has a beam on each axis and one 1e-3 off it.
std::vector<FanCase> RandomFans(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<FanCase> fans;
  for (int i = 0; i < n; ++i) {
    FanCase f;
    f.clip = {rng.Uniform(1.0, 500.0), 300.0, 200.0};
    const double edges[] = {0.0, 300.0, rng.Uniform(-20.0, 320.0)};
    f.o = {edges[i % 3], i % 4 == 0 ? 0.0 : rng.Uniform(-20.0, 220.0)};
    const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    f.rot = {std::cos(heading), std::sin(heading)};
    const int beams = 1 + i % 41;
    const double step = rng.Uniform(0.001, 0.2);
    for (int j = 0; j < beams; ++j) {
      f.ux.push_back(std::cos(j * step));
      f.uy.push_back(std::sin(j * step));
    }
    if (i % 5 == 0) {
      f.rot = {1.0, 0.0};
      f.ux.insert(f.ux.end(), {1.0, 0.0, std::cos(1e-3), -1.0});
      f.uy.insert(f.uy.end(), {0.0, 1.0, std::sin(1e-3), 0.0});
    }
    fans.push_back(std::move(f));
  }
  return fans;
}

// The rays of a kernel as RotatedRay gives them (nullopt where it refused the beam).
std::vector<std::optional<MarchRay>> Kernel(void (*kernel)(Vec2, Vec2, const double*, const double*,
                                                           std::size_t, const FanClip&,
                                                           const FanRays&),
                                            const FanCase& f) {
  const std::size_t n = f.ux.size();
  std::vector<float> dx(n, -1.0f), dy(n, -1.0f), t0(n, -1.0f), t1(n, -1.0f);
  std::vector<std::uint8_t> ok((n + 7) / 8, 0xAA);
  kernel(f.o, f.rot, f.ux.data(), f.uy.data(), n, f.clip,
         {dx.data(), dy.data(), t0.data(), t1.data(), ok.data()});
  std::vector<std::optional<MarchRay>> rays(n);
  for (std::size_t j = 0; j < n; ++j) {
    if ((ok[j / 8] >> (j % 8)) & 1u) {
      rays[j] = MarchRay{
          static_cast<float>(f.o.x), static_cast<float>(f.o.y), dx[j], dy[j], t0[j], t1[j]};
    }
  }
  return rays;
}

bool SameRay(const MarchRay& a, const MarchRay& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(RotatedRays, KernelsEqualOneBeamAtATime) {
  int beams = 0, kept = 0, mismatches = 0, inside = 0, kept_inside = 0;
  for (const FanCase& f : RandomFans(2000, 7)) {
    const bool within = f.o.x > 0.0 && f.o.x < f.clip.width && f.o.y > 0.0 && f.o.y < f.clip.height;
    const auto scalar = Kernel(RotatedRaysScalar, f);
    const auto dispatched = Kernel(RotatedRays, f);
    const auto avx2 = RotatedRaysAvx2Usable() ? Kernel(RotatedRaysAvx2, f) : scalar;
    const auto avx512 = RotatedRaysAvx512Usable() ? Kernel(RotatedRaysAvx512, f) : scalar;
    for (std::size_t j = 0; j < f.ux.size(); ++j) {
      MarchRay want;
      const bool keep = RotatedRay(f.o, f.rot, {f.ux[j], f.uy[j]}, f.clip, want);
      ++beams;
      kept += keep;
      inside += within;
      kept_inside += within && keep;
      for (const auto* got : {&scalar[j], &dispatched[j], &avx2[j], &avx512[j]}) {
        if (got->has_value() != keep || (keep && !SameRay(**got, want))) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << beams << " beams";
  // Both outcomes occur (a third of the origins lie on or outside the grid's edges, so many
  // spans are empty): at least a quarter of the beams are kept, the axis beams are not; from
  // origins inside the grid the fast path takes more than nine beams in ten (95 % here).
  EXPECT_GT(kept, beams / 4);
  EXPECT_LT(kept, beams);
  EXPECT_GT(kept_inside, 9 * inside / 10) << kept_inside << " of " << inside;
  if (!RotatedRaysAvx2Usable() || !RotatedRaysAvx512Usable()) {
    GTEST_SKIP() << "this CPU lacks AVX2 or AVX-512 F and VL: those kernels were not compared";
  }
}

TEST(RotatedRay, RefusesAnAxisBeamAndAnEmptySpan) {
  const FanClip clip{100.0, 50.0, 50.0};
  MarchRay r;
  EXPECT_FALSE(RotatedRay({10.0, 10.0}, {1.0, 0.0}, {1.0, 0.0}, clip, r));  // along x
  // Outside the grid, pointing away from it.
  EXPECT_FALSE(RotatedRay({-5.0, -5.0}, {1.0, 0.0}, {-0.6, -0.8}, clip, r));
  ASSERT_TRUE(RotatedRay({10.0, 10.0}, {1.0, 0.0}, {0.6, 0.8}, clip, r));
  EXPECT_FLOAT_EQ(r.t, 0.0f);
  EXPECT_FLOAT_EQ(r.t_end, 50.0f);  // leaves through the top, y = 10 + 0.8 t = 50
}

}  // namespace
}  // namespace dsloc::raycast_internal
