// One round of adaptive sweep refinement: new axis points between changing neighbours, new seeds
// for wide intervals at the finest step.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); Wilson (1927) via sweep_cells.h.
#include "scenarios/sweep/sweep_refine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "core/io/input_error.h"
#include "scenarios/sweep/sweep_cells.h"
#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
namespace {

struct LineCell {
  int passed = 0;
  std::set<std::uint64_t> seeds;
  double Rate() const { return seeds.empty() ? 0.0 : static_cast<double>(passed) / seeds.size(); }
  double Width() const {
    const Interval ci = Wilson95(passed, static_cast<int>(seeds.size()));
    return ci.hi - ci.lo;
  }
};

double Canonical(double v) { return std::strtod(FormatValue(v).c_str(), nullptr); }

SweepPoint With(SweepPoint p, const std::string& axis, double v) {
  for (auto& kv : p) {
    if (kv.first == axis) kv.second = v;
  }
  return p;
}

}  // namespace

void CheckRefineOptions(const SweepSpec& spec, const RefineOptions& o) {
  if (std::find(spec.parameters.begin(), spec.parameters.end(), o.axis) == spec.parameters.end()) {
    std::string known;
    for (const auto& p : spec.parameters) known += (known.empty() ? "" : ", ") + p;
    throw InputError("--axis " + o.axis + ": not a parameter of " + spec.file +
                     " (its: " + (known.empty() ? "none" : known) + ")");
  }
  if (!(o.step > 0) || !std::isfinite(o.step)) throw InputError("--to: expected a step > 0");
  if (!(o.min_change > 0 && o.min_change <= 1)) {
    throw InputError("--min-change: expected a fraction in (0, 1]");
  }
  if (!(o.max_width > 0 && o.max_width <= 1)) {
    throw InputError("--max-width: expected a fraction in (0, 1]");
  }
  if (o.max_seeds < 0 || o.max_seeds > 100000) throw InputError("--max-seeds: expected 0..100000");
}

std::vector<ExtraJob> NextRefinement(const SweepSpec& spec, const std::vector<SweepRow>& rows,
                                     const RefineOptions& o, std::int64_t next_id) {
  const std::size_t max_seeds =
      o.max_seeds > 0 ? static_cast<std::size_t>(o.max_seeds) : 4 * spec.seeds.size();
  const double eps = 1e-9 * o.step;
  std::vector<ExtraJob> out;
  for (int si = 0; si < static_cast<int>(spec.scenarios.size()); ++si) {
    const std::string& sc = spec.scenarios[static_cast<std::size_t>(si)];
    std::map<SweepPoint, LineCell> cells;
    for (const auto& r : rows) {
      if (r.scenario != sc) continue;
      LineCell& c = cells[r.params];
      c.passed += r.pass ? 1 : 0;
      c.seeds.insert(r.seed);
    }
    // Lines along the axis: the other parameters -> axis value -> point.
    std::map<SweepPoint, std::map<double, SweepPoint>> lines;
    for (const auto& [p, c] : cells) {
      if (std::any_of(p.begin(), p.end(), [&o](const auto& kv) { return kv.first == o.axis; })) {
        lines[Without(p, o.axis)][PointValue(p, o.axis)] = p;
      }
    }
    std::set<SweepPoint> new_points;
    std::map<SweepPoint, std::size_t> more_seeds;  // existing cell -> seeds it should have
    for (const auto& [rest, line] : lines) {
      for (auto it = line.begin(); std::next(it) != line.end(); ++it) {
        const auto nx = std::next(it);
        const LineCell& a = cells.at(it->second);
        const LineCell& b = cells.at(nx->second);
        const bool crosses = (a.Rate() >= 0.5) != (b.Rate() >= 0.5);
        if (!crosses && std::abs(a.Rate() - b.Rate()) <= o.min_change) continue;
        const double gap = nx->first - it->first;
        if (gap > o.step + eps) {
          const double k = std::max(1.0, std::round(gap / 2 / o.step));
          const double m = Canonical(it->first + k * o.step);
          if (m > it->first + eps && m < nx->first - eps) {
            new_points.insert(With(it->second, o.axis, m));
          }
          continue;
        }
        for (const auto* p : {&it->second, &nx->second}) {
          const LineCell& c = cells.at(*p);
          if (c.Width() > o.max_width && c.seeds.size() < max_seeds) {
            more_seeds[*p] = std::min(max_seeds, 2 * c.seeds.size());
          }
        }
      }
    }
    for (const SweepPoint& p : new_points) {
      for (const auto& [name, v] : p) {
        const std::string bad = CheckOverrideValue(name, v);
        if (!bad.empty()) {
          throw InputError("--to " + FormatValue(o.step) + ": the point " + FormatPoint(p) +
                           " is not valid (" + name + ": expected " + bad + ")");
        }
      }
      for (const auto seed : spec.seeds) out.push_back({next_id++, si, p, seed});
    }
    for (const auto& [p, want] : more_seeds) {
      const LineCell& c = cells.at(p);
      std::uint64_t seed = *c.seeds.rbegin();
      for (std::size_t have = c.seeds.size(); have < want; ++have) {
        while (c.seeds.count(++seed)) {
        }
        out.push_back({next_id++, si, p, seed});
      }
    }
  }
  return out;
}

}  // namespace dsloc
