// A parameter sweep: base scenarios, a grid and/or list of parameter overrides, seeds, metrics,
// and the deterministic job list they expand to. Source: dsloc sweep schema
// (scenarios/sweeps/README.md).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/trace_format.h"

namespace dsloc {

// One parameter setting: (override name, value) pairs sorted by name.
using SweepPoint = std::vector<std::pair<std::string, double>>;

struct SweepSpec {
  std::string file;
  std::vector<std::string> scenarios;       // as written in the spec (names in the store)
  std::vector<std::string> scenario_paths;  // resolved beside the spec
  std::vector<SweepPoint> points;           // grid x list, in spec order
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> metrics;     // kept in the store, a subset of SweepMetricNames()
  std::vector<std::string> parameters;  // every overridden name, sorted
  std::uint64_t hash = 0;               // of the scenarios' text, points, seeds and metrics
};

struct SweepJob {
  int id = 0;        // 0..n-1: scenario-major, then point, then seed
  int scenario = 0;  // index into SweepSpec::scenarios
  int point = 0;     // index into SweepSpec::points
  std::uint64_t seed = 0;
};

// Caps on what a spec may expand to (checked before anything of that size is allocated).
inline constexpr std::size_t kMaxSweepJobs = 1'000'000;
inline constexpr std::size_t kMaxSweepPoints = 100'000;

// Reads and validates a sweep spec (unknown keys, bad values, overrides the scenario cannot take:
// InputError with file:line:col and key). Loads every scenario once to check it.
SweepSpec LoadSweepSpec(const std::string& path);
std::vector<SweepJob> PlanSweep(const SweepSpec& spec);
// Jobs of shard i of k (id % k == i), in id order.
std::vector<SweepJob> ShardJobs(const std::vector<SweepJob>& jobs, int index, int count);
// "name=value name=value" with values printed as %.15g.
std::string FormatPoint(const SweepPoint& p);
// {"name":value,...} in the point's (name) order: integral values as integers, others as the
// double nearest their %.15g text (so 30 stays 30 and 0.1 stays 0.1). PointJson's text is the
// point's identity in the spec hash and the results store.
Json PointToJson(const SweepPoint& p);
std::string PointJson(const SweepPoint& p);
std::string FormatValue(double v);

}  // namespace dsloc
