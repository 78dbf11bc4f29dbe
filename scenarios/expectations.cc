// Scenario expectations: the de-duplicated marking timeline and the checker (reading them is
// expectations_reader.cc). Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/expectations.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/petri/localization_net.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

bool Contains(const std::vector<std::string>& marking, const std::vector<std::string>& places) {
  return std::all_of(places.begin(), places.end(), [&](const std::string& p) {
    return std::find(marking.begin(), marking.end(), p) != marking.end();
  });
}

}  // namespace

std::string FormatMarking(const std::vector<std::string>& marking) {
  std::string s = "[";
  for (std::size_t i = 0; i < marking.size(); ++i) s += (i ? "," : "") + marking[i];
  return s + "]";
}

double MaxPositionError(const std::vector<UpdateRecord>& records, double from, double until) {
  double worst = 0.0;
  for (const UpdateRecord& u : records) {
    if (u.time >= from && u.time <= until && u.position_error) {
      worst = std::max(worst, *u.position_error);
    }
  }
  return worst;
}

std::vector<TimelineEntry> Timeline(const std::vector<UpdateRecord>& records) {
  std::vector<TimelineEntry> out;
  for (const UpdateRecord& r : records) {
    if (out.empty() || out.back().marking != r.marking) out.push_back({r.time, r.marking});
  }
  return out;
}

