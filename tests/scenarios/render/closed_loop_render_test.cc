// Closed-loop frames: the live localizer state on screen (particles where the samples are, the
// record's marking highlighted, beams blocked by a person in the corrupted colour), and rendering
// never changes the run. Source: dsloc render tests (pixels within tolerance, no golden hash).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "scenarios/render/render_closed_loop.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/frame_style.h"
#include "tests/sim/render/render_test_support.h"

namespace dsloc {
namespace {

using testing_render::ColourNear;

const std::string kFig6 =
    std::string(DSLOC_SOURCE_DIR) + "/scenarios/paper/fig6_global_to_local.yaml";

RunScenario Fig6(double duration) {
  RunScenario s = LoadRunScenario(kFig6);
  s.sim.duration = duration;
  return s;
}

// Jinny standing at (5, 18) facing +y with a known pose; one visitor stops 2.5 m in front of
// it (beyond the pose arrows, which are drawn over the beams).
RunScenario PersonInFront() {
  const std::string path = ::testing::TempDir() + "closed_loop_person_in_front.yaml";
  std::ofstream(path) << "world: " DSLOC_SOURCE_DIR "/sim/worlds/exhibition_hall.yaml\n"
                      << "robot: " DSLOC_SOURCE_DIR "/robots/jinny.yaml\n"
                      << "start: [5.0, 18.0, 90]\nseed: 3\nduration: 2\n"
                      << "motion:\n  segments: [{duration: 2}]\n"
                      << "localization:\n  initial_pose: known\n"
                      << "pedestrians:\n  walkers:\n"
                      << "    - {start: [5.0, 20.5], radius: 0.3, speed: 1.0,\n"
                      << "       gather: {target: robot, ring_radius: 2.5, slot_deg: 90, from: 0,"
                      << " until: 10, leave_to: [2.0, 1.5]}}\n";
  return LoadRunScenario(path);
}

// The content of the frame at `t` (s) of a snapshot run.
FrameContent FrameAt(const RunScenario& s, double t) {
  FrameContent out;
  RunClosedLoopWithFrames(s, SnapshotSchedule(t),
                          [&](std::int64_t, FrameContent c) { out = std::move(c); });
  return out;
}

TEST(ClosedLoopRender, TraceHashIsTheSameWithAndWithoutRendering) {
  const RunScenario s = Fig6(2.0);
  const RunResult plain = RunClosedLoop(s);
  const FramedRunSummary none = RunClosedLoopWithFrames(s, VideoSchedule(2.0, 10.0), nullptr);
  FrameRenderer renderer(320, 180);
  std::int64_t with_particles = 0;
  const FramedRunSummary drawn =
      RunClosedLoopWithFrames(s, VideoSchedule(2.0, 10.0), [&](std::int64_t, FrameContent c) {
        with_particles += c.particles.empty() ? 0 : 1;
        renderer.Render(c);
      });
  EXPECT_EQ(plain.trace_hash, none.trace_hash);
  EXPECT_EQ(plain.trace_hash, drawn.trace_hash);
  EXPECT_EQ(drawn.frames, 20);
  EXPECT_EQ(drawn.ticks, 200);
  EXPECT_GE(with_particles, 19);  // every frame after the first localizer update
  // Recording the samples changes nothing either, and records do not keep them.
  RunOptions recording;
  recording.record_samples = true;
  const RunResult recorded = RunClosedLoop(s, recording);
  EXPECT_EQ(recorded.trace_hash, plain.trace_hash);
  ASSERT_FALSE(recorded.records.empty());
  EXPECT_TRUE(recorded.records.back().samples.empty());
  EXPECT_FALSE(recorded.records.back().corrupted.empty());
}

TEST(ClosedLoopRender, FrameCarriesTheLocalizerState) {
  const RunScenario s = Fig6(3.0);
  std::optional<LoopRecord> last;
  RunOptions o;
  o.record_samples = true;
  o.on_update = [&](const LoopRecord& r) {
    if (r.time <= 1.0 + 1e-9) last = r;
  };
  RunClosedLoop(s, o);
  ASSERT_TRUE(last.has_value());
  const FrameContent c = FrameAt(s, last->time);
  ASSERT_EQ(c.particles.size(), last->samples.size());
  EXPECT_EQ(c.particles.size(), 1000u);  // fig6: 1000 global samples
  EXPECT_EQ(c.particles[17].pose.x, last->samples[17].pose.x);
  ASSERT_TRUE(c.marking.has_value());
  EXPECT_EQ(*c.marking, last->step.marking);
  ASSERT_TRUE(c.estimated_pose.has_value());
  EXPECT_EQ(c.estimated_pose->x, last->step.best.x);
  EXPECT_EQ(c.goals.size(), 2u);
  ASSERT_TRUE(c.measures.variance_m2.has_value());
  EXPECT_DOUBLE_EQ(*c.measures.variance_m2, last->step.status.variance_m2);
  EXPECT_DOUBLE_EQ(c.measures.variance_threshold_m2, 30.0);
  EXPECT_FALSE(c.measures.corruption.has_value());  // P17: no dead-reckoning pose
  ASSERT_FALSE(c.scans.empty());
  EXPECT_EQ(c.scans[0].corrupted.size(), c.scans[0].scan.ranges.size());
}

TEST(ClosedLoopRender, ParticlesAreDrawnWhereTheSamplesAreAndTheMarkingIsHighlighted) {
  const FrameContent c = FrameAt(Fig6(1.5), 1.0);
  ASSERT_GE(c.particles.size(), 100u);
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(c);
  FrameContent bare = c;
  bare.particles.clear();
  const cv::Mat without = r.Render(bare);
  const FrameLayout layout = r.Layout(c);
  // The heaviest particles are opaque: their colour lies at their pose, and only with particles.
  // Particles are drawn in sample order, translucent by weight: one that a later particle within
  // 0.3 m overlaps (a scan-informed spread clusters them) may show a blend, so it is left out.
  std::vector<std::size_t> order(c.particles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return c.particles[a].weight > c.particles[b].weight;
  });
  int checked = 0, seen = 0, seen_without = 0;
  for (int k = 0; k < 10; ++k) {
    const std::size_t i = order[static_cast<std::size_t>(k)];
    bool overdrawn = false;
    for (std::size_t j = i + 1; j < c.particles.size() && !overdrawn; ++j) {
      overdrawn = Distance(c.particles[i].pose, c.particles[j].pose) < 0.3;
    }
    // The robot and the pose markers are drawn over the particles.
    for (const auto& marker : {c.true_pose, c.estimated_pose, c.odometry_pose}) {
      overdrawn = overdrawn || (marker && Distance(c.particles[i].pose, *marker) < 1.0);
    }
    const PixelPoint p = layout.ToPixel(c.particles[i].pose.Translation());
    seen_without += ColourNear(without, p, style::kParticle, 2, 40) ? 1 : 0;
    if (overdrawn) continue;
    ++checked;
    // Its colour: the particle colour at its weight's opacity over what is drawn without it.
    const double alpha = 0.2 + 0.8 * c.particles[i].weight / c.particles[order[0]].weight;
    const cv::Vec3b bg =
        without.at<cv::Vec3b>(static_cast<int>(std::floor(p.y)), static_cast<int>(std::floor(p.x)));
    Rgba top = style::kParticle;
    top.a = static_cast<std::uint8_t>(std::lround(alpha * 255.0));
    const Rgba want = testing_render::Blend(top, Rgba{bg[2], bg[1], bg[0], 255});
    seen += ColourNear(img, p, want, 2, 40) ? 1 : 0;
  }
  ASSERT_GE(checked, 3);
  EXPECT_EQ(seen, checked) << checked << " checked";
  EXPECT_EQ(seen_without, 0);
  // The panel highlights exactly the record's marking.
  ASSERT_TRUE(c.marking.has_value());
  const NetPanel& panel = r.overlay().panel();
  for (const NetCategoryDraw& cat : r.categories()) {
    for (const std::string& id : cat.place_ids) {
      const cv::Point centre = panel.PlaceCentre(id);
      const PixelPoint inside{static_cast<double>(centre.x), centre.y - 0.7 * panel.place_radius()};
      const bool marked = std::find(c.marking->begin(), c.marking->end(), id) != c.marking->end();
      EXPECT_EQ(ColourNear(img, inside, style::kPlaceMarked, 0, 20), marked) << id;
    }
  }
}

TEST(ClosedLoopRender, BeamsBlockedByAPersonAreDrawnCorrupted) {
  const FrameContent c = FrameAt(PersonInFront(), 1.5);
  ASSERT_FALSE(c.scans.empty());
  ASSERT_FALSE(c.people.empty());
  const ScanDraw& s = c.scans[0];
  ASSERT_EQ(s.corrupted.size(), s.scan.ranges.size());
  FrameRenderer r(1280, 720);
  const cv::Mat img = r.Render(c);
  const FrameLayout layout = r.Layout(c);
  const Vec2 person = c.people[0].position;
  int person_beams = 0, corrupted_person_beams = 0, red_hits = 0, wall_beams = 0, green_hits = 0;
  for (std::size_t j = 0; j < s.scan.ranges.size(); ++j) {
    const double z = s.scan.ranges[j];
    if (!std::isfinite(z) || z >= s.scan.range_max) continue;
    const double a =
        s.origin.theta + s.scan.angle_min + static_cast<double>(j) * s.scan.angle_increment;
    const Vec2 dir{std::cos(a), std::sin(a)};
    const Vec2 hit = s.origin.Translation() + z * dir;
    // A pixel just before the hit, towards the laser (people are drawn over their hits).
    const PixelPoint ph = layout.ToPixel(hit), po = layout.ToPixel(s.origin.Translation());
    const double len = std::hypot(ph.x - po.x, ph.y - po.y);
    const PixelPoint before{ph.x - 2.0 * (ph.x - po.x) / len, ph.y - 2.0 * (ph.y - po.y) / len};
    if ((hit - person).Norm() < c.people[0].radius + 0.05) {
      ++person_beams;
      corrupted_person_beams += s.corrupted[j];
      red_hits += ColourNear(img, before, style::kCorruptHit, 1, 40) ? 1 : 0;
    } else if (!s.corrupted[j] && (hit - person).Norm() > 2.0) {
      ++wall_beams;
      green_hits += ColourNear(img, ph, style::kBeamHit, 1, 40) ? 1 : 0;
    }
  }
  ASSERT_GE(person_beams, 10);
  EXPECT_EQ(corrupted_person_beams, person_beams);
  EXPECT_GE(red_hits, person_beams * 8 / 10);
  ASSERT_GE(wall_beams, 50);
  EXPECT_GE(green_hits, wall_beams * 8 / 10);
}

}  // namespace
}  // namespace dsloc
