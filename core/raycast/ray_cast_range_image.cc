// The range image's queries: candidate faces of the bracketing stored rays, checked exactly.
// Source: core/raycast/ray_cast_range_image.h; Amanatides & Woo (1987) for the exact fallback.
#include "core/raycast/ray_cast_range_image.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/common/laser_scan.h"
#include "core/map/distance_field.h"
#include "core/raycast/internal/grid_walk.h"
#include "core/raycast/internal/range_image_common.h"
#include "core/raycast/internal/range_image_lattice.h"

namespace dsloc {

using raycast_internal::BinPosition;
using raycast_internal::FloorToLong;
using raycast_internal::kMiss;
using raycast_internal::kSelf;
using raycast_internal::kYAxis;

constexpr double kInf = std::numeric_limits<double>::infinity();

inline RangeImageRayCaster::Hit RangeImageRayCaster::Candidate(std::uint16_t e,
                                                               const Ray& r) const {
  const long line = static_cast<long>(e & 0x7fff);
  const bool y_axis = (e & kYAxis) != 0;
  const double o_axis = y_axis ? r.o.y : r.o.x, inv_axis = y_axis ? r.inv.y : r.inv.x;
  const double t = (static_cast<double>(line) - o_axis) * inv_axis;
  // Also rejects NaN (a ray parallel to the face line) and far crossings outside the grid.
  if (!(t >= 0.0 && t <= t_limit_)) return {-1.0, false};
  const bool up = (y_axis ? r.d.y : r.d.x) > 0.0;
  const long beyond = up ? line : line - 1, before = up ? line - 1 : line;
  const long along = FloorToLong(y_axis ? r.o.x + t * r.d.x : r.o.y + t * r.d.y);
  const bool ok = y_axis ? Occupied(along, beyond) && !Occupied(along, before)
                         : Occupied(beyond, along) && !Occupied(before, along);
  return {t, ok};
}

double RangeImageRayCaster::Dda(const Ray& r, double t0, double t_end) const {
  Vec2 p = r.o + t0 * r.d;
  long ix = FloorToLong(p.x), iy = FloorToLong(p.y);
  // A start outside the grid or inside a wall cannot be trusted: walk from the origin instead.
  if (t0 > 0.0 && (!Inside(ix, iy) || Occupied(ix, iy))) {
    t0 = 0.0;
    p = r.o;
    ix = FloorToLong(p.x);
    iy = FloorToLong(p.y);
  }
  raycast_internal::GridWalk walk(p, r.d, t0, ix, iy);
  while (Inside(walk.ix(), walk.iy()) && walk.t() <= t_end) {
    if (mask_.At(walk.ix(), walk.iy())) return walk.t();
    walk.Step();
  }
  return std::numeric_limits<double>::infinity();
}

double RangeImageRayCaster::RangeCells(const Ray& r, const Rows& rows, double bin_pos) const {
  const auto bins = static_cast<std::size_t>(params_.bins);
  std::size_t k0 = static_cast<std::size_t>(bin_pos);
  if (k0 >= bins) k0 = bins - 1;
  const std::size_t k1 = k0 + 1 == bins ? 0 : k0 + 1;
  // Far from edges every bracketing stored ray saw the same face: one candidate.
  const std::uint16_t first = rows.row[0][k0];
  unsigned differ = first ^ rows.row[0][k1];
  for (int q = 1; q < rows.count; ++q)
    differ |= (first ^ rows.row[q][k0]) | (first ^ rows.row[q][k1]);
  if (differ == 0 && first < kSelf) {
    const Hit h = Candidate(first, r);
    if (h.ok) return h.t;
  }
  // The distinct faces seen by the stored rays that bracket this one (<= 4 positions x 2 headings).
  std::uint16_t faces[8];
  int n = 0;
  for (int q = 0; q < rows.count; ++q) {
    for (const std::uint16_t e : {rows.row[q][k0], rows.row[q][k1]}) {
      bool seen = e == kMiss;
      for (int m = 0; m < n; ++m) seen = seen || faces[m] == e;
      if (!seen) faces[n++] = e;
    }
  }
  double best = kInf, nearest_failed = kInf;
  for (int m = 0; m < n; ++m) {
    // An accepted candidate is a true entry of the real ray into an occupied cell, so the
    // smallest one is the range unless the first wall is seen by none of the stored rays.
    const Hit h = Candidate(faces[m], r);
    if (h.ok) {
      best = std::min(best, h.t);
    } else if (h.t >= 0.0) {
      nearest_failed = std::min(nearest_failed, h.t);
    }
  }
  return Settle(r, best, nearest_failed);
}

double RangeImageRayCaster::Settle(const Ray& r, double best, double rejected) const {
  // No face ahead (also: every stored ray leaves the grid, so an obstacle between them would go
  // unseen; never inside a closed hall): walk the whole ray.
  if (best == kInf && rejected == kInf) return Dda(r, 0.0, kInf);
  if (rejected >= best) return best;
  // A stored ray saw a wall edge before the accepted face (or no face was accepted): walk the
  // cells exactly around that edge, from two cells before it to three cells after.
  const double t0 = std::max(0.0, rejected - 2.0);
  return std::min(best, Dda(r, t0, best < kInf ? rejected + 3.0 : kInf));
}

RangeImageRayCaster::Rows RangeImageRayCaster::RowsAt(Vec2 o) const {
  Rows out;
  const long cx = FloorToLong(o.x), cy = FloorToLong(o.y);
  // Outside the grid or inside a wall: the lattice says nothing, use the exact method.
  if (!Inside(cx, cy) || Occupied(cx, cy)) return out;
  const double s = params_.lattice_stride;
  if (!params_.bracket_positions) {  // only the lattice position of o's own block
    const std::uint16_t* row = faces_.data() + (static_cast<std::size_t>(FloorToLong(o.y / s)) *
                                                    static_cast<std::size_t>(lattice_w_) +
                                                static_cast<std::size_t>(FloorToLong(o.x / s))) *
                                                   static_cast<std::size_t>(params_.bins);
    if (row[0] != kSelf) out.row[out.count++] = row;
    return out;
  }
  // The (up to) four lattice positions around o; positions in walls hold no rays.
  const long u0 = std::clamp(FloorToLong(o.x / s - 0.5), 0L, static_cast<long>(lattice_w_ - 1));
  const long v0 = std::clamp(FloorToLong(o.y / s - 0.5), 0L, static_cast<long>(lattice_h_ - 1));
  const long u1 = std::min(u0 + 1, static_cast<long>(lattice_w_ - 1));
  const long v1 = std::min(v0 + 1, static_cast<long>(lattice_h_ - 1));
  const long us[2] = {u0, u1}, vs[2] = {v0, v1};
  for (int b = 0; b < (v1 != v0 ? 2 : 1); ++b) {
    for (int a = 0; a < (u1 != u0 ? 2 : 1); ++a) {
      const std::uint16_t* row =
          faces_.data() + (static_cast<std::size_t>(vs[b]) * static_cast<std::size_t>(lattice_w_) +
                           static_cast<std::size_t>(us[a])) *
                              static_cast<std::size_t>(params_.bins);
      if (row[0] != kSelf) out.row[out.count++] = row;
    }
  }
  return out;
}

double RangeImageRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const Vec2 o = frame_.ToCells(origin);
  const Rows rows = RowsAt(o);
  if (rows.count == 0) return exact_.Range(origin, angle, max_range);
  const double a = frame_.ToLocalAngle(angle);
  const Vec2 d{std::cos(a), std::sin(a)};
  const double cells = RangeCells({o, d, {1.0 / d.x, 1.0 / d.y}}, rows, BinPosition(a, bin_scale_));
  const double range = cells * resolution_;
  return range <= max_range ? range : kNoReturn;
}

