// Scan registration: ordered hit store, local reference window, coarse-to-fine RISF search.
// Source: Lee & Chung (2006) Sec. II-C; RISF eq. (2)-(3), ASF eq. (4) through
// core/sensor_model/similarity.h.
#include "core/mapping/scan_registration.h"

#include <algorithm>
#include <cmath>

#include "core/mapping/himm.h"

namespace dsloc {
namespace {

// The matched beams: every stride-th reading, readings beyond max_range made "no return", and
// each reading shortened by `bias`: the caster returns the distance to the face where a ray enters
// the end point's cell, on average half a cell before the end point itself. Without this the
// registered pose moves back by that bias at every scan and the growing reference drifts with it.
LaserScan MatchScan(const LaserScan& s, int stride, double max_range, double bias) {
  LaserScan out;
  out.angle_min = s.angle_min;
  out.angle_increment = s.angle_increment * stride;
  out.range_min = s.range_min;
  out.range_max = std::min(s.range_max, max_range);
  for (std::size_t i = 0; i < s.ranges.size(); i += static_cast<std::size_t>(stride)) {
    const double r = s.ranges[i];
    if (!std::isfinite(r)) {
      out.ranges.push_back(r);
    } else {
      out.ranges.push_back(r > out.range_max ? kNoReturn : std::max(r - bias, out.range_min));
    }
  }
  return out;
}

}  // namespace

ScanRegistrar::ScanRegistrar(const RegistrationParams& params) : p_(params) {}

std::size_t ScanRegistrar::reference_cells() const {
  std::size_t n = 0;
  certainty_.ForEach([&](int, int, int c) { n += c >= p_.reference_threshold ? 1 : 0; });
  return n;
}

void ScanRegistrar::AddCell(int x, int y) { certainty_.At(x, y) += p_.hit_increment; }

// Modified HIMM without bounds (Sec. II-C): every cell a beam crossed loses 1, so a cell seen
// empty many times stays below the threshold when a person briefly stands in it.
void ScanRegistrar::Carve(Vec2 from, Vec2 to) {
  const std::vector<CellIndex> cells = TraverseCells(from, to);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    int& c = certainty_.At(cells[k].x, cells[k].y);
    c = std::max(c - 1, p_.free_floor);
  }
}

void ScanRegistrar::Add(const Pose2& pose, const LaserScan& scan) {
  const double inv = 1.0 / p_.resolution;
  const Vec2 origin = inv * pose.Translation();
  if (p_.carve) {  // first the free space the beams crossed, then their end points
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!scan.IsValid(i) || scan.ranges[i] > p_.max_range) continue;
      const double a = pose.theta + scan.BeamAngle(i);
      const double free_length = scan.ranges[i] - p_.carve_margin;
      if (free_length <= 0.0) continue;
      Carve(origin, origin + (inv * free_length) * Vec2{std::cos(a), std::sin(a)});
    }
  }
  const double gap = p_.matcher == "risf" ? p_.connect_gap : 0.0;
  std::optional<Vec2> previous;  // the last end point, in lattice cells
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i) || scan.ranges[i] > p_.max_range) {
      previous.reset();
      continue;
    }
    const double a = pose.theta + scan.BeamAngle(i);
    const double r = scan.ranges[i];
    const Vec2 q{(pose.x + r * std::cos(a)) * inv, (pose.y + r * std::sin(a)) * inv};
    // Consecutive end points closer than connect_gap are joined: a wall seen at 20 m has its
    // points 0.35 m apart, and rays cast against the reference must not slip between them.
    if (previous && ((q - *previous).Norm() * p_.resolution) < gap) {
      const std::vector<CellIndex> cells = TraverseCells(*previous, q);
      for (std::size_t k = 1; k + 1 < cells.size(); ++k) AddCell(cells[k].x, cells[k].y);
    }
    AddCell(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y)));
    previous = q;
  }
  ++added_;
  ++since_rebuild_;
}

void ScanRegistrar::RebuildWindow(Vec2 centre) {
  const int half = static_cast<int>(std::ceil(0.5 * p_.window / p_.resolution));
  const int cx = static_cast<int>(std::floor(centre.x / p_.resolution));
  const int cy = static_cast<int>(std::floor(centre.y / p_.resolution));
  OccupancyGrid g(2 * half, 2 * half, p_.resolution,
                  {(cx - half) * p_.resolution, (cy - half) * p_.resolution, 0.0},
                  Cell::kUnknown);  // cells no beam reached
  certainty_.ForEachIn(cx - half, cy - half, cx + half, cy + half, [&](int x, int y, int c) {
    g.Set({x - (cx - half), y - (cy - half)},
          c >= p_.reference_threshold ? Cell::kOccupied : Cell::kFree);
  });
  window_.emplace(std::move(g));
  if (p_.matcher == "field") {
    if (field_) {
      field_->Rebuild(*window_);
    } else {
      field_.emplace(*window_, p_.field_cap,
                     p_.branch_and_bound ? PyramidLevelsFor(p_.field, p_.resolution) : 0);
    }
  } else {
    caster_ = MakeRayCaster(p_.caster, *window_);
    features_ = p_.use_asf ? ExtractFeatureMap(*window_) : FeatureMap{};
  }
  window_centre_ = centre;
  since_rebuild_ = 0;
  ++rebuilds_;
}

std::vector<double> ScanRegistrar::Score(const Observation& obs, const std::vector<Pose2>& poses,
                                         double floor) const {
  SimilarityParams sp;
  sp.risf.floor = floor;
  const bool asf = p_.use_asf && !obs.lines.empty() && !features_.lines.empty();
  const MapContext ctx{*window_, *caster_, asf ? &features_ : nullptr};
  const std::string name = p_.similarity == "risf" && asf ? "risf+asf" : p_.similarity;
  return MakeSimilarity(name, ctx, sp)->Score(obs, poses);
}

