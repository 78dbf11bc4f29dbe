// The closed loop of a scenario: sim -> localizer -> net -> behaviour -> sim.
// Source: Lee & Chung (2006) Fig. 2; dsloc determinism rules.
#include "scenarios/closed_loop.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/input_error.h"
#include "core/io/petri_net_yaml.h"
#include "core/status/status_measures.h"
#include "scenarios/behaviour_controller.h"
#include "scenarios/sensor_faults.h"
#include "sim/simulation.h"
#include "sim/trace.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

// Everything the localizer decided on one scan, and the samples it holds after it.
void HashStep(WordHash& h, const LocalizerStep& step, const SampleSet& samples) {
  h.AddU64(step.marking.size());
  for (const std::string& p : step.marking) h.AddString(p);
  h.AddI64(static_cast<int>(step.update));
  h.AddI64(static_cast<int>(step.behaviour));
  h.AddI64(static_cast<int>(step.source));
  h.AddBool(step.position.has_value());
  if (step.position) HashPose(h, *step.position);
  HashPose(h, step.best);
  const StatusReport& s = step.status;
  for (const double v :
       {s.variance_m2, s.reliability_percent, s.corruption_percent, step.long_percent}) {
    h.AddDouble(v);
  }
  for (const bool b : {s.polygonal, s.global, s.reliable, s.dynamic, step.respread}) h.AddBool(b);
  h.AddBool(step.rival_ratio.has_value());
  if (step.rival_ratio) h.AddDouble(*step.rival_ratio);
  h.AddI64(step.samples);
  h.AddU64(samples.size());
  for (const Sample& x : samples) {
    HashPose(h, x.pose);
    h.AddDouble(x.weight);
  }
}

// 1 per beam whose range error against `ref` exceeds `fraction` of the reference, as the
// corruption ratio counts it (no return compared as range_max; invalid readings are not flagged).
std::vector<std::uint8_t> CorruptedBeams(const LaserScan& scan, const std::vector<double>& ref,
                                         double fraction) {
  std::vector<std::uint8_t> out(scan.ranges.size(), 0);
  const std::size_t n = std::min(scan.ranges.size(), ref.size());
  for (std::size_t j = 0; j < n; ++j) {
    const auto e = RelativeRangeError(scan, ref, j);
    out[j] = e && *e > fraction ? 1 : 0;
  }
  return out;
}

}  // namespace

std::string LoopRecordJson(const LoopRecord& r) {
  const LocalizerStep& s = r.step;
  Json line;
  line["tick"] = r.tick;
  line["t"] = JsonFixed(r.time, 2);
  line["marking"] = s.marking;
  line["variance_m2"] = JsonFixed(s.status.variance_m2, 3);
  line["reliability_percent"] = JsonFixed(s.status.reliability_percent, 2);
  line["corruption_percent"] = JsonFixed(s.status.corruption_percent, 2);
  line["long_percent"] = JsonFixed(s.long_percent, 2);
  line["rival_ratio"] =
      s.rival_ratio && std::isfinite(*s.rival_ratio) ? JsonFixed(*s.rival_ratio, 3) : Json(nullptr);
  line["polygonal"] = s.status.polygonal;
  line["update"] = ToString(s.update);
  line["behaviour"] = ToString(s.behaviour);
  line["source"] = ToString(s.source);
  line["samples"] = s.samples;
  line["best"] = JsonPose(s.best, 4);
  line["position"] = s.position ? JsonPose(*s.position, 4) : Json(nullptr);
  line["true"] = JsonPose(r.truth, 4);
  line["odom"] = JsonPose(r.odometry, 4);
  line["error_m"] =
      r.update.position_error ? JsonFixed(*r.update.position_error, 4) : Json(nullptr);
  line["pedestrians"] = r.pedestrians;
  line["pedestrian_hits"] = r.pedestrian_hits;
  if (s.respread) line["respread"] = true;
  if (s.re_registered) line["re_registered"] = true;
  return JsonText(line);
}