std::vector<double> RangeImageRayCaster::ScanBatch(const std::vector<Pose2>& sensor_poses,
                                                   const BeamFan& fan) const {
  const std::size_t beams = static_cast<std::size_t>(std::max(fan.count, 0));
  std::vector<double> out(sensor_poses.size() * beams);
  std::vector<double> ux(beams), uy(beams);
  for (std::size_t j = 0; j < beams; ++j) {
    const double b = fan.angle_min + static_cast<double>(j) * fan.angle_increment;
    ux[j] = std::cos(b);
    uy[j] = std::sin(b);
  }
  // The common case eight beams at a time where usable; the other beams (listed in `rest`) and
  // every beam elsewhere by the scalar query.
  const bool vector = params_.vector_kernel && !params_.bracket_positions &&
                      raycast_internal::CommonFacesAvx512Usable();
  std::vector<raycast_internal::RestBeam> rest(beams);
  const double bins = params_.bins, step = fan.angle_increment * bin_scale_;
  const std::size_t span =
      static_cast<std::size_t>(std::abs(step) * static_cast<double>(beams)) + 2;
  Rows next = sensor_poses.empty() ? Rows{} : RowsAt(frame_.ToCells(sensor_poses[0].Translation()));
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    const Pose2& p = sensor_poses[i];
    double* dst = out.data() + i * beams;
    const Vec2 o = frame_.ToCells(p.Translation());
    const Rows rows = next;
    if (i + 1 < sensor_poses.size()) {
      // The next pose's rows are random places in a table larger than the caches: fetch now.
      const Pose2& q = sensor_poses[i + 1];
      next = RowsAt(frame_.ToCells(q.Translation()));
      const auto from = static_cast<std::size_t>(
          BinPosition(frame_.ToLocalAngle(q.theta) + fan.angle_min, bin_scale_));
      for (int m = 0; m < next.count; ++m) {
        for (std::size_t b = 0; b < span; b += 32) {
          __builtin_prefetch(next.row[m] + (from + b) % static_cast<std::size_t>(params_.bins));
        }
      }
    }
    if (rows.count == 0) {
      for (std::size_t j = 0; j < beams; ++j) {
        dst[j] = exact_.Range(
            p.Translation(), p.theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment,
            fan.max_range);
      }
      continue;
    }
    const double heading = frame_.ToLocalAngle(p.theta);
    const double c = std::cos(heading), s = std::sin(heading);
    // Bin positions a constant step apart; rounding may differ from Range()'s at a bin boundary.
    const double first = BinPosition(heading + fan.angle_min, bin_scale_);
    std::size_t n_rest = beams;
    if (vector) {
      const raycast_internal::FaceRowView view{rows.row[0], params_.bins, entry_bits_.data(),
                                               width_,      height_,      t_limit_};
      const raycast_internal::FanView beams_view{
          o.x, o.y, c, s, ux.data(), uy.data(), first, step, beams, resolution_, fan.max_range};
      n_rest = raycast_internal::CommonFacesAvx512(view, beams_view, dst, rest.data());
    } else {
      for (std::size_t j = 0; j < beams; ++j)
        rest[j] = {static_cast<std::uint32_t>(j), false, 0, 0};
    }
    for (std::size_t m = 0; m < n_rest; ++m) {
      const raycast_internal::RestBeam& left = rest[m];
      const std::size_t j = left.beam;
      const Vec2 d{c * ux[j] - s * uy[j], s * ux[j] + c * uy[j]};
      const Ray r{o, d, {1.0 / d.x, 1.0 / d.y}};
      const double cells =
          left.verdict
              ? Settle(r, left.best, left.rejected)
              : RangeCells(r, rows, raycast_internal::FanBinPosition(first, j, step, bins));
      const double range = cells * resolution_;
      dst[j] = range <= fan.max_range ? range : kNoReturn;
    }
  }
  return out;
}

std::size_t RangeImageRayCaster::MemoryBytes() const {
  return faces_.size() * sizeof(std::uint16_t) + mask_.MemoryBytes() + entry_bits_.size() +
         exact_.MemoryBytes();
}

}  // namespace dsloc