std::vector<ExpectationResult> CheckExpectations(const Expectations& e,
                                                 const std::vector<UpdateRecord>& records) {
  std::vector<ExpectationResult> out;
  if (!e.markings.empty()) {
    // Greedy in-order matching over the de-duplicated timeline: each expected marking matches the
    // first later entry that contains its places and starts inside its window.
    const auto timeline = Timeline(records);
    ExpectationResult r{"marking sequence", true, ""};
    std::size_t at = 0;
    std::string matched;
    for (std::size_t k = 0; k < e.markings.size(); ++k) {
      const MarkingExpectation& x = e.markings[k];
      std::size_t found = timeline.size();
      for (std::size_t i = at; i < timeline.size(); ++i) {
        if (timeline[i].time >= x.from && timeline[i].time <= x.until &&
            Contains(timeline[i].marking, x.places)) {
          found = i;
          break;
        }
      }
      if (found == timeline.size()) {
        r.pass = false;
        r.detail = "expected " + FormatMarking(x.places) + " (" + x.where + ") after " +
                   (matched.empty() ? "the start" : matched) + ", never seen";
        if (x.until < 1e17) r.failed_at_s = x.until;
        break;
      }
      matched = FormatMarking(timeline[found].marking) + " at " +
                FormatFixed(timeline[found].time) + " s";
      if (x.stay) {
        for (std::size_t i = found; i < timeline.size(); ++i) {
          if (!Contains(timeline[i].marking, x.places)) {
            r.pass = false;
            r.detail = FormatMarking(x.places) + " reached at " +
                       FormatFixed(timeline[found].time) + " s but left at " +
                       FormatFixed(timeline[i].time) + " s for " +
                       FormatMarking(timeline[i].marking);
            r.failed_at_s = timeline[i].time;
            break;
          }
        }
        if (!r.pass) break;
      }
      at = found + 1;
    }
    if (r.pass) r.detail = std::to_string(e.markings.size()) + " markings in order";
    out.push_back(r);
  }
  for (const MarkingExpectation& x : e.throughout) {
    ExpectationResult r{FormatMarking(x.places) + " throughout [" + FormatFixed(x.from) + ", " +
                            FormatFixed(x.until) + "] s",
                        true, ""};
    int inside = 0;
    for (const UpdateRecord& u : records) {
      if (u.time < x.from || u.time > x.until) continue;
      ++inside;
      if (!Contains(u.marking, x.places)) {
        r.pass = false;
        r.detail = "left at " + FormatFixed(u.time) + " s for " + FormatMarking(u.marking);
        r.failed_at_s = u.time;
        break;
      }
    }
    if (r.pass && inside == 0) {
      r.pass = false;
      r.detail = "no update in the window";
      r.failed_at_s = x.until;
    }
    if (r.pass) r.detail = "held on " + std::to_string(inside) + " updates";
    out.push_back(r);
  }
  if (!e.never.empty()) {
    ExpectationResult r{"never " + FormatMarking(e.never), true, ""};
    int hits = 0;
    for (const UpdateRecord& u : records) {
      for (const std::string& p : e.never) {
        if (std::find(u.marking.begin(), u.marking.end(), p) == u.marking.end()) continue;
        if (hits++ == 0) {
          r.detail = p + " at " + FormatFixed(u.time) + " s in " + FormatMarking(u.marking);
          r.failed_at_s = u.time;
        }
        break;
      }
    }
    r.pass = hits == 0;
    r.detail = r.pass ? "none in " + std::to_string(records.size()) + " updates"
                      : r.detail + ", " + std::to_string(hits) + " updates in all";
    out.push_back(r);
  }
  const UpdateRecord* last = records.empty() ? nullptr : &records.back();
  if (e.final_error_below) {
    ExpectationResult r{"final position error < " + FormatFixed(*e.final_error_below) + " m", false,
                        ""};
    if (last && last->position_error) {
      r.pass = *last->position_error < *e.final_error_below;
      r.detail = "was " + FormatFixed(*last->position_error, 3) + " m";
    } else {
      r.detail = "no published position at the end";
    }
    out.push_back(r);
  }
  if (e.final_angle_below_deg) {
    ExpectationResult r{"final heading error < " + FormatFixed(*e.final_angle_below_deg) + " deg",
                        false, ""};
    if (last && last->position_angle_error) {
      const double deg = *last->position_angle_error * 180.0 / std::numbers::pi;
      r.pass = deg < *e.final_angle_below_deg;
      r.detail = "was " + FormatFixed(deg) + " deg";
    } else {
      r.detail = "no published position at the end";
    }
    out.push_back(r);
  }
  if (e.max_error_below) {
    ExpectationResult r{"max position error < " + FormatFixed(*e.max_error_below) + " m", true, ""};
    double worst = 0.0;
    int unknown = 0;
    std::optional<double> first_bad;
    for (const UpdateRecord& u : records) {
      if (u.time < e.error_from || u.time > e.error_until) continue;
      const bool bad = !u.position_error || !(*u.position_error < *e.max_error_below);
      if (bad && !first_bad) first_bad = u.time;
      if (!u.position_error) {
        ++unknown;
        continue;
      }
      worst = std::max(worst, *u.position_error);
    }
    r.pass = worst < *e.max_error_below && unknown == 0;
    if (!r.pass) r.failed_at_s = first_bad;
    r.detail = "max " + FormatFixed(worst, 3) + " m" +
               (unknown ? ", position unknown in " + std::to_string(unknown) + " updates" : "");
    out.push_back(r);
  }
  if (e.converge_before) {
    ExpectationResult r{"first P16 before " + FormatFixed(*e.converge_before) + " s", false, ""};
    r.detail = "never in P16";
    r.failed_at_s = *e.converge_before;  // when the run is still not in P16 by then
    for (const UpdateRecord& u : records) {
      if (std::find(u.marking.begin(), u.marking.end(), net_place::kFromLocalizer) !=
          u.marking.end()) {
        r.pass = u.time < *e.converge_before;
        r.detail = "at " + FormatFixed(u.time) + " s";
        if (r.pass) r.failed_at_s.reset();
        break;
      }
    }
    out.push_back(r);
  }
  for (const MeasureExpectation& x : e.measures) {
    double lo = 1e300, hi = -1e300;
    // A bound that one update can break (max below, min above): its first breach.
    std::optional<double> first_breach;
    for (const UpdateRecord& u : records) {
      if (u.time < x.from || u.time > x.until) continue;
      const double v = x.measure == "corruption_percent"    ? u.corruption_percent
                       : x.measure == "reliability_percent" ? u.reliability_percent
                                                            : u.variance_m2;
      if (!std::isfinite(v)) continue;  // e.g. no corruption ratio while the position is unknown
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      const bool breach =
          (x.max_below && !(v < *x.max_below)) || (x.min_above && !(v > *x.min_above));
      if (breach && !first_breach) first_breach = u.time;
    }
    ExpectationResult r{x.measure, true, ""};
    std::string want;
    if (x.max_above) {
      r.pass = r.pass && hi > *x.max_above;
      want += " max > " + FormatFixed(*x.max_above);
    }
    if (x.max_below) {
      r.pass = r.pass && hi < *x.max_below;
      want += " max < " + FormatFixed(*x.max_below);
    }
    if (x.min_above) {
      r.pass = r.pass && lo > *x.min_above;
      want += " min > " + FormatFixed(*x.min_above);
    }
    if (x.min_below) {
      r.pass = r.pass && lo < *x.min_below;
      want += " min < " + FormatFixed(*x.min_below);
    }
    r.name += want;
    r.detail =
        hi < lo ? "no update in the window" : "min " + FormatFixed(lo) + ", max " + FormatFixed(hi);
    if (hi < lo) r.pass = false;
    // A bound that needs something to happen (max above, min below) fails at the window's end.
    if (!r.pass) {
      r.failed_at_s = first_breach;
      if (!r.failed_at_s && x.until < 1e17) r.failed_at_s = x.until;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace dsloc