RegistrationResult ScanRegistrar::Register(const Pose2& predicted, const LaserScan& scan) {
  RegistrationResult out;
  out.pose = predicted;
  if (added_ == 0) {
    out.novel = true;
    return out;
  }
  const double quarter = 0.25 * p_.window;
  if (!window_ || since_rebuild_ >= p_.rebuild_every ||
      std::abs(predicted.x - window_centre_.x) > quarter ||
      std::abs(predicted.y - window_centre_.y) > quarter) {
    RebuildWindow(predicted.Translation());
  }
  return p_.matcher == "field" ? RegisterOnField(predicted, scan) : RegisterByRisf(predicted, scan);
}

RegistrationResult ScanRegistrar::RegisterOnField(const Pose2& predicted,
                                                  const LaserScan& scan) const {
  RegistrationResult out;
  out.pose = predicted;
  std::vector<Vec2> points;  // end points in the sensor frame, every stride-th beam
  for (std::size_t i = 0; i < scan.ranges.size();
       i += static_cast<std::size_t>(std::max(p_.beam_stride, 1))) {
    if (!scan.IsValid(i) || scan.ranges[i] > p_.max_range) continue;
    const double a = scan.BeamAngle(i);
    points.push_back({scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a)});
  }
  const FieldMatch m = MatchOnField(*field_, points, predicted, p_.field);
  out.candidates = m.candidates;
  // One pass at the matched pose: inliers lie within inlier_distance of the reference; the
  // overlap counts end points that land in observed (free or occupied) cells of the window.
  int inliers = 0, observed = 0;
  for (const Vec2& pt : points) {
    const Vec2 q = m.pose * pt;
    inliers += field_->At(q).distance < p_.inlier_distance ? 1 : 0;
    observed += window_->AtOrUnknown(window_->WorldToCell(q)) != Cell::kUnknown ? 1 : 0;
  }
  const double n = static_cast<double>(std::max<std::size_t>(points.size(), 1));
  out.inlier_fraction = inliers / n;
  out.overlap_fraction = observed / n;
  if (out.inlier_fraction >= p_.field_min_inliers) {
    out.pose = m.pose;
    out.registered = true;
  } else if (out.overlap_fraction < p_.min_overlap_fraction) {
    out.novel = true;  // mostly unseen space: keep the prediction, add the scan
  }  // else: end points in space seen empty before (a person in front): rejected, not added
  return out;
}

RegistrationResult ScanRegistrar::RegisterByRisf(const Pose2& predicted,
                                                 const LaserScan& scan) const {
  RegistrationResult out;
  out.pose = predicted;
  const LaserScan m =
      MatchScan(scan, std::max(p_.beam_stride, 1), p_.max_range, 0.5 * p_.resolution);
  const Observation obs = p_.use_asf ? MakeObservation(m) : Observation{m, FanOf(m), {}};
  Pose2 best = predicted;
  double step = p_.initial_step_xy, step_t = p_.initial_step_theta;
  for (int level = 0; level < p_.levels; ++level) {
    // RISF's floor follows the step: a coarse level does not tell apart errors below its step.
    const double floor = std::max(p_.min_floor, p_.floor_per_step * step);
    for (int it = 0; it < p_.max_iterations; ++it) {
      std::vector<Pose2> cand;
      for (int dt = -1; dt <= 1; ++dt) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const Pose2 c{best.x + dx * step, best.y + dy * step,
                          NormalizeAngle(best.theta + dt * step_t)};
            const bool inside = std::abs(c.x - predicted.x) <= p_.max_correction_xy &&
                                std::abs(c.y - predicted.y) <= p_.max_correction_xy &&
                                AngleDistance(c.theta, predicted.theta) <= p_.max_correction_theta;
            cand.push_back(inside ? c : best);  // outside: the centre again (never wins)
          }
        }
      }
      const std::vector<double> s = Score(obs, cand, floor);
      out.candidates += static_cast<int>(cand.size());
      std::size_t arg = 13;  // the centre (dx = dy = dt = 0) wins ties
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] > s[arg]) arg = i;
      }
      if (arg == 13) break;
      best = cand[arg];
    }
    step *= 0.5;
    step_t *= 0.5;
  }
  // Overlap: matched beams whose reference ray hits something; inliers: overlap beams within
  // inlier_distance (the reliability measure of Sec. III-D, against the reference).
  const std::vector<double> ref = caster_->Scan(best, obs.fan);
  int valid = 0, overlap = 0, inliers = 0;
  for (std::size_t j = 0; j < m.ranges.size(); ++j) {
    if (!m.IsValid(j)) continue;
    ++valid;
    if (!(ref[j] < m.range_max)) continue;
    ++overlap;
    if (std::abs(m.ranges[j] - ref[j]) < p_.inlier_distance) ++inliers;
  }
  out.overlap_fraction = valid > 0 ? static_cast<double>(overlap) / valid : 0.0;
  out.inlier_fraction = overlap > 0 ? static_cast<double>(inliers) / overlap : 0.0;
  if (out.overlap_fraction < p_.min_overlap_fraction) {
    out.novel = true;  // mostly unseen space: keep the prediction, but add the scan
  } else if (out.inlier_fraction >= p_.min_inlier_fraction) {
    out.pose = best;
    out.registered = true;
  }
  return out;
}

}  // namespace dsloc
