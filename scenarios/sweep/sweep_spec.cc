// Loads, validates and expands a sweep spec into its job list.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); dsloc input rules (file:line:col).
#include "scenarios/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/io/yaml_map.h"
#include "core/random.h"
#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
namespace {

constexpr std::size_t kMaxJobs = 10'000'000;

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
      if (!bad.empty()) throw InputError(At(file, n, key) + ": value " + FormatValue(v) +
                                         ": expected " + bad);
      values.push_back(v);
    }
  } else {
    throw InputError(At(file, n, key) + ": expected a non-empty list of values or {from, to, step}");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        throw InputError(At(file, n, key) + ": value " + FormatValue(values[i]) + " is listed twice");
      }
    }
  }
  return values;
}

std::vector<SweepPoint> Grid(const std::string& file, const YAML::Node& grid) {
  std::vector<SweepPoint> points = {{}};
  for (const auto& kv : grid) {
    const std::string name = CheckName(file, kv.first, "grid");
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : points) {
      for (double v : Axis(file, kv.second, name)) {
        SweepPoint q = p;
        q.emplace_back(name, v);
        next.push_back(q);
      }
    }
    points = next;
  }
  return points;
}

std::vector<SweepPoint> List(const std::string& file, const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0) {
    throw InputError(At(file, list, "list") + ": expected a non-empty list of {parameter: value}");
  }
  std::vector<SweepPoint> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = "list[" + std::to_string(i) + "]";
    if (!e.IsMap()) throw InputError(At(file, e, where) + ": expected a mapping {parameter: value}");
    SweepPoint p;
    for (const auto& kv : e) {
      const std::string name = CheckName(file, kv.first, where);
      p.emplace_back(name, OverrideValue(file, kv.second, name));
    }
    points.push_back(p);
  }
  return points;
}

std::vector<std::uint64_t> Seeds(YamlMap& m, const YAML::Node& n, const std::string& file) {
  std::vector<std::uint64_t> seeds;
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (n.IsMap()) {
    YamlMap s = m.Map("seeds");
    const auto from = static_cast<std::uint64_t>(s.Integer("from", 0, std::numeric_limits<std::int64_t>::max()));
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

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string FormatValue(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string FormatPoint(const SweepPoint& p) {
  std::string s;
  for (const auto& [k, v] : p) s += (s.empty() ? "" : " ") + k + "=" + FormatValue(v);
  return s.empty() ? "(base)" : s;
}

std::string PointJson(const SweepPoint& p) {
  std::string s = "{";
  for (std::size_t i = 0; i < p.size(); ++i) {
    s += (i ? ",\"" : "\"") + p[i].first + "\":" + FormatValue(p[i].second);
  }
  return s + "}";
}

SweepSpec LoadSweepSpec(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  const YAML::Node root = YAML::LoadFile(path);  // the same text; raw nodes for grid and list
  SweepSpec spec;
  spec.file = path;
  spec.scenarios = m.Strings("scenarios", 1);
  for (const auto& s : spec.scenarios) spec.scenario_paths.push_back(ResolveBeside(path, s));
  std::vector<SweepPoint> grid = {{}}, list = {{}};
  if (m.Has("grid")) {
    m.Map("grid");
    grid = Grid(path, root["grid"]);
  }
  if (m.Has("list")) {
    m.MapList("list");
    list = List(path, root["list"]);
  }
  if (!m.Has("seeds")) m.Fail("seeds", "{from, count} or a non-empty list of seeds");
  spec.seeds = Seeds(m, root["seeds"], path);
  spec.metrics = SweepMetricNames();
  if (m.Has("metrics")) {
    spec.metrics = m.Strings("metrics", 1);
    for (const auto& name : spec.metrics) {
      const auto& all = SweepMetricNames();
      if (std::find(all.begin(), all.end(), name) == all.end()) {
        std::string known;
        for (const auto& k : all) known += (known.empty() ? "" : ", ") + k;
        throw InputError(m.Where("metrics") + ": unknown metric '" + name + "' (known: " + known + ")");
      }
    }
  }
  m.Finish();
  for (const SweepPoint& l : list) {
    for (const SweepPoint& g : grid) {
      SweepPoint p = l;
      for (const auto& kv : g) {
        for (const auto& e : l) {
          if (e.first == kv.first) {
            throw InputError(m.Where("list") + ": " + kv.first + " is in both grid and list");
          }
        }
        p.push_back(kv);
      }
      std::sort(p.begin(), p.end());
      spec.points.push_back(p);
    }
  }
  for (const SweepPoint& p : spec.points) {
    for (const auto& kv : p) spec.parameters.push_back(kv.first);
  }
  std::sort(spec.parameters.begin(), spec.parameters.end());
  spec.parameters.erase(std::unique(spec.parameters.begin(), spec.parameters.end()),
                        spec.parameters.end());
  if (spec.scenarios.size() * spec.points.size() * spec.seeds.size() > kMaxJobs) {
    throw InputError(path + ": more than " + std::to_string(kMaxJobs) + " jobs");
  }
  Fnv1a h;
  h.AddString("dsloc-sweep-v1");
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    const RunScenario base = LoadRunScenario(spec.scenario_paths[i]);
    for (const SweepPoint& p : spec.points) {
      RunScenario s = base;
      for (const auto& [name, value] : p) {
        OverrideResult r = ApplyOverride(std::move(s), name, value);
        if (!r.error.empty()) {
          throw InputError(m.Where(m.Has("grid") ? "grid" : "list") + "." + name + " = " +
                           FormatValue(value) + " on " + spec.scenarios[i] + ": " + r.error);
        }
        s = std::move(r.scenario);
      }
    }
    h.AddString(spec.scenarios[i]);
    h.AddString(FileText(spec.scenario_paths[i]));
  }
  for (const SweepPoint& p : spec.points) h.AddString(PointJson(p));
  for (const auto s : spec.seeds) h.AddU64(s);
  for (const auto& x : spec.metrics) h.AddString(x);
  spec.hash = h.Digest();
  return spec;
}

std::vector<SweepJob> PlanSweep(const SweepSpec& spec) {
  std::vector<SweepJob> jobs;
  for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
    for (const SweepPoint& p : spec.points) {
      for (const auto seed : spec.seeds) {
        SweepJob j;
        j.id = static_cast<int>(jobs.size());
        j.scenario = static_cast<int>(s);
        j.point = p;
        j.seed = seed;
        jobs.push_back(j);
      }
    }
  }
  return jobs;
}

std::vector<SweepJob> ShardJobs(const std::vector<SweepJob>& jobs, int index, int count) {
  std::vector<SweepJob> out;
  for (const auto& j : jobs) {
    if (j.id % count == index) out.push_back(j);
  }
  return out;
}

}  // namespace dsloc