RunResult RunClosedLoop(const RunScenario& scenario, const RunOptions& options) {
  SimConfig config = scenario.sim.config;
  if (options.seed) config.seed = *options.seed;
  Simulation sim(config);
  const OccupancyGrid map = sim.world().Rasterize(scenario.map_resolution, 0.5);
  std::optional<FeatureMap> features;
  if (scenario.feature_map) features = ExtractFeatureMap(map);
  LocalizerParams params = scenario.localizer;
  if (options.status_switching) params.status_switching = *options.status_switching;
  LoadedPetriNet net = LoadLocalizationNet();
  DiscreteStatusLocalizer localizer(
      map, features, std::move(net.net), std::move(net.initial), params, config.seed,
      scenario.initial_pose_known ? std::optional<Pose2>(config.start) : std::nullopt);
  BehaviourController behaviour(map, config.robot, scenario.behaviour, config.seed);
  for (std::size_t i = 0; i < scenario.behaviour.goals.size(); ++i) {
    const Vec2 g = scenario.behaviour.goals[i];
    if (!behaviour.Reachable(g)) {
      throw InputError(scenario.sim.file + ": behaviour.goals[" + std::to_string(i) + "]: (" +
                       FormatFixed(g.x, 2) + ", " + FormatFixed(g.y, 2) +
                       ") is outside the map, inside an obstacle or closer to one than the "
                       "robot's radius");
    }
  }
  for (const KidnapEvent& k : scenario.kidnaps) {
    if (!behaviour.Reachable({k.to.x, k.to.y})) {
      throw InputError(k.where + ": (" + FormatFixed(k.to.x, 2) + ", " + FormatFixed(k.to.y, 2) +
                       ") is outside the map, inside an obstacle or closer to one than the "
                       "robot's radius");
    }
  }
  const Pose2 laser = config.robot.lasers.front().pose;

  RunResult result;
  TraceHash hash;
  Twist command;
  SensorFaults faults(scenario.faults, sim.physics_hz(), config.seed);
  const auto total =
      static_cast<std::int64_t>(std::llround(scenario.sim.duration * sim.physics_hz()));
  hash.AddRun(config.seed, sim.physics_hz(), total);
  while (sim.tick() < total) {
    for (const KidnapEvent& k : scenario.kidnaps) {
      if (sim.tick() == std::llround(k.at * sim.physics_hz())) sim.robot().Teleport(k.to);
    }
    sim.Command(scenario.scripted_motion ? scenario.sim.motion.At(sim.time()) : command);
    const std::vector<ScanEvent> events = sim.Step();
    hash.AddTick(sim);
    std::vector<ScanEvent> delivered;  // what reaches the localizer: the first laser's scans
    for (const ScanEvent& e : events) {
      hash.AddScan(e);
      if (e.laser == 0) delivered.push_back(e);
    }
    if (!faults.empty()) {
      const Pose2 odometry = faults.Odometry(sim.tick(), sim.robot().OdometryPose());
      delivered = faults.Deliver(sim.tick(), delivered, sim.robot().TruePose(), odometry);
    }
    for (const ScanEvent& e : delivered) {
      hash.AddScan(e);  // as delivered: faults change the ranges, the odometry and the timing
      LoopRecord r;
      r.tick = e.tick;
      r.time = sim.time();
      r.step = localizer.Update(e.odometry_pose, e.scan.scan);
      r.truth = e.true_pose;
      r.odometry = e.odometry_pose;
      r.pedestrians = sim.crowd().ActiveCount();
      r.pedestrian_hits = e.scan.stats.pedestrian_hits;
      UpdateRecord& u = r.update;
      u.time = r.time;
      u.marking = r.step.marking;
      u.variance_m2 = r.step.status.variance_m2;
      u.reliability_percent = r.step.status.reliability_percent;
      u.corruption_percent = r.step.status.corruption_percent;
      if (r.step.position) {
        u.position_error = Distance(*r.step.position, r.truth);
        u.position_angle_error = AngleDistance(r.step.position->theta, r.truth.theta);
        result.max_error = std::max(result.max_error, *u.position_error);
      }
      if (!result.first_p16 && r.step.source == PositionSource::kLocalizer) {
        result.first_p16 = r.time;
      }
      HashStep(hash.words(), r.step, localizer.samples());
      if (!scenario.scripted_motion) {
        command = behaviour.Command(r.step, e.scan.scan, laser, r.time);
        hash.words().AddDouble(command.vx);
        hash.words().AddDouble(command.vy);
        hash.words().AddDouble(command.w);
      }
      if (options.record_samples) {
        r.samples = localizer.samples();
        // Against the published position, as the corruption ratio is measured against the
        // dead-reckoning pose; none while the position is unknown (P17: the ratio is undefined).
        r.corrupted.assign(e.scan.scan.ranges.size(), 0);
        if (r.step.position) {
          r.corrupted =
              CorruptedBeams(e.scan.scan, localizer.ReferenceRanges(*r.step.position, e.scan.scan),
                             params.thresholds.range_error_fraction);
        }
        r.path = behaviour.path();
        r.goal = behaviour.goal();
      }
      if (options.on_update) options.on_update(r);
      if (options.on_observe) options.on_observe(r, LoopView{sim, map, localizer, e});
      r.samples = SampleSet();
      result.records.push_back(std::move(r));
    }
    if (options.on_step) options.on_step(sim, events);
  }
  result.sim_seconds = sim.time();
  result.trace_hash = hash.Digest();
  std::vector<UpdateRecord> updates;
  updates.reserve(result.records.size());
  for (const LoopRecord& r : result.records) updates.push_back(r.update);
  result.checks = CheckExpectations(scenario.expect, updates);
  result.goals_reached = behaviour.goals_reached();
  if (scenario.expect.goals_reached_at_least) {
    const int want = *scenario.expect.goals_reached_at_least;
    result.checks.push_back({"goals reached >= " + std::to_string(want),
                             result.goals_reached >= want,
                             std::to_string(result.goals_reached) + " reached"});
  }
  std::vector<double> kidnap_times;
  for (const KidnapEvent& k : scenario.kidnaps) kidnap_times.push_back(k.at);
  const PublishedErrorBounds bounds =
      scenario.expect.published_error.value_or(PublishedErrorBounds{});
  result.published = MeasurePublishedError(updates, bounds, kidnap_times);
  if (scenario.expect.published_error) {
    result.checks.push_back(CheckPublishedError(result.published, bounds));
  }
  return result;
}

}  // namespace dsloc
