// Reads a scenario's `pedestrians` mapping: walkers, groups, spawners, gatherings, force params.
// Source: dsloc scenario schema (scenarios/README.md); sim/crowd_spec.h.
#include "scenarios/crowd_reader.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "scenarios/sim_scenario.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The smallest radius a walker may get (a given one, else the sampled range's low end).
double WalkerRadius(const WalkerSpec& w) { return w.radius.value_or(0.25); }

// Start, route and gather points of a walker read from `m` (key paths of m).
void CheckWalkerPlaces(const YamlMap& m, const std::string& start_key, const WalkerSpec& w,
                       const PlaceCheck* places) {
  if (places == nullptr) return;
  places->Require(m, start_key, w.start, WalkerRadius(w) * 0.5);
  // Waypoints only need to be inside the world: a shipped route leads a walker up to a desk
  // (walkers stop at obstacles), so one inside an obstacle stays allowed.
  for (std::size_t i = 0; i < w.route.size(); ++i) {
    const std::string problem = places->OutsideProblem(w.route[i]);
    if (!problem.empty()) {
      m.Fail("route", problem + "; waypoint " + std::to_string(i) + " (" +
                          FormatFixed(w.route[i].x, 2) + ", " + FormatFixed(w.route[i].y, 2) +
                          ") is not");
    }
  }
}

void CountWalkers(const YamlMap& m, const std::string& key, const CrowdSpec& spec,
                  std::int64_t more) {
  if (static_cast<std::int64_t>(spec.walkers.size()) + more > kMaxWalkers) {
    m.Fail(key, "at most " + std::to_string(kMaxWalkers) +
                    " walkers in a scenario (the cap, over walkers, groups, spawners and "
                    "gatherings)");
  }
}

std::optional<GatherSpec> ReadGather(YamlMap& m) {
  if (!m.Has("gather")) return std::nullopt;
  YamlMap g = m.Map("gather");
  GatherSpec s;
  const std::string target = g.StringOr("target", "robot");
  if (target == "robot") {
    s.target_robot = true;
  } else if (target == "point") {
    s.target_robot = false;
    s.point = g.Point("point");
  } else {
    g.Fail("target", "robot or point");
  }
  s.ring_radius = g.NumberOr("ring_radius", 0.9, Range::Positive());
  s.slot_angle = g.NumberOr("slot_deg", 0.0, Range::Between(-360, 360)) * kDeg;
  s.from = g.NumberOr("from", 0.0, Range::NonNegative());
  s.until = g.NumberOr("until", 1e9, Range::NonNegative());
  if (!(s.until > s.from)) g.Fail("until", "a time > from");
  if (g.Has("leave_to")) s.leave_to = g.Point("leave_to");
  g.Finish();
  return s;
}

// Keys shared by walkers, group members and spawned walkers.
void ReadRouteKeys(YamlMap& m, WalkerSpec& w) {
  if (m.Has("route")) w.route = m.Points("route", 1);
  w.loop = m.BoolOr("loop", true);
  w.despawn_at_end = m.BoolOr("despawn_at_end", false);
  if (w.despawn_at_end && w.loop) m.Fail("despawn_at_end", "loop: false with despawn_at_end");
  if (m.Has("speed")) w.speed = m.Number("speed", Range::Between(0.1, 3.0));
  if (m.Has("radius")) w.radius = m.Number("radius", Range::Between(0.1, 0.6));
  w.gather = ReadGather(m);
}

void ReadWalkers(YamlMap& crowd, CrowdSpec& spec, const PlaceCheck* places) {
  for (YamlMap m : crowd.MapList("walkers")) {
    CountWalkers(crowd, "walkers", spec, 1);
    WalkerSpec w;
    w.start = m.Point("start");
    w.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    w.despawn_time = m.NumberOr("despawn_time", 1e18, Range::NonNegative());
    if (!(w.despawn_time > w.spawn_time)) {
      m.Fail("despawn_time", "a time after spawn_time (" + FormatFixed(w.spawn_time, 2) + " s)");
    }
    ReadRouteKeys(m, w);
    m.Finish();
    CheckWalkerPlaces(m, "start", w, places);
    spec.walkers.push_back(w);
  }
}

// `size` copies of `proto` evenly on a circle of radius `spread` around `start`; a gather slot
// turns with each walker's place on the circle.
void AddRing(const WalkerSpec& proto, std::int64_t size, Vec2 start, double spread,
             CrowdSpec& spec) {
  for (std::int64_t k = 0; k < size; ++k) {
    WalkerSpec w = proto;
    const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(size);
    w.start = start + spread * Vec2{std::cos(a), std::sin(a)};
    if (w.gather) w.gather->slot_angle += a;
    spec.walkers.push_back(w);
  }
}

