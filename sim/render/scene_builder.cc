// Turns a FrameContent into the vertex batches of one frame.
// Source: sim/render/README.md (what a frame shows).
#include "sim/render/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "sim/render/frame_style.h"

namespace dsloc {
namespace {

Rgba WithAlpha(Rgba c, double a) {
  c.a = static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0));
  return c;
}

void AddScan(const ScanDraw& s, double px, SceneBatches& out) {
  const Vec2 o = s.origin.Translation();
  for (std::size_t i = 0; i < s.scan.ranges.size(); ++i) {
    const bool bad = i < s.corrupted.size() && s.corrupted[i] != 0;
    const double a = s.origin.theta + s.scan.BeamAngle(i);
    const Vec2 dir{std::cos(a), std::sin(a)};
    if (s.scan.IsValid(i)) {
      const Vec2 hit = o + s.scan.ranges[i] * dir;
      out.lines.Segment(o, hit, bad ? style::kCorruptBeam : style::kBeam);
      out.over.Square(hit, style::kHitPx * px, bad ? style::kCorruptHit : style::kBeamHit);
    } else if (std::isinf(s.scan.ranges[i]) && s.scan.ranges[i] > 0.0) {
      // No return: a faint beam to the maximum range.
      out.lines.Segment(o, o + s.scan.range_max * dir, WithAlpha(style::kBeam, 0.25));
    }
  }
}

void AddRobot(const RobotDraw& r, VertexBatch& b) {
  if (r.footprint.size() >= 3) {
    const Vec2 v0 = r.pose * r.footprint[0];
    for (std::size_t i = 1; i + 1 < r.footprint.size(); ++i) {
      b.Triangle(v0, r.pose * r.footprint[i], r.pose * r.footprint[i + 1], style::kRobot);
    }
  } else {
    b.Disc(r.pose.Translation(), r.radius, style::kRobot, 32);
  }
  double reach = r.radius;
  for (Vec2 v : r.footprint) reach = std::max(reach, v.x);
  // Heading: a white wedge from the centre forward.
  b.Triangle(r.pose * Vec2{0.95 * reach, 0.0}, r.pose * Vec2{0.2 * reach, 0.25 * reach},
             r.pose * Vec2{0.2 * reach, -0.25 * reach}, style::kRobotHeading);
}

void AddPoseMarker(const Pose2& p, double px, Rgba c, VertexBatch& b) {
  const double len = style::kPosePx * px;
  b.Ring(p.Translation(), 0.3 * len, 2.0 * px, c, 20);
  b.ThickSegment(p.Translation(), p * Vec2{0.8 * len, 0.0}, 2.0 * px, c);
  b.Arrow(p * Pose2{0.8 * len, 0.0, 0.0}, 0.4 * len, 0.35 * len, c);
}

}  // namespace

VertexBatch BuildWorldBatch(const WorldGeometry& world) {
  VertexBatch b;
  b.Reserve(3 * world.triangles.size());
  for (const SolidTriangle& t : world.triangles) {
    b.Triangle(t.a, t.b, t.c, t.kind == SolidKind::kWall ? style::kWall : style::kExhibit);
  }
  // Segments (bitmap outlines) as thin quads of about 0.05 m.
  for (const SolidSegment& s : world.segments) {
    b.ThickSegment(s.a, s.b, 0.05, s.kind == SolidKind::kWall ? style::kWall : style::kExhibit);
  }
  return b;
}

SceneBatches BuildScene(const FrameContent& c, const FrameLayout& layout) {
  SceneBatches out;
  const double px = std::max(layout.text_scale(), 0.5) / layout.pixels_per_metre();  // m per px
  out.under.Reserve(6 * (c.true_trail.size() + c.odometry_trail.size() + c.estimated_trail.size() +
                         c.path.size()));
  out.under.ThickPolyline(c.path, style::kPathPx * px, style::kPath);
  out.under.ThickPolyline(c.odometry_trail, style::kTrailPx * px, style::kOdometry);
  out.under.ThickPolyline(c.estimated_trail, style::kTrailPx * px, style::kEstimate);
  out.under.ThickPolyline(c.true_trail, style::kTrailPx * px, style::kTrue);

  std::size_t beams = 0;
  for (const ScanDraw& s : c.scans) beams += s.scan.ranges.size();
  out.lines.Reserve(2 * beams);
  out.over.Reserve(6 * beams + 3 * c.particles.size() + 3 * 24 * c.people.size() + 600);
  for (const ScanDraw& s : c.scans) AddScan(s, px, out);

  double wmax = 0.0;
  for (const ParticleDraw& p : c.particles) wmax = std::max(wmax, p.weight);
  for (const ParticleDraw& p : c.particles) {
    const double w = wmax > 0.0 ? std::max(p.weight, 0.0) / wmax : 1.0;
    const double len = style::kParticlePx * px * (0.6 + 0.4 * w);
    out.over.Arrow(p.pose, len, 0.55 * len, WithAlpha(style::kParticle, 0.2 + 0.8 * w));
  }

  for (const PersonDraw& p : c.people) {
    out.over.Disc(p.position, p.radius, style::kPerson, 20);
    const Vec2 tip = p.position + p.radius * Vec2{std::cos(p.heading), std::sin(p.heading)};
    out.over.ThickSegment(p.position, tip, std::max(2.0 * px, 0.25 * p.radius),
                          style::kPersonHeading);
  }
  if (c.robot) AddRobot(*c.robot, out.over);

  for (Vec2 g : c.goals) {
    const double h = style::kGoalPx * px;
    out.over.ThickSegment(g + Vec2{-h, -h}, g + Vec2{h, h}, 2.5 * px, style::kGoal);
    out.over.ThickSegment(g + Vec2{-h, h}, g + Vec2{h, -h}, 2.5 * px, style::kGoal);
  }
  if (c.odometry_pose) AddPoseMarker(*c.odometry_pose, px, style::kOdometry, out.over);
  if (c.estimated_pose) AddPoseMarker(*c.estimated_pose, px, style::kEstimate, out.over);
  if (c.true_pose && !c.robot) AddPoseMarker(*c.true_pose, px, style::kTrue, out.over);
  return out;
}

}  // namespace dsloc
