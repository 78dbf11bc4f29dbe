// Fast reference ranges: per quantised orientation, the occupied runs of every parallel strip.
// Source: dsloc design (see the header); related to range_libc CDDT (Walsh & Karaman 2018).
#include "core/raycast/ray_cast_strip_table.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "core/common/laser_scan.h"

namespace dsloc {
namespace {

struct StripRun {
  std::uint32_t strip;
  float in, out;
};

}  // namespace

StripTableRayCaster::StripTableRayCaster(const OccupancyGrid& grid, StripTableParams params)
    : params_(params),
      resolution_(grid.resolution()),
      heading_scale_(params.orientations / std::numbers::pi),
      inv_strip_width_(1.0 / params.strip_width),
      frame_(grid) {
  if (params.orientations < 1 || (params.orientations & (params.orientations - 1)) != 0 ||
      !(params.strip_width > 0.0)) {
    throw std::invalid_argument(
        "StripTableRayCaster: orientations must be a power of two and strip_width > 0");
  }
  orientations_.reserve(static_cast<std::size_t>(params.orientations));
  strip_begin_.push_back(0);
  for (int k = 0; k < params.orientations; ++k) BuildOrientation(grid, k);
}

void StripTableRayCaster::BuildOrientation(const OccupancyGrid& grid, int k) {
  const double phi = k * std::numbers::pi / params_.orientations;
  const double c = std::cos(phi), s = std::sin(phi);
  // Lateral coordinate l = p . n with n = (-s, c); along-strip coordinate is p . (c, s).
  const double w = grid.width(), h = grid.height();
  const double ls[4] = {0.0, -s * w, c * h, -s * w + c * h};
  const double l_min = *std::min_element(ls, ls + 4), l_max = *std::max_element(ls, ls + 4);
  const double hw = params_.strip_width;
  const auto strips = static_cast<std::uint32_t>(std::ceil((l_max - l_min) / hw)) + 1;
  std::vector<StripRun> raw;
  const double half = 0.5 * (std::abs(s) + std::abs(c));
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (grid.At({cx, cy}) != Cell::kOccupied) continue;
      const double lc = -s * (cx + 0.5) + c * (cy + 0.5);
      // Strips whose centre line l_i = l_min + (i + 0.5) h crosses this cell.
      const long i_lo = static_cast<long>(std::ceil((lc - half - l_min) / hw - 0.5));
      const long i_hi = static_cast<long>(std::floor((lc + half - l_min) / hw - 0.5));
      for (long i = std::max(0L, i_lo); i <= i_hi && i < static_cast<long>(strips); ++i) {
        const double L = l_min + (static_cast<double>(i) + 0.5) * hw;
        // Point on the centre line: L * n + t * (c, s); clip t to the cell's slabs.
        double t0 = -1e300, t1 = 1e300;
        const double px = -s * L, py = c * L;
        if (c != 0.0) {
          double a = (cx - px) / c, b = (cx + 1 - px) / c;
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        } else if (px < cx || px > cx + 1) {
          continue;
        }
        if (s != 0.0) {
          double a = (cy - py) / s, b = (cy + 1 - py) / s;
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        } else if (py < cy || py > cy + 1) {
          continue;
        }
        if (t0 <= t1) {
          raw.push_back(
              {static_cast<std::uint32_t>(i), static_cast<float>(t0), static_cast<float>(t1)});
        }
      }
    }
  }
  std::sort(raw.begin(), raw.end(), [](const StripRun& a, const StripRun& b) {
    return a.strip != b.strip ? a.strip < b.strip : a.in < b.in;
  });
  const auto first_strip = static_cast<std::uint32_t>(strip_begin_.size() - 1);
  std::size_t r = 0;
  for (std::uint32_t i = 0; i < strips; ++i) {
    for (; r < raw.size() && raw[r].strip == i; ++r) {
      // Merge runs that touch or overlap (adjacent cells share a boundary).
      if (runs_.size() > strip_begin_.back() && raw[r].in <= runs_.back().out + 1e-4f) {
        runs_.back().out = std::max(runs_.back().out, raw[r].out);
      } else {
        runs_.push_back({raw[r].in, raw[r].out});
      }
    }
    strip_begin_.push_back(static_cast<std::uint32_t>(runs_.size()));
  }
  orientations_.push_back({c, s, l_min, first_strip, strips});
}

std::uint32_t StripTableRayCaster::HeadingIndex(double local_angle) const {
  // orientations is a power of two, so the mask is the modulo 2K (also for negative values).
  const auto heading = static_cast<std::int64_t>(std::floor(local_angle * heading_scale_ + 0.5));
  return static_cast<std::uint32_t>(heading &
                                    (2 * static_cast<std::int64_t>(params_.orientations) - 1));
}

