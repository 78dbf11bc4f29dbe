// The error of the published pose over a run or a replay, and its check.
// Source: Lee & Chung (2006) Fig. 3 set 7 (P16); scenarios/README.md (`published_error`).
#include "scenarios/published_error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/petri/localization_net.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

bool HoldsP16(const UpdateRecord& u) {
  return std::find(u.marking.begin(), u.marking.end(), net_place::kFromLocalizer) !=
         u.marking.end();
}

bool InGrace(double t, const std::vector<double>& kidnap_times, double grace) {
  return std::any_of(kidnap_times.begin(), kidnap_times.end(),
                     [&](double k) { return t >= k && t - k < grace; });
}

}  // namespace

PublishedErrorFigures MeasurePublishedError(const std::vector<UpdateRecord>& records,
                                            const PublishedErrorBounds& bounds,
                                            const std::vector<double>& kidnap_times) {
  PublishedErrorFigures f;
  bool was_p16 = false;
  for (const UpdateRecord& u : records) {
    const bool p16 = HoldsP16(u) && u.position_error.has_value();
    if (was_p16 && !p16) ++f.p16_left_count;
    was_p16 = p16;
    if (!p16) continue;
    if (InGrace(u.time, kidnap_times, bounds.grace_after_kidnap)) {
      ++f.grace_scans;
      continue;
    }
    ++f.published_scans;
    const double error = *u.position_error;
    const double angle = std::abs(u.position_angle_error.value_or(0.0)) * 180.0 / std::numbers::pi;
    if (!f.worst_error_m || error > *f.worst_error_m) {
      f.worst_error_m = error;
      f.worst_error_at_s = u.time;
    }
    f.worst_angle_deg = std::max(f.worst_angle_deg.value_or(angle), angle);
    const bool wrong = !(error < bounds.max_below) || !(angle < bounds.max_angle_below_deg);
    if (wrong) {
      ++f.wrong_published_scans;
      if (!f.first_wrong_s) f.first_wrong_s = u.time;
    } else if (!f.first_correct_s) {
      f.first_correct_s = u.time;
    }
  }
  return f;
}

ExpectationResult CheckPublishedError(const PublishedErrorFigures& f,
                                      const PublishedErrorBounds& bounds) {
  ExpectationResult r;
  r.name = "published pose error < " + FormatFixed(bounds.max_below) + " m and < " +
           FormatFixed(bounds.max_angle_below_deg, 1) + " deg";
  r.pass = f.wrong_published_scans == 0;
  if (!r.pass) r.failed_at_s = f.first_wrong_s;
  const std::string grace = f.grace_scans == 0 ? ""
                                               : ", " + std::to_string(f.grace_scans) + " within " +
                                                     FormatFixed(bounds.grace_after_kidnap, 1) +
                                                     " s after a kidnap not judged";
  if (f.published_scans == 0) {
    r.detail = "no published scan" + grace;
    return r;
  }
  r.detail = std::to_string(f.wrong_published_scans) + " of " + std::to_string(f.published_scans) +
             " published scans wrong; worst " + FormatFixed(*f.worst_error_m, 3) + " m (at " +
             FormatFixed(*f.worst_error_at_s) + " s) and " + FormatFixed(*f.worst_angle_deg, 1) +
             " deg" + grace;
  return r;
}

std::string DescribePublishedError(const PublishedErrorFigures& f) {
  std::string s = "published (P16) " + std::to_string(f.published_scans) + " scans, " +
                  std::to_string(f.wrong_published_scans) + " wrong";
  if (f.worst_error_m) {
    s += ", worst " + FormatFixed(*f.worst_error_m, 3) + " m / " +
         FormatFixed(*f.worst_angle_deg, 1) + " deg";
  }
  s += ", first correct " + (f.first_correct_s ? FormatFixed(*f.first_correct_s) + " s" : "never") +
       ", P16 left " + std::to_string(f.p16_left_count) + " times";
  if (f.grace_scans) {
    s += ", " + std::to_string(f.grace_scans) + (f.grace_scans == 1 ? " scan" : " scans") +
         " after a kidnap not judged";
  }
  return s;
}

void AddPublishedErrorJson(const PublishedErrorFigures& f, Json& j) {
  const auto opt = [](const std::optional<double>& v, int digits) {
    return v ? JsonFixed(*v, digits) : Json(nullptr);
  };
  j["published_scans"] = f.published_scans;
  j["wrong_published_scans"] = f.wrong_published_scans;
  j["worst_published_error_m"] = opt(f.worst_error_m, 4);
  j["worst_published_angle_deg"] = opt(f.worst_angle_deg, 2);
  j["first_correct_publication_s"] = opt(f.first_correct_s, 3);
  j["p16_left_count"] = f.p16_left_count;
}

}  // namespace dsloc
