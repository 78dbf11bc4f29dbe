// Loads a closed-loop scenario, validating every key.
// Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/run_scenario.h"

#include <filesystem>
#include <numbers>

#include "core/io/petri_net_yaml.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void ReadLocalization(YamlMap m, RunScenario& s, DriveType drive) {
  LocalizerParams& p = s.localizer;
  s.initial_pose_known = m.Choice("initial_pose", {"known", "unknown"}, "unknown") == "known";
  s.map_resolution = m.NumberOr("map_resolution", 0.05, Range::Between(0.01, 1.0));
  s.feature_map = m.BoolOr("feature_map", false);
  if (m.Has("samples")) {
    YamlMap n = m.Map("samples");
    p.counts.global_samples = static_cast<int>(n.IntegerOr("global", 1000, 10, 100000));
    p.counts.local_samples = static_cast<int>(n.IntegerOr("local", 300, 10, 100000));
    n.Finish();
  }
  if (m.Has("thresholds")) {
    YamlMap t = m.Map("thresholds");
    StatusThresholds& th = p.thresholds;
    th.variance_m2 = t.NumberOr("variance_m2", th.variance_m2, Range::Positive());
    th.reliability_percent =
        t.NumberOr("reliability_percent", th.reliability_percent, Range::Between(0, 100));
    th.corruption_percent =
        t.NumberOr("corruption_percent", th.corruption_percent, Range::Between(0, 100));
    th.range_error_fraction =
        t.NumberOr("range_error_fraction", th.range_error_fraction, Range{0.0, 1.0, true});
    t.Finish();
  }
  p.counts.variance_m2 = p.thresholds.variance_m2;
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
  p.update_beams = static_cast<int>(m.IntegerOr("update_beams", p.update_beams, 0, 10000));
  p.ray_caster =
      m.Choice("ray_caster", {"exact", "marching", "strip_table", "range_image"}, p.ray_caster);
  p.status_switching = m.BoolOr("status_switching", true);
  p.lost_after_updates =
      static_cast<int>(m.IntegerOr("lost_after_updates", p.lost_after_updates, 0, 100000));
  p.lost_after_skipped_scans = static_cast<int>(
      m.IntegerOr("lost_after_skipped_scans", p.lost_after_skipped_scans, 0, 100000));
  p.roughening_xy = m.NumberOr("roughening_xy", p.roughening_xy, Range::NonNegative());
  p.roughening_theta =
      m.NumberOr("roughening_deg", p.roughening_theta / kDeg, Range::NonNegative()) * kDeg;
  p.unreliable_roughening =
      m.NumberOr("unreliable_roughening", p.unreliable_roughening, Range::Between(0.0, 100.0));
  p.spread_candidates =
      static_cast<int>(m.IntegerOr("spread_candidates", p.spread_candidates, 1, 1000));
  // A spread scores spread_candidates x global samples poses at once: bound the memory it takes.
  constexpr long kMaxSpreadPoses = 2'000'000;
  if (static_cast<long>(p.spread_candidates) * p.counts.global_samples > kMaxSpreadPoses) {
    m.Fail("spread_candidates", "at most " + std::to_string(kMaxSpreadPoses) +
                                    " poses per spread with samples.global = " +
                                    std::to_string(p.counts.global_samples));
  }
  p.augmented_alpha_slow =
      m.NumberOr("augmented_alpha_slow", p.augmented_alpha_slow, Range::Between(0.0, 1.0));
  p.augmented_alpha_fast =
      m.NumberOr("augmented_alpha_fast", p.augmented_alpha_fast, Range::Between(0.0, 1.0));
  p.update_min_translation =
      m.NumberOr("update_min_translation", p.update_min_translation, Range::NonNegative());
  p.update_min_rotation =
      m.NumberOr("update_min_rotation_deg", p.update_min_rotation / kDeg, Range::NonNegative()) *
      kDeg;
  p.update_every_scans =
      static_cast<int>(m.IntegerOr("update_every_scans", p.update_every_scans, 1, 100000));
  p.resample_ess_fraction =
      m.NumberOr("resample_ess_fraction", p.resample_ess_fraction, Range::Between(0.0, 1.0));
  p.inconsistent_long_percent =
      m.NumberOr("inconsistent_long_percent", p.inconsistent_long_percent, Range::Between(0, 100));
  p.lost_long_percent =
      m.NumberOr("lost_long_percent", p.lost_long_percent, Range::Between(0, 100));
  if (m.Has("risf_floor"))
    p.similarity.risf.floor = m.Number("risf_floor", Range::Positive());
  else
    m.NumberOr("risf_floor", 0.0);
  p.initial_sd_xy = m.NumberOr("initial_sd_xy", p.initial_sd_xy, Range::Positive());
  p.initial_sd_theta =
      m.NumberOr("initial_sd_deg", p.initial_sd_theta / kDeg, Range::Positive()) * kDeg;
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

LocalizerParams LoadLocalizerParams(const std::string& path, const LocalizerParams& defaults,
                                    DriveType drive) {
  RunScenario s;
  s.localizer = defaults;
  ReadLocalization(YamlMap::LoadFile(path), s, drive);
  return s.localizer;
}

RunScenario LoadRunScenario(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  RunScenario s;
  s.name = std::filesystem::path(path).stem().string();
  s.scripted_motion = m.Has("motion");
  s.sim = ReadSimSection(m);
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
      e.Fail("at",
             "a time before the end of the run (duration " + FormatFixed(s.sim.duration, 2) + " s)");
    }
    if (!s.kidnaps.empty() && !(k.at > s.kidnaps.back().at)) {
      e.Fail("at",
             "a time after the previous event's (" + FormatFixed(s.kidnaps.back().at, 2) + " s)");
    }
    const auto to = e.Numbers("kidnap", 3);
    k.to = {to[0], to[1], NormalizeAngle(to[2] * kDeg)};
    k.where = e.Where("kidnap");
    e.Finish();
    s.kidnaps.push_back(k);
  }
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
    s.expect = ReadExpectations(m.Map("expect"), places, categories);
  }
  m.Finish();
  return s;
}

}  // namespace dsloc
