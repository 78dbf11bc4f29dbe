// Loads a closed-loop scenario, validating every key.
// Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/run_scenario.h"

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <optional>

#include "core/io/petri_net_yaml.h"
#include "core/localizer/localizer_keys.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// One key of the table from `m` (the map the key sits in, `field` its name there) into `p`; an
// absent key keeps p's value.
void ReadKey(YamlMap& m, const std::string& field, const LocalizerKey& k, LocalizerParams& p) {
  if (!m.Has(field)) return;
  switch (k.type) {
    case KeyType::kNumber:
      k.set(p, m.Number(field, Range{k.range.lo, k.range.hi, k.range.lo_open}));
      break;
    case KeyType::kInteger:
      k.set(p, static_cast<double>(m.Integer(field, static_cast<std::int64_t>(k.range.lo),
                                             static_cast<std::int64_t>(k.range.hi))));
      break;
    case KeyType::kBool:
      k.set(p, m.BoolOr(field, false) ? 1.0 : 0.0);
      break;
    case KeyType::kChoice: {
      const std::vector<std::string> allowed(k.choices.begin(), k.choices.end());
      const std::string v = m.Choice(field, allowed, allowed.front());
      k.set(p, static_cast<double>(std::find(allowed.begin(), allowed.end(), v) - allowed.begin()));
      break;
    }
  }
}

// Every key of the table (core/localizer/localizer_keys.h), "a.b" read from the mapping `a`.
void ReadLocalizerKeys(YamlMap& m, LocalizerParams& p) {
  std::optional<YamlMap> group;  // the mapping of the dotted keys being read
  std::string group_name;
  for (const LocalizerKey& k : LocalizerKeys()) {
    const std::string name(k.name);
    const std::size_t dot = name.find('.');
    const std::string prefix = dot == std::string::npos ? "" : name.substr(0, dot);
    if (prefix != group_name) {
      if (group) group->Finish();
      group.reset();
      group_name = prefix;
      if (!prefix.empty() && m.Has(prefix)) group.emplace(m.Map(prefix));
    }
    if (prefix.empty()) {
      ReadKey(m, name, k, p);
    } else if (group) {
      ReadKey(*group, name.substr(dot + 1), k, p);
    }
    if (k.name == "spread_candidates") {
      const std::string bad = CheckSpreadBound(p);
      if (!bad.empty()) m.Fail("spread_candidates", bad);
    }
  }
  if (group) group->Finish();
}

// The motion model's noise: alpha1..4 for a differential drive, alpha1..5 for an omni drive (a
// list whose length depends on the robot, so not a key of the table).
void ReadMotionNoise(YamlMap& m, LocalizerParams& p, DriveType drive) {
  if (drive == DriveType::kDifferential) {
    DiffDriveNoise n = std::get<DiffDriveNoise>(p.motion);
    if (m.Has("motion_noise")) {
      const auto a = m.Numbers("motion_noise", 4, Range::Between(0, 10));
      n = {a[0], a[1], a[2], a[3]};
    }
    p.motion = n;
  } else {
    OmniNoise n{0.05, 0.05, 0.05, 0.05, 0.05};
    if (m.Has("motion_noise")) {
      const auto a = m.Numbers("motion_noise", 5, Range::Between(0, 10));
      n = {a[0], a[1], a[2], a[3], a[4]};
    }
    p.motion = n;
  }
}

// The scenario's keys of the block (how the localizer's inputs are made), the motion noise, then
// every key of the table.
void ReadLocalization(YamlMap m, RunScenario& s, DriveType drive) {
  s.initial_pose_known = m.Choice("initial_pose", {"known", "unknown"}, "unknown") == "known";
  s.map_resolution = m.NumberOr("map_resolution", 0.05, Range::Between(0.01, 1.0));
  s.feature_map = m.BoolOr("feature_map", false);
  ReadMotionNoise(m, s.localizer, drive);
  ReadLocalizerKeys(m, s.localizer);
  m.Finish();
}

void ReadBehaviour(YamlMap m, BehaviourSpec& b) {
  if (m.Has("goals")) b.goals = m.Points("goals", 1);
  b.loop_goals = m.BoolOr("loop_goals", true);
  b.speed = m.NumberOr("speed", b.speed, Range::Between(0.05, 3.0));
  b.explore_speed = m.NumberOr("explore_speed", b.explore_speed, Range::Between(0.05, 3.0));
  m.Finish();
}

}  // namespace

