// The status measures that feed the localization Petri net: v(s), reliability, corruption ratio,
// the polygonal test, and dsloc's longer-beam share. Source: Lee & Chung (2006) Sec. III-B..E.
#pragma once

#include <optional>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/features/scan_lines.h"

namespace dsloc {

struct StatusThresholds {
  double variance_m2 = 30.0;           // eq. (7): 30,000,000 mm^2; above -> global positioning
  double reliability_percent = 50.0;   // at or above -> reliable
  double corruption_percent = 50.0;    // above -> dynamic environment
  double range_error_fraction = 0.10;  // "10 % range error"
};

// Range error of beam j as a fraction of the reference range. A no-return reading or reference is
// compared as range_max; invalid readings (NaN, below range_min) are not sensor elements here.
// |reading - reference| / reference for beam j, both capped at range_max (a no-return reading
// compared as range_max); nullopt for an invalid reading (NaN, below range_min).
std::optional<double> RelativeRangeError(const LaserScan& scan, const std::vector<double>& ref,
                                         std::size_t j);
// Percent of the usable beams whose error is < fraction (reliability, Sec. III-D), computed with
// the reference ranges of the best sample.
double ReliabilityPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction);
// Percent of the usable beams whose error is > fraction (corruption ratio, Sec. III-E), computed
// with the reference ranges of the dead-reckoning pose.
double CorruptionPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction);

// Sec. III-B: polygonal when a feature map exists and some scan line passes eq. (5) and (6).
bool IsPolygonal(bool has_feature_map, const std::vector<ScanLine>& lines,
                 double angular_resolution_deg, const HoughParams& p);

struct StatusReport {
  double variance_m2 = 0.0;
  double reliability_percent = 0.0;
  double corruption_percent = 0.0;
  bool polygonal = false;
  bool global = true;     // t6 Glo (else t5 Loc)
  bool reliable = false;  // t7 Rel (else t8 Nrel)
  bool dynamic = false;   // t4 DE (else t3 SE)
};

// The situation of eq. (7) and Sec. III-D/E: global if v(s) > t.variance_m2, reliable if
// reliability >= t.reliability_percent, dynamic if corruption > t.corruption_percent. A NaN
// measure (not known yet) compares false: not global, not reliable, static.
StatusReport EvaluateStatus(double variance_m2, double reliability_percent,
                            double corruption_percent, bool polygonal, const StatusThresholds& t);

// The scan with every beam blanked (NaN: not a sensor element) where neither the reading nor the
// reference has a return within range_max: such a pair agrees whatever the pose, so it says
// nothing about reliability or corruption.
LaserScan InformativeBeams(const LaserScan& scan, const std::vector<double>& ref);

// Beams that are sensor elements: a valid reading or no return (not NaN, not below range_min).
int UsableBeams(const LaserScan& scan);

// Percent of the usable beams that read more than `fraction` longer than the reference (no
// return compared as range_max). Unmodelled obstacles cannot cause these (dsloc's lost test).
double LongerPercent(const LaserScan& scan, const std::vector<double>& ref, double fraction);

}  // namespace dsloc
