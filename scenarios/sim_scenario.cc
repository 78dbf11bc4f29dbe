// Loads the simulation part of a scenario, validating every key.
// Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/sim_scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/io/map_server.h"
#include "robots/robot_yaml.h"
#include "sim/physics_world.h"
#include "sim/trace_format.h"
#include "sim/world_yaml.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Where walkers and the robot may be: inside the static geometry's bounds and clear of it.
class PlaceCheck {
 public:
  // The bounds: the static geometry's, grown by a bitmap's extent (a free bitmap has none).
  explicit PlaceCheck(const SimConfig& c)
      : world_(c.world, c.bitmap), bounds_(world_.StaticBounds()) {
    if (c.bitmap) {
      const OccupancyGrid& g = *c.bitmap;
      const Vec2 lo{g.origin().x, g.origin().y};
      const Vec2 hi = lo + Vec2{g.width() * g.resolution(), g.height() * g.resolution()};
      bounds_.min = {std::min(bounds_.min.x, lo.x), std::min(bounds_.min.y, lo.y)};
      bounds_.max = {std::max(bounds_.max.x, hi.x), std::max(bounds_.max.y, hi.y)};
    }
  }
  // Empty when a disc of `radius` at p lies inside the bounds and overlaps no static geometry
  // (radius 0: the point itself is not inside an obstacle); else what was expected.
  std::string OutsideProblem(Vec2 p) const {
    if (p.x < bounds_.min.x || p.y < bounds_.min.y || p.x > bounds_.max.x || p.y > bounds_.max.y) {
      return "a point inside the world (x in [" + FormatFixed(bounds_.min.x, 2) + ", " +
             FormatFixed(bounds_.max.x, 2) + "], y in [" + FormatFixed(bounds_.min.y, 2) + ", " +
             FormatFixed(bounds_.max.y, 2) + "])";
    }
    return "";
  }
  std::string Problem(Vec2 p, double radius) const {
    const std::string outside = OutsideProblem(p);
    if (!outside.empty()) return outside;
    const auto near = world_.NearbyStatic(p, std::max(radius, 1e-3));
    const double limit = radius > 0.0 ? radius : 1e-9;
    if (!near.empty() && near.front().distance < limit) {
      return radius > 0.0 ? "a place at least " + FormatFixed(radius, 2) +
                                " m from walls and obstacles (the body's radius; the nearest is " +
                                FormatFixed(near.front().distance, 2) + " m away)"
                          : "a point outside walls and obstacles";
    }
    return "";
  }
  void Require(const YamlMap& m, const std::string& key, Vec2 p, double radius) const {
    const std::string problem = Problem(p, radius);
    if (!problem.empty()) {
      m.Fail(key, problem + "; (" + FormatFixed(p.x, 2) + ", " + FormatFixed(p.y, 2) + ") is not");
    }
  }

 private:
  PhysicsWorld world_;
  Bounds bounds_;
};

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

std::string DurationProblem(double seconds, int physics_hz) {
  if (!std::isfinite(seconds) || !(seconds > 0.0)) return "a finite number of seconds > 0";
  if (seconds > kMaxDurationSeconds) {
    return "at most " + FormatFixed(kMaxDurationSeconds, 0) + " s (the duration cap)";
  }
  if (std::llround(seconds * physics_hz) < 1) {
    return "at least one physics tick (" + FormatFixed(1.0 / physics_hz, 4) + " s at " +
           std::to_string(physics_hz) + " Hz)";
  }
  return "";
}

namespace {

CrowdSpec ReadCrowdIn(YamlMap m, const PlaceCheck* places) {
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

// The file named by `key` of m, resolved beside m's file; a missing one or a folder is an error
// naming the referring file and key.
std::string ReferencedFile(YamlMap& m, const std::string& key, const std::string& what) {
  const std::string path = ResolveBeside(m.file(), m.String(key));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    m.Fail(key, "a " + what + " file, not the folder " + path);
  if (!std::filesystem::exists(path, ec)) {
    m.Fail(key, "an existing " + what + " file (" + path + ": cannot open file, no such file)");
  }
  return path;
}

}  // namespace

CrowdSpec ReadCrowd(YamlMap m) { return ReadCrowdIn(std::move(m), nullptr); }

SimScenario ReadSimSection(YamlMap& m, const YamlPatch& robot_patch) {
  SimScenario s;
  s.file = m.file();
  s.world_file = ReferencedFile(m, "world", "world");
  s.robot_file = ReferencedFile(m, "robot", "robot");
  s.config.world = LoadWorld(s.world_file);
  YamlMap robot = LoadPatchedYaml(s.robot_file, robot_patch);
  s.config.robot = ReadRobot(robot);
  if (!s.config.world.bitmap_yaml.empty()) {
    s.config.bitmap = LoadMapServerMap(s.config.world.bitmap_yaml);
  }
  const auto start = m.Numbers("start", 3, Range::Coordinate());
  s.config.start = {start[0], start[1], NormalizeAngle(start[2] * kDeg)};
  s.config.seed = m.Seed("seed", 1);
  s.config.physics_hz = static_cast<int>(m.IntegerOr("physics_hz", 100, 10, 1000));
  s.duration = m.NumberOr("duration", 10.0, Range::Positive());
  const std::string bad_duration = DurationProblem(s.duration, s.config.physics_hz);
  if (!bad_duration.empty()) m.Fail("duration", bad_duration);
  const PlaceCheck places(s.config);
  places.Require(m, "start", {start[0], start[1]}, s.config.robot.radius);
  for (const auto& l : s.config.robot.lasers) {
    const double period = s.config.physics_hz / l.rate_hz;
    if (std::abs(period - std::round(period)) > 1e-9) {
      m.Fail("physics_hz", "a rate that every laser rate divides (laser " + l.name + ")");
    }
  }
  if (m.Has("motion")) {
    YamlMap mo = m.Map("motion");
    s.motion.loop = mo.BoolOr("loop", false);
    if (mo.MapList("segments").empty()) {
      mo.Fail("segments", "a list of at least one segment {duration, vx, vy, w_deg}");
    }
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
  if (m.Has("pedestrians")) s.config.crowd = ReadCrowdIn(m.Map("pedestrians"), &places);
  return s;
}

std::vector<std::string> SimScenarioFiles(const SimScenario& s) {
  std::vector<std::string> files{s.file, s.world_file, s.robot_file};
  if (!s.config.world.bitmap_yaml.empty()) {
    for (const std::string& f : MapServerFiles(s.config.world.bitmap_yaml)) files.push_back(f);
  }
  return files;
}

SimScenario LoadSimScenario(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  SimScenario s = ReadSimSection(m);
  m.Finish();
  return s;
}

}  // namespace dsloc
