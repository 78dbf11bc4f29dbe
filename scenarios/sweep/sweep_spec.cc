// Loads, validates and expands a sweep spec into its job list.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); dsloc input rules (file:line:col).
#include "scenarios/sweep/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/common/random.h"
#include "core/io/yaml_map.h"
#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_overrides.h"
#include "scenarios/sweep/sweep_points.h"

namespace dsloc {
namespace {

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

Json PointToJson(const SweepPoint& p) {
  Json out = Json::object();
  for (const auto& [name, v] : p) {
    if (v == std::trunc(v) && std::abs(v) < 9.0e15) {
      out[name] = static_cast<std::int64_t>(v);
    } else {
      out[name] = std::strtod(FormatValue(v).c_str(), nullptr);
    }
  }
  return out;
}

std::string PointJson(const SweepPoint& p) { return JsonText(PointToJson(p)); }

SweepSpec LoadSweepSpec(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  const YAML::Node root = YAML::LoadFile(path);  // the same text; raw nodes for grid and list
  SweepSpec spec;
  spec.file = path;
  spec.scenarios = m.Strings("scenarios", 1);
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    if (std::find(spec.scenarios.begin(), spec.scenarios.begin() + static_cast<long>(i),
                  spec.scenarios[i]) != spec.scenarios.begin() + static_cast<long>(i)) {
      throw InputError(m.Where("scenarios") + "[" + std::to_string(i) + "]: " + spec.scenarios[i] +
                       " is listed twice (its jobs would repeat)");
    }
    spec.scenario_paths.push_back(ResolveBeside(path, spec.scenarios[i]));
  }
  std::vector<SweepPoint> grid = {{}}, list = {{}};
  if (m.Has("grid")) {
    m.Map("grid");
    if (root["grid"].size() == 0) {
      m.Fail("grid",
             "at least one parameter axis (leave grid out to run the scenarios as they are)");
    }
    grid = ReadSweepGrid(path, root["grid"]);
  }
  if (m.Has("list")) {
    m.MapList("list");
    list = ReadSweepList(path, root["list"]);
  }
  if (!m.Has("seeds")) m.Fail("seeds", "{from, count} or a non-empty list of seeds");
  spec.seeds = ReadSweepSeeds(m, root["seeds"], path);
  spec.metrics = SweepMetricNames();
  if (m.Has("metrics")) {
    spec.metrics = m.Strings("metrics", 1);
    for (const auto& name : spec.metrics) {
      const auto& all = SweepMetricNames();
      if (std::find(all.begin(), all.end(), name) == all.end()) {
        std::string known;
        for (const auto& k : all) known += (known.empty() ? "" : ", ") + k;
        throw InputError(m.Where("metrics") + ": unknown metric '" + name + "' (known: " + known +
                         ")");
      }
    }
  }
  m.Finish();
  if (grid.size() * list.size() > kMaxSweepPoints) {
    throw InputError(m.Where("list") + ": grid x list gives " +
                     std::to_string(grid.size() * list.size()) + " points, more than the cap of " +
                     std::to_string(kMaxSweepPoints));
  }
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
  {
    std::vector<std::size_t> order(spec.points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&spec](std::size_t a, std::size_t b) {
      return spec.points[a] < spec.points[b] || (spec.points[a] == spec.points[b] && a < b);
    });
    for (std::size_t i = 1; i < order.size(); ++i) {
      if (spec.points[order[i]] == spec.points[order[i - 1]]) {
        throw InputError(m.Where("list") + ": the point " + FormatPoint(spec.points[order[i]]) +
                         " comes twice (points " + std::to_string(order[i - 1]) + " and " +
                         std::to_string(order[i]) + "; its jobs would repeat)");
      }
    }
  }
  const double jobs = static_cast<double>(spec.scenarios.size()) *
                      static_cast<double>(spec.points.size()) *
                      static_cast<double>(spec.seeds.size());
  if (jobs > static_cast<double>(kMaxSweepJobs)) {
    throw InputError(path + ": " + FormatValue(jobs) + " jobs (scenarios x points x seeds), " +
                     "more than the cap of " + std::to_string(kMaxSweepJobs) +
                     "; split the spec into several");
  }
  Fnv1a h;
  h.AddString("dsloc-sweep-v1");
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    const RunScenario base = LoadRunScenario(spec.scenario_paths[i]);
    if (!YAML::LoadFile(spec.scenario_paths[i])["expect"]) {
      throw InputError(m.Where("scenarios") + ": " + spec.scenarios[i] +
                       " has no expect: block (a simulation-only scenario?): a job's success is "
                       "every expectation holding");
    }
    std::map<std::string, OverrideResult> loaded;  // by the point's file parameters
    for (const SweepPoint& p : spec.points) {
      const SweepPoint rest = LoadedPart(p);
      SweepPoint files;
      for (const auto& kv : p) {
        if (std::find(rest.begin(), rest.end(), kv) == rest.end()) files.push_back(kv);
      }
      auto it = loaded.find(PointJson(files));
      if (it == loaded.end()) it = loaded.emplace(PointJson(files), ApplyPoint(base, files)).first;
      std::string error = it->second.error;
      if (error.empty()) error = CheckLoadedPart(it->second.scenario, rest);
      if (!error.empty()) {
        throw InputError(m.Where(m.Has("grid") ? "grid" : "list") + ": " + FormatPoint(p) + " on " +
                         spec.scenarios[i] + ": " + error);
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
        j.point = static_cast<int>(&p - spec.points.data());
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
