// The status measures that feed the localization Petri net.
// Source: Lee & Chung (2006) Sec. III-B..E, eq. (5)-(7).
#include "core/status/status_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dsloc {
namespace {

// Relative range errors of the usable beams.
std::vector<double> RelativeErrors(const LaserScan& scan, const std::vector<double>& ref) {
  std::vector<double> out;
  const std::size_t n = std::min(scan.ranges.size(), ref.size());
  for (std::size_t j = 0; j < n; ++j) {
    if (const auto e = RelativeRangeError(scan, ref, j)) out.push_back(*e);
  }
  return out;
}

}  // namespace

double ReliabilityPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction) {
  const std::vector<double> e = RelativeErrors(scan, ref);
  if (e.empty()) return 0.0;
  std::size_t good = 0;
  for (double x : e) good += x < fraction ? 1 : 0;
  return 100.0 * static_cast<double>(good) / static_cast<double>(e.size());
}

double CorruptionPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction) {
  const std::vector<double> e = RelativeErrors(scan, ref);
  if (e.empty()) return 0.0;
  std::size_t bad = 0;
  for (double x : e) bad += x > fraction ? 1 : 0;
  return 100.0 * static_cast<double>(bad) / static_cast<double>(e.size());
}

bool IsPolygonal(bool has_feature_map, const std::vector<ScanLine>& lines,
                 double angular_resolution_deg, const HoughParams& p) {
  if (!has_feature_map) return false;
  for (const ScanLine& l : lines) {
    if (PassesVoteTest(l, angular_resolution_deg, p) &&
        PassesLengthTest(l, angular_resolution_deg, p)) {
      return true;
    }
  }
  return false;
}

StatusReport EvaluateStatus(double variance_m2, double reliability_percent,
                            double corruption_percent, bool polygonal, const StatusThresholds& t) {
  return {variance_m2,
          reliability_percent,
          corruption_percent,
          polygonal,
          variance_m2 > t.variance_m2,
          reliability_percent >= t.reliability_percent,
          corruption_percent > t.corruption_percent};
}

std::optional<double> RelativeRangeError(const LaserScan& scan, const std::vector<double>& ref,
                                         std::size_t j) {
  const double z = scan.ranges[j];
  const bool no_return = z == kNoReturn;
  if (!no_return && !scan.IsValid(j)) return std::nullopt;
  const double zz = no_return ? scan.range_max : z;
  const double rr = std::min(ref[j], scan.range_max);
  return std::abs(zz - rr) / std::max(rr, 1e-9);
}

LaserScan InformativeBeams(const LaserScan& scan, const std::vector<double>& ref) {
  LaserScan out = scan;
  for (std::size_t j = 0; j < out.ranges.size() && j < ref.size(); ++j) {
    const bool no_reading = !std::isfinite(out.ranges[j]) || out.ranges[j] > out.range_max;
    const bool no_reference = !std::isfinite(ref[j]) || ref[j] > out.range_max;
    if (no_reading && no_reference && !std::isnan(out.ranges[j])) {
      out.ranges[j] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return out;
}

int UsableBeams(const LaserScan& scan) {
  int n = 0;
  for (std::size_t j = 0; j < scan.ranges.size(); ++j) {
    n += scan.ranges[j] == kNoReturn || scan.IsValid(j) ? 1 : 0;
  }
  return n;
}

double LongerPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction) {
  int usable = 0, longer = 0;
  for (std::size_t j = 0; j < scan.ranges.size() && j < ref.size(); ++j) {
    const double r = scan.ranges[j];
    if (std::isnan(r) || (std::isfinite(r) && r < scan.range_min)) continue;
    const double measured = std::isfinite(r) ? std::min(r, scan.range_max) : scan.range_max;
    const double expected =
        std::isfinite(ref[j]) ? std::min(ref[j], scan.range_max) : scan.range_max;
    ++usable;
    if (measured > expected * (1.0 + fraction)) ++longer;
  }
  return usable > 0 ? 100.0 * longer / usable : 0.0;
}

}  // namespace dsloc
