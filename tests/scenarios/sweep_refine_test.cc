// Sweep cells and refinement on rows built inline: Wilson intervals, the best region, the 50 %
// edge, and refinement rounds that find a fine grid's edge with fewer jobs, deterministically.
// Source: Wilson (1927); scenarios/sweep/sweep_refine.h.
#include "scenarios/sweep/sweep_refine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/input_error.h"
#include "scenarios/sweep/sweep_cells.h"

namespace dsloc {
namespace {

TEST(SweepCells, WilsonIntervalsMatchTheScoreFormula) {
  // 14 of 20: p = 0.7, the textbook interval [0.481, 0.855].
  const Interval a = Wilson95(14, 20);
  EXPECT_NEAR(a.lo, 0.4810, 5e-4);
  EXPECT_NEAR(a.hi, 0.8545, 5e-4);
  const Interval all = Wilson95(10, 10), none = Wilson95(0, 10);
  EXPECT_NEAR(all.lo, 0.7225, 5e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 1 - 0.7225, 5e-4);
  EXPECT_DOUBLE_EQ(Wilson95(0, 0).lo, 0.0);
  EXPECT_DOUBLE_EQ(Wilson95(0, 0).hi, 1.0);
}

// One scenario, axis x; success when x is below `edge` (seed-independent), or by seed parity
// inside [noisy_lo, noisy_hi].
struct Model {
  double edge = 0.55, noisy_lo = 1e9, noisy_hi = -1e9;
  bool Pass(double x, std::uint64_t seed) const {
    if (x >= noisy_lo && x <= noisy_hi) return seed % 2 == 0;
    return x < edge;
  }
};

SweepSpec Spec(int seeds) {
  SweepSpec s;
  s.file = "s.yaml";
  s.scenarios = {"a.yaml"};
  s.parameters = {"thresholds.corruption_percent"};
  for (int i = 1; i <= seeds; ++i) s.seeds.push_back(static_cast<std::uint64_t>(i));
  return s;
}

SweepRow MakeRow(std::int64_t id, double x, std::uint64_t seed, const Model& m) {
  SweepRow r;
  r.job_id = id;
  r.scenario = "a.yaml";
  r.seed = seed;
  r.params = {{"thresholds.corruption_percent", x}};
  r.pass = m.Pass(x, seed);
  return r;
}

// Rows of the coarse grid, then refinement rounds until done; returns every row.
std::vector<SweepRow> Refine(const SweepSpec& spec, const std::vector<double>& grid,
                             const RefineOptions& o, const Model& m) {
  std::vector<SweepRow> rows;
  for (double x : grid) {
    for (auto s : spec.seeds)
      rows.push_back(MakeRow(static_cast<std::int64_t>(rows.size()), x, s, m));
  }
  for (int round = 0; round < 50; ++round) {
    const auto next = NextRefinement(spec, rows, o, static_cast<std::int64_t>(rows.size()));
    if (next.empty()) break;
    for (const ExtraJob& j : next) {
      EXPECT_EQ(j.id, static_cast<std::int64_t>(rows.size()));
      rows.push_back(MakeRow(j.id, j.point.front().second, j.seed, m));
    }
  }
  return rows;
}

SweepMeta Meta() {
  SweepMeta m;
  m.parameters = {"thresholds.corruption_percent"};
  return m;
}

TEST(SweepRefine, FindsTheFineGridsEdgeWithFewerJobs) {
  const SweepSpec spec = Spec(10);
  RefineOptions o;
  o.axis = "thresholds.corruption_percent";
  o.step = 1;
  const Model m{52.5};
  std::vector<double> fine, coarse = {0, 25, 50, 75, 100};
  for (int x = 0; x <= 100; ++x) fine.push_back(x);
  const auto refined = Refine(spec, coarse, o, m);
  std::vector<SweepRow> full;
  for (double x : fine) {
    for (auto s : spec.seeds)
      full.push_back(MakeRow(static_cast<std::int64_t>(full.size()), x, s, m));
  }
  const auto e1 = SweepEdges(SummarizeCells(Meta(), refined), o.axis);
  const auto e2 = SweepEdges(SummarizeCells(Meta(), full), o.axis);
  ASSERT_EQ(e1.size(), 1u);
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_EQ(e1[0].below, 52);
  EXPECT_EQ(e1[0].above, 53);
  EXPECT_EQ(e2[0].below, e1[0].below);
  EXPECT_EQ(e2[0].above, e1[0].above);
  EXPECT_LE(3 * refined.size(), full.size()) << refined.size() << " vs " << full.size();
  // Deterministic: the same rows give the same rounds.
  const auto again = Refine(spec, coarse, o, m);
  ASSERT_EQ(again.size(), refined.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].params, refined[i].params);
    EXPECT_EQ(again[i].seed, refined[i].seed);
  }
}

TEST(SweepRefine, AddsSeedsOnlyWhereTheIntervalIsTooWide) {
  const SweepSpec spec = Spec(10);
  RefineOptions o;
  o.axis = "thresholds.corruption_percent";
  o.step = 10;
  // 50 is a coin flip: 5 of 10, interval [0.24, 0.76], too wide; its neighbours are sure.
  const Model m{55, 50, 50};
  const auto rows = Refine(spec, {40, 50, 60}, o, m);
  int at50 = 0, at40 = 0, at60 = 0;
  for (const auto& r : rows) {
    const double x = r.params.front().second;
    at50 += x == 50;
    at40 += x == 40;
    at60 += x == 60;
  }
  EXPECT_EQ(at50, 40);  // doubled twice, up to 4 x the spec's seeds
  EXPECT_EQ(at40, 10);
  EXPECT_EQ(at60, 10);
  EXPECT_EQ(rows.size(), 60u);  // no new points: the axis is at its finest step
}

TEST(SweepRefine, BestRegionHoldsTheCellsOverlappingTheBest) {
  const SweepSpec spec = Spec(20);
  const Model m{52.5, 40, 40};
  std::vector<SweepRow> rows;
  for (double x : {30.0, 40.0, 50.0, 60.0}) {
    for (auto s : spec.seeds)
      rows.push_back(MakeRow(static_cast<std::int64_t>(rows.size()), x, s, m));
  }
  const auto cells = SummarizeCells(Meta(), rows);
  const auto regions = BestRegions(cells);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].best, 0);  // 30 and 50 both pass every seed: the first wins the tie
  EXPECT_EQ(regions[0].members, (std::vector<int>{0, 2}));  // 40 is 50 % [30, 70]: out
  EXPECT_THAT(BestRegionTable(cells, regions), ::testing::HasSubstr("2 cell(s)"));
}

TEST(SweepRefine, OptionsAreChecked) {
  const SweepSpec spec = Spec(2);
  RefineOptions o;
  o.axis = "samples.global";
  o.step = 1;
  EXPECT_THROW(CheckRefineOptions(spec, o), InputError);
  o.axis = "thresholds.corruption_percent";
  o.step = 0;
  EXPECT_THROW(CheckRefineOptions(spec, o), InputError);
  o.step = 1;
  EXPECT_NO_THROW(CheckRefineOptions(spec, o));
}

}  // namespace
}  // namespace dsloc