// A group: `size` walkers placed on a small circle around `start`, sharing one route.
void ReadGroups(YamlMap& crowd, CrowdSpec& spec, const PlaceCheck* places) {
  int group_id = 0;
  for (YamlMap m : crowd.MapList("groups")) {
    const auto size = m.Integer("size", 2, 50);
    const Vec2 start = m.Point("start");
    const double spread = m.NumberOr("spread", 0.7, Range::Positive());
    WalkerSpec proto;
    proto.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    ReadRouteKeys(m, proto);
    m.Finish();
    CountWalkers(m, "size", spec, size);
    proto.group = group_id++;
    const std::size_t first = spec.walkers.size();
    AddRing(proto, size, start, spread, spec);
    for (std::size_t i = first; i < spec.walkers.size(); ++i) {
      CheckWalkerPlaces(m, "start", spec.walkers[i], places);
    }
  }
}

// A spawner: `count` walkers entering at `at`, one every `every` seconds from `first`.
void ReadSpawners(YamlMap& crowd, CrowdSpec& spec, const PlaceCheck* places) {
  for (YamlMap m : crowd.MapList("spawners")) {
    const Vec2 at = m.Point("at");
    const double first = m.NumberOr("first", 0.0, Range::NonNegative());
    const double every = m.Number("every", Range::Positive());
    const auto count = m.Integer("count", 1, 10000);
    WalkerSpec proto;
    proto.loop = false;
    ReadRouteKeys(m, proto);
    m.Finish();
    CountWalkers(m, "count", spec, count);
    proto.start = at;
    CheckWalkerPlaces(m, "at", proto, places);
    for (std::int64_t k = 0; k < count; ++k) {
      WalkerSpec w = proto;
      w.start = at;
      w.spawn_time = first + every * static_cast<double>(k);
      spec.walkers.push_back(w);
    }
  }
}

// A crowd that gathers around a target: `size` walkers from `start` points spread on a ring.
void ReadGatherings(YamlMap& crowd, CrowdSpec& spec, const PlaceCheck* places) {
  for (YamlMap m : crowd.MapList("gatherings")) {
    const auto size = m.Integer("size", 1, 100);
    const Vec2 start = m.Point("start");
    const double spread = m.NumberOr("spread", 1.0, Range::Positive());
    WalkerSpec proto;
    proto.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    ReadRouteKeys(m, proto);
    m.Finish();
    if (!proto.gather) throw InputError(m.Where("gather") + ": a gathering needs a gather block");
    CountWalkers(m, "size", spec, size);
    const std::size_t first = spec.walkers.size();
    AddRing(proto, size, start, spread, spec);
    for (std::size_t i = first; i < spec.walkers.size(); ++i) {
      CheckWalkerPlaces(m, "start", spec.walkers[i], places);
    }
  }
}

}  // namespace

CrowdSpec ReadCrowdChecked(YamlMap m, const PlaceCheck* places) {
  CrowdSpec spec;
  ReadWalkers(m, spec, places);
  ReadGroups(m, spec, places);
  ReadSpawners(m, spec, places);
  ReadGatherings(m, spec, places);
  spec.mean_speed = m.NumberOr("mean_speed", spec.mean_speed, Range::Between(0.1, 3.0));
  spec.speed_sd = m.NumberOr("speed_sd", spec.speed_sd, Range::Between(0.0, 1.0));
  if (m.Has("params")) {
    YamlMap p = m.Map("params");
    SocialForceParams& s = spec.params;
    s.relaxation_time = p.NumberOr("relaxation_time", s.relaxation_time, Range::Positive());
    s.person_strength = p.NumberOr("person_strength", s.person_strength, Range::NonNegative());
    s.person_range = p.NumberOr("person_range", s.person_range, Range::Positive());
    s.anisotropy = p.NumberOr("anisotropy", s.anisotropy, Range::Between(0, 1));
    s.obstacle_strength =
        p.NumberOr("obstacle_strength", s.obstacle_strength, Range::NonNegative());
    s.obstacle_range = p.NumberOr("obstacle_range", s.obstacle_range, Range::Positive());
    s.group_strength = p.NumberOr("group_strength", s.group_strength, Range::NonNegative());
    p.Finish();
  }
  m.Finish();
  return spec;
}

}  // namespace dsloc
