// Whether a CARMEN log's timestamps can order its messages, and message order when they cannot.
// Source: CARMEN logger formats (one timestamp per message, seconds).
#include <algorithm>
#include <set>

#include "core/io/carmen_log_parts.h"

namespace dsloc::carmen_detail {
namespace {

// Scans are usable when at most 1 % of consecutive pairs do not move forward in time; odometry
// when at least half of its times are distinct and at most 10 % of consecutive pairs go back
// (raw wheel odometry is logged in bursts and with jitter).
constexpr double kMaxScanDisorder = 0.01;
constexpr double kMinOdometryDistinct = 0.5;
constexpr double kMaxOdometryBackwards = 0.1;

int Distinct(const std::vector<double>& t) {
  return static_cast<int>(std::set(t.begin(), t.end()).size());
}

// Why `t` (n times, `distinct` of them, `back` steps back, `ties` steps in place) cannot order.
std::string Why(const std::vector<double>& t, int distinct, int back, int ties,
                const std::string& what) {
  const std::string n = std::to_string(t.size()) + " " + what;
  if (distinct == 1) {
    return t.front() == 0.0 ? "all " + n + " at time 0"
                            : "all " + n + " at one time " + Num(t.front());
  }
  if (ties >= back) {
    return "too coarse to order them: " + std::to_string(distinct) + " distinct times for " + n;
  }
  return "not increasing: " + std::to_string(back) + " of " + n + " earlier than the one before";
}

}  // namespace

CarmenTimestampReport CheckTimestamps(const std::vector<double>& scans,
                                      const std::vector<double>& odometry) {
  CarmenTimestampReport r;
  int scan_ties = 0, scan_back = 0, odo_ties = 0;
  for (std::size_t i = 1; i < scans.size(); ++i) {
    scan_ties += scans[i] == scans[i - 1];
    scan_back += scans[i] < scans[i - 1];
  }
  for (std::size_t i = 1; i < odometry.size(); ++i) {
    odo_ties += odometry[i] == odometry[i - 1];
    r.odometry_backwards += odometry[i] < odometry[i - 1];
  }
  r.scans_not_increasing = scan_ties + scan_back;
  r.distinct_scan_times = Distinct(scans);
  r.distinct_odometry_times = Distinct(odometry);
  std::vector<std::string> why;
  if (scans.size() >= 2 &&
      r.scans_not_increasing > kMaxScanDisorder * static_cast<double>(scans.size() - 1)) {
    why.push_back("scans " + Why(scans, r.distinct_scan_times, scan_back, scan_ties, "scans"));
  }
  if (odometry.size() >= 2 &&
      (r.distinct_odometry_times < kMinOdometryDistinct * static_cast<double>(odometry.size()) ||
       r.odometry_backwards > kMaxOdometryBackwards * static_cast<double>(odometry.size() - 1))) {
    why.push_back("odometry " + Why(odometry, r.distinct_odometry_times, r.odometry_backwards,
                                    odo_ties, "odometry messages"));
  }
  r.usable = why.empty();
  if (r.usable) {
    r.decision = "timestamps used: " + std::to_string(r.distinct_scan_times) + " distinct for " +
                 std::to_string(scans.size()) + " scans, " +
                 std::to_string(r.scans_not_increasing) + " not later than the one before; " +
                 std::to_string(r.distinct_odometry_times) + " distinct for " +
                 std::to_string(odometry.size()) + " odometry messages, " +
                 std::to_string(r.odometry_backwards) + " going back (odometry sorted by time)";
  } else {
    r.decision = "timestamps unusable (";
    for (std::size_t i = 0; i < why.size(); ++i) r.decision += (i ? "; " : "") + why[i];
    r.decision +=
        "): replaced by message order, scan k at time k, each scan with the odometry logged "
        "before it";
  }
  return r;
}

std::vector<double> OdometryOrderTimes(const std::vector<int>& scans_before) {
  std::vector<double> t(scans_before.size());
  std::size_t i = 0;
  while (i < scans_before.size()) {
    std::size_t j = i;  // [i, j): the odometry between the same two scans
    while (j < scans_before.size() && scans_before[j] == scans_before[i]) ++j;
    const double gap = static_cast<double>(j - i);
    for (std::size_t k = i; k < j; ++k) {
      // Before scan `s` (s scans before it): in (s - 1, s], the last exactly at s.
      t[k] = static_cast<double>(scans_before[i]) - 1.0 + static_cast<double>(k - i + 1) / gap;
    }
    i = j;
  }
  return t;
}

}  // namespace dsloc::carmen_detail