double StripTableRayCaster::RangeAtHeading(Vec2 o, std::uint32_t heading, double max_range) const {
  const auto k = static_cast<std::uint32_t>(params_.orientations);
  const bool forward = heading < k;
  const Orientation& ori = orientations_[forward ? heading : heading - k];
  const double l = -ori.sin_phi * o.x + ori.cos_phi * o.y;
  const double strip_f = std::floor((l - ori.l_min) * inv_strip_width_);
  if (strip_f < 0.0 || strip_f >= ori.strips) return kNoReturn;
  const std::uint32_t strip = ori.first_strip + static_cast<std::uint32_t>(strip_f);
  const Run* begin = runs_.data() + strip_begin_[strip];
  const Run* end = runs_.data() + strip_begin_[strip + 1];
  const auto s = static_cast<float>(ori.cos_phi * o.x + ori.sin_phi * o.y);
  double cells;
  if (forward) {
    const Run* it = std::partition_point(begin, end, [s](const Run& r) { return r.out < s; });
    if (it == end) return kNoReturn;
    cells = it->in <= s ? 0.0 : static_cast<double>(it->in - s);
  } else {
    const Run* it = std::partition_point(begin, end, [s](const Run& r) { return r.in <= s; });
    if (it == begin) return kNoReturn;
    --it;
    cells = it->out >= s ? 0.0 : static_cast<double>(s - it->out);
  }
  const double range = cells * resolution_;
  return range <= max_range ? range : kNoReturn;
}

double StripTableRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  return RangeAtHeading(frame_.ToCells(origin), HeadingIndex(frame_.ToLocalAngle(angle)),
                        max_range);
}

std::vector<double> StripTableRayCaster::ScanBatch(const std::vector<Pose2>& sensor_poses,
                                                   const BeamFan& fan) const {
  // Three sequential passes so that the table reads of many rays are in flight at once (the
  // tables are larger than the caches; a lone ray waits for two dependent misses).
  constexpr std::size_t kAhead = 16;
  constexpr std::uint32_t kOutside = 0xffffffffu;
  const std::size_t beams = static_cast<std::size_t>(std::max(fan.count, 0));
  const std::size_t rays = sensor_poses.size() * beams;
  const auto k = static_cast<std::uint32_t>(params_.orientations);
  std::vector<std::uint32_t> strip(rays);
  std::vector<float> along(rays);
  std::vector<std::uint8_t> forward(rays);
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    const Vec2 o = frame_.ToCells(sensor_poses[i].Translation());
    for (std::size_t j = 0; j < beams; ++j) {
      // Same arithmetic as RayCaster::Scan, so batch and single-ray results are identical.
      const double a =
          sensor_poses[i].theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
      const std::uint32_t h = HeadingIndex(frame_.ToLocalAngle(a));
      const std::size_t r = i * beams + j;
      forward[r] = h < k ? 1 : 0;
      const Orientation& ori = orientations_[h < k ? h : h - k];
      const double l = -ori.sin_phi * o.x + ori.cos_phi * o.y;
      const double strip_f = std::floor((l - ori.l_min) * inv_strip_width_);
      strip[r] = strip_f < 0.0 || strip_f >= ori.strips
                     ? kOutside
                     : ori.first_strip + static_cast<std::uint32_t>(strip_f);
      along[r] = static_cast<float>(ori.cos_phi * o.x + ori.sin_phi * o.y);
    }
  }
  std::vector<std::uint32_t> first(rays), last(rays);
  for (std::size_t r = 0; r < rays; ++r) {
    if (r + kAhead < rays && strip[r + kAhead] != kOutside) {
      __builtin_prefetch(&strip_begin_[strip[r + kAhead]]);
    }
    first[r] = strip[r] == kOutside ? 0 : strip_begin_[strip[r]];
    last[r] = strip[r] == kOutside ? 0 : strip_begin_[strip[r] + 1];
  }
  std::vector<double> out(rays);
  for (std::size_t r = 0; r < rays; ++r) {
    if (r + kAhead < rays) __builtin_prefetch(&runs_[first[r + kAhead]]);
    const Run* begin = runs_.data() + first[r];
    const Run* end = runs_.data() + last[r];
    const float s = along[r];
    // Runs are sorted and disjoint: counting beats a binary search on these short lists.
    std::ptrdiff_t behind = 0, started = 0;
    for (const Run* x = begin; x != end; ++x) {
      behind += x->out < s;
      started += x->in <= s;
    }
    double cells = -1.0;
    if (forward[r]) {
      const Run* it = begin + behind;
      if (it != end) cells = it->in <= s ? 0.0 : static_cast<double>(it->in - s);
    } else {
      const Run* it = begin + started;
      if (it != begin) cells = (it - 1)->out >= s ? 0.0 : static_cast<double>(s - (it - 1)->out);
    }
    const double range = cells * resolution_;
    out[r] = cells >= 0.0 && range <= fan.max_range ? range : kNoReturn;
  }
  return out;
}

std::size_t StripTableRayCaster::MemoryBytes() const {
  return runs_.size() * sizeof(Run) + strip_begin_.size() * sizeof(std::uint32_t) +
         orientations_.size() * sizeof(Orientation);
}

}  // namespace dsloc