void RequireExpectations(const RunScenario& s) {
  if (!s.no_expectations.empty()) throw InputError(s.no_expectations);
}

LocalizerParams LoadLocalizerParams(const std::string& path, const LocalizerParams& defaults,
                                    DriveType drive) {
  RunScenario s;
  s.localizer = defaults;
  ReadLocalization(YamlMap::LoadFile(path), s, drive);
  return s.localizer;
}

ReplayLocalization LoadReplayLocalization(const std::string& path, const LocalizerParams& defaults,
                                          DriveType drive) {
  YamlMap m = YamlMap::LoadFile(path);
  if (m.Has("map_resolution")) {
    throw InputError(m.Where("map_resolution") +
                     ": not used by replay (its map comes from --map); replay supports "
                     "initial_pose (known: around the log's first reference pose, or unknown), "
                     "feature_map, motion_noise and the localizer keys (dsloc keys)");
  }
  RunScenario s;
  s.localizer = defaults;
  ReadLocalization(std::move(m), s, drive);
  return {s.localizer, s.initial_pose_known, s.feature_map};
}

RunScenario LoadRunScenario(const std::string& path) { return LoadRunScenario(path, {}); }

RunScenario LoadRunScenario(const std::string& path, const ScenarioPatch& patch) {
  YamlMap m = LoadPatchedYaml(path, patch.scenario);
  RunScenario s;
  s.name = std::filesystem::path(path).stem().string();
  s.scripted_motion = m.Has("motion");
  s.sim = ReadSimSection(m, patch.robot);
  const RobotDescription& robot = s.sim.config.robot;
  if (robot.lasers.empty()) throw InputError(s.sim.robot_file + ": the robot needs a laser");
  s.localizer.laser_in_base = robot.lasers.front().pose;
  if (m.Has("localization")) {
    ReadLocalization(m.Map("localization"), s, robot.drive);
  } else {
    ReadLocalization(YamlMap(YAML::Load("{}"), path, "localization"), s, robot.drive);
  }
  if (m.Has("behaviour")) ReadBehaviour(m.Map("behaviour"), s.behaviour);
  for (YamlMap e : m.MapList("events")) {
    KidnapEvent k;
    k.at = e.Number("at", Range::NonNegative());
    if (!(k.at < s.sim.duration)) {
      e.Fail("at", "a time before the end of the run (duration " + FormatFixed(s.sim.duration, 2) +
                       " s)");
    }
    if (!s.kidnaps.empty() && !(k.at > s.kidnaps.back().at)) {
      e.Fail("at",
             "a time after the previous event's (" + FormatFixed(s.kidnaps.back().at, 2) + " s)");
    }
    const auto to = e.Numbers("kidnap", 3, Range::Coordinate());
    k.to = {to[0], to[1], NormalizeAngle(to[2] * kDeg)};
    k.where = e.Where("kidnap");
    e.Finish();
    s.kidnaps.push_back(k);
  }
  s.faults = ReadFaults(m, s.sim.duration, s.sim.config.physics_hz);
  if (m.Has("expect")) {
    const LoadedPetriNet net = LoadLocalizationNet();
    std::vector<std::string> places;
    for (int i = 0; i < static_cast<int>(net.net.places().size()); ++i) {
      places.push_back(net.net.places()[static_cast<std::size_t>(i)].id);
    }
    std::vector<std::vector<std::string>> categories;
    for (const auto& c : net.net.categories()) {
      std::vector<std::string> ids;
      for (int p : c.places) ids.push_back(net.net.places()[static_cast<std::size_t>(p)].id);
      categories.push_back(ids);
    }
    s.expect = ReadExpectations(m.Map("expect"), places, categories, s.sim.duration);
    const Expectations& x = s.expect;
    const bool none = x.markings.empty() && x.never.empty() && x.throughout.empty() &&
                      !x.final_error_below && !x.final_angle_below_deg && !x.max_error_below &&
                      !x.converge_before && !x.goals_reached_at_least && x.measures.empty() &&
                      !x.beats_always_update && !x.published_error &&
                      !m.Map("expect").Has("not_worse_than_always_update");
    if (none) s.no_expectations = m.Where("expect") + ": expected at least one check, got none";
  } else {
    s.expect.published_error = PublishedErrorBounds{};  // on by default, as under `expect:`
  }
  m.Finish();
  return s;
}

}  // namespace dsloc
