// Sweep cells, Wilson intervals, the best region and the 50 % edges.
// Source: Wilson (1927) score interval; dsloc sweep schema (scenarios/sweeps/README.md).
#include "scenarios/sweep/sweep_cells.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/trace_format.h"

namespace dsloc {
namespace {

std::string Pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}

std::string Percent(double f) { return FormatFixed(100.0 * f, 0); }

std::string RateText(const SweepCell& c) {
  return Percent(c.Rate()) + " % [" + Percent(c.ci.lo) + ", " + Percent(c.ci.hi) + "]";
}

}  // namespace

Interval Wilson95(int passed, int n) {
  if (n <= 0) return {};
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(passed) / nn;
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double PointValue(const SweepPoint& p, const std::string& name) {
  for (const auto& [k, v] : p) {
    if (k == name) return v;
  }
  return 0.0;
}

SweepPoint Without(const SweepPoint& p, const std::string& name) {
  SweepPoint out;
  for (const auto& kv : p) {
    if (kv.first != name) out.push_back(kv);
  }
  return out;
}

std::vector<SweepCell> SummarizeCells(const SweepMeta& meta, const std::vector<SweepRow>& rows) {
  std::vector<std::string> scenarios;  // in order of first appearance (rows sorted by job id)
  for (const auto& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) {
      scenarios.push_back(r.scenario);
    }
  }
  std::vector<SweepCell> cells;
  for (const auto& sc : scenarios) {
    std::map<SweepPoint, std::vector<const SweepRow*>> by_point;  // ordered: ascending points
    for (const auto& r : rows) {
      if (r.scenario == sc) by_point[r.params].push_back(&r);
    }
    for (const auto& [point, members] : by_point) {
      SweepCell c;
      c.scenario = sc;
      c.point = point;
      c.jobs = static_cast<int>(members.size());
      for (const SweepRow* r : members) c.passed += r->pass ? 1 : 0;
      c.ci = Wilson95(c.passed, c.jobs);
      for (std::size_t k = 0; k < meta.metrics.size(); ++k) {
        std::vector<double> values;
        for (const SweepRow* r : members) {
          if (k < r->metrics.size() && r->metrics[k]) values.push_back(*r->metrics[k]);
        }
        c.metrics.push_back(Quantiles(values));
      }
      cells.push_back(c);
    }
  }
  return cells;
}

std::vector<BestRegion> BestRegions(const std::vector<SweepCell>& cells) {
  std::vector<BestRegion> out;
  for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
    const SweepCell& c = cells[static_cast<std::size_t>(i)];
    if (out.empty() || out.back().scenario != c.scenario) out.push_back({c.scenario, i, {}});
    const SweepCell& b = cells[static_cast<std::size_t>(out.back().best)];
    if (c.Rate() > b.Rate() || (c.Rate() == b.Rate() && c.ci.lo > b.ci.lo)) out.back().best = i;
  }
  for (BestRegion& r : out) {
    const SweepCell& b = cells[static_cast<std::size_t>(r.best)];
    for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
      const SweepCell& c = cells[static_cast<std::size_t>(i)];
      if (c.scenario == r.scenario && c.ci.hi >= b.ci.lo && c.ci.lo <= b.ci.hi) {
        r.members.push_back(i);
      }
    }
  }
  return out;
}

std::string BestRegionTable(const std::vector<SweepCell>& cells,
                            const std::vector<BestRegion>& regions) {
  std::string out;
  for (const BestRegion& r : regions) {
    const SweepCell& b = cells[static_cast<std::size_t>(r.best)];
    out += "\n" + r.scenario + "  best region: " + std::to_string(r.members.size()) +
           " cell(s) whose 95 % interval overlaps the best cell's (" + RateText(b) + ")\n";
    for (int i : r.members) {
      const SweepCell& c = cells[static_cast<std::size_t>(i)];
      out += (i == r.best ? "  * " : "    ") + Pad(RateText(c), 16) + "  " +
             std::to_string(c.jobs) + " jobs  " + FormatPoint(c.point) + "\n";
    }
  }
  return out;
}

std::string CellTable(const SweepMeta& meta, const std::vector<SweepCell>& cells) {
  std::string out;
  std::string prev;
  for (const SweepCell& c : cells) {
    if (c.scenario != prev) {
      out += "\n" + c.scenario + "  per point: success with its Wilson 95 % interval";
      for (const auto& m : meta.metrics) out += "; " + m;
      out += " (median)\n";
      prev = c.scenario;
    }
    out += Pad(RateText(c), 16) + Pad(std::to_string(c.jobs), 6) + " jobs";
    for (const MetricQuantiles& q : c.metrics) out += "  " + (q.n ? FormatFixed(q.p50, 3) : "-");
    out += "  " + FormatPoint(c.point) + "\n";
  }
  return out;
}

std::vector<SweepEdge> SweepEdges(const std::vector<SweepCell>& cells, const std::string& axis) {
  // Lines: (scenario, the other parameters) -> cells by axis value, in first-seen order.
  std::vector<std::pair<std::pair<std::string, SweepPoint>, std::map<double, const SweepCell*>>>
      lines;
  for (const SweepCell& c : cells) {
    bool has = false;
    for (const auto& kv : c.point) has = has || kv.first == axis;
    if (!has) continue;
    const auto key = std::make_pair(c.scenario, Without(c.point, axis));
    auto it =
        std::find_if(lines.begin(), lines.end(), [&key](const auto& l) { return l.first == key; });
    if (it == lines.end()) {
      lines.push_back({key, {}});
      it = lines.end() - 1;
    }
    it->second[PointValue(c.point, axis)] = &c;
  }
  std::vector<SweepEdge> out;
  for (const auto& [key, line] : lines) {
    const SweepCell* prev = nullptr;
    for (const auto& [v, c] : line) {
      if (prev && (prev->Rate() >= 0.5) != (c->Rate() >= 0.5)) {
        out.push_back(
            {key.first, key.second, PointValue(prev->point, axis), v, prev->Rate(), c->Rate()});
      }
      prev = c;
    }
  }
  return out;
}

std::string EdgeTable(const std::vector<SweepEdge>& edges, const std::string& axis) {
  std::string out = "\n50 % edges along " + axis + ": " + std::to_string(edges.size()) + "\n";
  for (const SweepEdge& e : edges) {
    out += "  " + e.scenario + "  " + (e.rest.empty() ? "" : FormatPoint(e.rest) + "  ") +
           "between " + FormatValue(e.below) + " (" + Percent(e.rate_below) + " %) and " +
           FormatValue(e.above) + " (" + Percent(e.rate_above) + " %)\n";
  }
  return out;
}

}  // namespace dsloc
