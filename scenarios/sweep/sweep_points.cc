// Reads the grid, list and seeds sections of a sweep spec.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); dsloc input rules (file:line:col).
#include "scenarios/sweep/sweep_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
namespace {

std::string At(const std::string& file, const YAML::Node& n, const std::string& key) {
  const YAML::Mark m = n.Mark();
  const std::string pos =
      m.line < 0 ? "" : std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
  return file + ":" + pos + key;
}

double ScalarNumber(const std::string& file, const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    std::size_t used = 0;
    try {
      v = std::stod(n.Scalar(), &used);
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == n.Scalar().size() && std::isfinite(v);
  }
  if (!ok) throw InputError(At(file, n, key) + ": expected a finite number");
  return v;
}

double OverrideValue(const std::string& file, const YAML::Node& n, const std::string& name) {
  const double v = ScalarNumber(file, n, name);
  const std::string bad = CheckOverrideValue(name, v);
  if (!bad.empty()) {
    throw InputError(At(file, n, name) + ": expected " + bad + ", got '" + n.Scalar() + "'");
  }
  return v;
}

std::string CheckName(const std::string& file, const YAML::Node& key, const std::string& where) {
  const std::string name = key.IsScalar() ? key.Scalar() : "";
  if (!IsSweepOverride(name)) {
    std::string known;
    for (const auto& k : SweepOverrideNames()) known += (known.empty() ? "" : ", ") + k;
    throw InputError(At(file, key, where + "." + name) + ": unknown parameter (known: " + known +
                     ")");
  }
  return name;
}

// A grid axis: a list of values, or {from, to, step}.
std::vector<double> Axis(const std::string& file, const YAML::Node& n, const std::string& name) {
  const std::string key = "grid." + name;
  std::vector<double> values;
  if (n.IsSequence() && n.size() > 0) {
    for (const auto& v : n) values.push_back(OverrideValue(file, v, name));
  } else if (n.IsMap()) {
    YamlMap m(n, file, key);
    const double from = m.Number("from"), to = m.Number("to");
    const double step = m.Number("step", Range::Positive());
    m.Finish();
    if (to < from) throw InputError(m.Where("to") + ": expected a number >= from");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > 100000) throw InputError(m.Where("step") + ": more than 100000 values");
    for (int i = 0; i < static_cast<int>(count); ++i) {
      const double v = from + i * step;
      const std::string bad = CheckOverrideValue(name, v);
      if (!bad.empty())
        throw InputError(At(file, n, key) + ": value " + FormatValue(v) + ": expected " + bad);
      values.push_back(v);
    }
  } else {
    throw InputError(At(file, n, key) +
                     ": expected a non-empty list of values or {from, to, step}");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        throw InputError(At(file, n, key) + ": value " + FormatValue(values[i]) +
                         " is listed twice");
      }
    }
  }
  return values;
}

}  // namespace

std::vector<SweepPoint> ReadSweepGrid(const std::string& file, const YAML::Node& grid) {
  std::vector<SweepPoint> points = {{}};
  for (const auto& kv : grid) {
    const std::string name = CheckName(file, kv.first, "grid");
    const std::vector<double> axis = Axis(file, kv.second, name);
    if (points.size() * axis.size() > kMaxSweepPoints) {
      throw InputError(At(file, kv.first, "grid." + name) + ": the grid has " +
                       std::to_string(points.size()) + " x " + std::to_string(axis.size()) +
                       " points with this axis, more than the cap of " +
                       std::to_string(kMaxSweepPoints));
    }
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points) {
      for (double v : axis) {
        SweepPoint q = p;
        q.emplace_back(name, v);
        next.push_back(q);
      }
    }
    points = next;
  }
  return points;
}

std::vector<SweepPoint> ReadSweepList(const std::string& file, const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0) {
    throw InputError(At(file, list, "list") + ": expected a non-empty list of {parameter: value}");
  }
  std::vector<SweepPoint> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = "list[" + std::to_string(i) + "]";
    if (!e.IsMap())
      throw InputError(At(file, e, where) + ": expected a mapping {parameter: value}");
    SweepPoint p;
    for (const auto& kv : e) {
      const std::string name = CheckName(file, kv.first, where);
      p.emplace_back(name, OverrideValue(file, kv.second, name));
    }
    points.push_back(p);
  }
  return points;
}

std::vector<std::uint64_t> ReadSweepSeeds(YamlMap& m, const YAML::Node& n,
                                          const std::string& file) {
  std::vector<std::uint64_t> seeds;
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (n.IsMap()) {
    YamlMap s = m.Map("seeds");
    const auto from =
        static_cast<std::uint64_t>(s.Integer("from", 0, std::numeric_limits<std::int64_t>::max()));
    const auto count = static_cast<std::uint64_t>(s.Integer("count", 1, 100000));
    s.Finish();
    if (from > kMax - count) throw InputError(s.Where("count") + ": seeds overflow");
    for (std::uint64_t i = 0; i < count; ++i) seeds.push_back(from + i);
  } else if (n.IsSequence() && n.size() > 0) {
    m.Strings("seeds", 1);  // marks the key as read
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string key = "seeds[" + std::to_string(i) + "]";
      const YAML::Node v = n[i];
      std::size_t used = 0;
      long long s = -1;
      try {
        s = v.IsScalar() ? std::stoll(v.Scalar(), &used) : -1;
      } catch (const std::exception&) {
        s = -1;
      }
      if (s < 0 || used != v.Scalar().size()) {
        throw InputError(At(file, v, key) + ": expected an integer seed >= 0");
      }
      if (std::find(seeds.begin(), seeds.end(), static_cast<std::uint64_t>(s)) != seeds.end()) {
        throw InputError(At(file, v, key) + ": seed " + v.Scalar() + " is listed twice");
      }
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
  } else {
    m.Fail("seeds", "{from, count} or a non-empty list of seeds");
  }
  return seeds;
}

}  // namespace dsloc
