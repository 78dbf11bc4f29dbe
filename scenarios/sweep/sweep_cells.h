// The cells of a sweep: per scenario and parameter point, the success count with its Wilson 95 %
// score interval and the quantiles of every kept metric; the best region (the cells whose
// interval overlaps the best cell's) and the edges of the working region along one axis.
// Source: Wilson (1927), J. Am. Stat. Assoc. 22:209-212; scenarios/sweeps/README.md.
#pragma once

#include <string>
#include <vector>

#include "scenarios/sweep/sweep_report.h"

namespace dsloc {

struct Interval {
  double lo = 0.0, hi = 1.0;  // fractions
};
// The Wilson score interval of `passed` successes in `n` trials at 95 % (z = 1.959964); [0, 1]
// when n is 0.
Interval Wilson95(int passed, int n);

struct SweepCell {
  std::string scenario;
  SweepPoint point;
  int jobs = 0, passed = 0;
  Interval ci;
  std::vector<MetricQuantiles> metrics;  // one per SweepMeta::metrics entry
  double Rate() const { return jobs ? static_cast<double>(passed) / jobs : 0.0; }
};

// Cells in scenario order (first job id), then point order (ascending values, by name).
std::vector<SweepCell> SummarizeCells(const SweepMeta& meta, const std::vector<SweepRow>& rows);

// Per scenario: the index of its best cell (highest rate; ties: the higher interval bound below,
// then the first) and every cell whose interval overlaps the best one's, in cell order.
struct BestRegion {
  std::string scenario;
  int best = 0;
  std::vector<int> members;
};
std::vector<BestRegion> BestRegions(const std::vector<SweepCell>& cells);
std::string BestRegionTable(const std::vector<SweepCell>& cells,
                            const std::vector<BestRegion>& regions);
// Every cell with its interval: scenario, point, jobs, success % [lo, hi].
std::string CellTable(const SweepMeta& meta, const std::vector<SweepCell>& cells);

// Where the success rate crosses 50 % between neighbours along `axis`, the other parameters
// fixed: one entry per crossing, lines in cell order.
struct SweepEdge {
  std::string scenario;
  SweepPoint rest;                  // the other parameters of the line
  double below = 0.0, above = 0.0;  // the neighbouring axis values around the crossing
  double rate_below = 0.0, rate_above = 0.0;
};
std::vector<SweepEdge> SweepEdges(const std::vector<SweepCell>& cells, const std::string& axis);
std::string EdgeTable(const std::vector<SweepEdge>& edges, const std::string& axis);

// The value of `name` in `p` (the point must hold it).
double PointValue(const SweepPoint& p, const std::string& name);
// `p` without `name`.
SweepPoint Without(const SweepPoint& p, const std::string& name);

}  // namespace dsloc
