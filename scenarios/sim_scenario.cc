// Loads the simulation part of a scenario, validating every key.
// Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/sim_scenario.h"

#include <cmath>
#include <numbers>

#include "core/io/map_server.h"
#include "robots/robot_yaml.h"
#include "sim/world_yaml.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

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

void ReadWalkers(YamlMap& crowd, CrowdSpec& spec) {
  for (YamlMap m : crowd.MapList("walkers")) {
    WalkerSpec w;
    w.start = m.Point("start");
    w.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    w.despawn_time = m.NumberOr("despawn_time", 1e18, Range::NonNegative());
    ReadRouteKeys(m, w);
    m.Finish();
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
void ReadGroups(YamlMap& crowd, CrowdSpec& spec) {
  int group_id = 0;
  for (YamlMap m : crowd.MapList("groups")) {
    const auto size = m.Integer("size", 2, 50);
    const Vec2 start = m.Point("start");
    const double spread = m.NumberOr("spread", 0.7, Range::Positive());
    WalkerSpec proto;
    proto.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    ReadRouteKeys(m, proto);
    m.Finish();
    proto.group = group_id++;
    AddRing(proto, size, start, spread, spec);
  }
}

// A spawner: `count` walkers entering at `at`, one every `every` seconds from `first`.
void ReadSpawners(YamlMap& crowd, CrowdSpec& spec) {
  for (YamlMap m : crowd.MapList("spawners")) {
    const Vec2 at = m.Point("at");
    const double first = m.NumberOr("first", 0.0, Range::NonNegative());
    const double every = m.Number("every", Range::Positive());
    const auto count = m.Integer("count", 1, 10000);
    WalkerSpec proto;
    proto.loop = false;
    ReadRouteKeys(m, proto);
    m.Finish();
    for (std::int64_t k = 0; k < count; ++k) {
      WalkerSpec w = proto;
      w.start = at;
      w.spawn_time = first + every * static_cast<double>(k);
      spec.walkers.push_back(w);
    }
  }
}

// A crowd that gathers around a target: `size` walkers from `start` points spread on a ring.
void ReadGatherings(YamlMap& crowd, CrowdSpec& spec) {
  for (YamlMap m : crowd.MapList("gatherings")) {
    const auto size = m.Integer("size", 1, 100);
    const Vec2 start = m.Point("start");
    const double spread = m.NumberOr("spread", 1.0, Range::Positive());
    WalkerSpec proto;
    proto.spawn_time = m.NumberOr("spawn_time", 0.0, Range::NonNegative());
    ReadRouteKeys(m, proto);
    m.Finish();
    if (!proto.gather) throw InputError(m.Where("gather") + ": a gathering needs a gather block");
    AddRing(proto, size, start, spread, spec);
  }
}

}  // namespace

CrowdSpec ReadCrowd(YamlMap m) {
  CrowdSpec spec;
  ReadWalkers(m, spec);
  ReadGroups(m, spec);
  ReadSpawners(m, spec);
  ReadGatherings(m, spec);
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

SimScenario ReadSimSection(YamlMap& m, const YamlPatch& robot_patch) {
  SimScenario s;
  s.file = m.file();
  s.world_file = ResolveBeside(m.file(), m.String("world"));
  s.robot_file = ResolveBeside(m.file(), m.String("robot"));
  s.config.world = LoadWorld(s.world_file);
  YamlMap robot = LoadPatchedYaml(s.robot_file, robot_patch);
  s.config.robot = ReadRobot(robot);
  if (!s.config.world.bitmap_yaml.empty()) {
    s.config.bitmap = LoadMapServerMap(s.config.world.bitmap_yaml);
  }
  const auto start = m.Numbers("start", 3);
  s.config.start = {start[0], start[1], NormalizeAngle(start[2] * kDeg)};
  s.config.seed = m.Seed("seed", 1);
  s.config.physics_hz = static_cast<int>(m.IntegerOr("physics_hz", 100, 10, 1000));
  s.duration = m.NumberOr("duration", 10.0, Range::Positive());
  for (const auto& l : s.config.robot.lasers) {
    const double period = s.config.physics_hz / l.rate_hz;
    if (std::abs(period - std::round(period)) > 1e-9) {
      m.Fail("physics_hz", "a rate that every laser rate divides (laser " + l.name + ")");
    }
  }
  if (m.Has("motion")) {
    YamlMap mo = m.Map("motion");
    s.motion.loop = mo.BoolOr("loop", false);
    for (YamlMap seg : mo.MapList("segments")) {
      MotionSegment ms;
      ms.duration = seg.Number("duration", Range::Positive());
      ms.twist.vx = seg.NumberOr("vx", 0.0, Range::Between(-5, 5));
      ms.twist.vy = seg.NumberOr("vy", 0.0, Range::Between(-5, 5));
      ms.twist.w = seg.NumberOr("w_deg", 0.0, Range::Between(-720, 720)) * kDeg;
      seg.Finish();
      s.motion.segments.push_back(ms);
    }
    mo.Finish();
  }
  if (m.Has("pedestrians")) s.config.crowd = ReadCrowd(m.Map("pedestrians"));
  return s;
}

SimScenario LoadSimScenario(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  SimScenario s = ReadSimSection(m);
  m.Finish();
  return s;
}

}  // namespace dsloc
