// The CARMEN front laser's fan and maximum range, checked against the beam count and readings.
// Source: CARMEN laser PARAMs (laser_front_laser_fov/resolution in degrees, robot_front_laser_max
// in metres); a SICK LMS spans 180 degrees at 1, 0.5 or 0.25 degrees.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "core/io/carmen_log_parts.h"
#include "core/io/input_error.h"

namespace dsloc::carmen_detail {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The fan spanned by `beams` at `resolution`: between the first and last beam for an odd count
// (the fan's both ends measured), the beam count times the resolution for an even count.
double Span(int beams, double resolution) {
  return resolution * static_cast<double>(beams % 2 == 1 ? beams - 1 : beams);
}

// Two fields of view (deg) agree within half a degree or 1 %.
bool Agree(double a, double b) { return std::abs(a - b) <= std::max(0.5, 0.01 * std::abs(b)); }

std::string Where(const std::string& name, const ParamLine& p) {
  return name + ":" + std::to_string(p.line);
}

std::string Param(const char* key, const ParamLine& p) {
  return "PARAM " + std::string(key) + " " + p.value + " (line " + std::to_string(p.line) + ")";
}

double ParamNumber(const char* key, const ParamLine& p, const std::string& name) {
  double v = 0.0;
  if (!ParseNumber(p.value, v) || !std::isfinite(v)) {
    throw InputError(Where(name, p) + ": PARAM " + key + " is not a number: '" + p.value + "'");
  }
  return v;
}

}  // namespace

bool ParseNumber(const std::string& s, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || std::isnan(v)) return false;
  // ERANGE on underflow still gives the nearest (subnormal or zero) value: a number.
  return !(errno == ERANGE && std::isinf(v));
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

Fan ResolveFan(int beams, const Params& params, const CarmenReadOptions& o, const std::string& name,
               CarmenReadReport& report) {
  const auto fov_it = params.find(kFovParam);
  const auto res_it = params.find(kResolutionParam);
  const ParamLine* fov_p = fov_it == params.end() ? nullptr : &fov_it->second;
  const ParamLine* res_p = res_it == params.end() ? nullptr : &res_it->second;
  const int gaps = beams % 2 == 1 ? beams - 1 : beams;
  std::optional<double> res;  // deg
  if (res_p) {
    const double r = ParamNumber(kResolutionParam, *res_p, name);
    if (!(r > 0.0)) {
      throw InputError(Where(name, *res_p) + ": PARAM " + kResolutionParam +
                       ": expected an angle > 0 deg, got '" + res_p->value + "'");
    }
    res = r;
  }
  CarmenLaserGeometry g;
  g.beams = beams;
  std::string how;
  if (o.fov) {
    g.fov_deg = *o.fov * kDegPerRad;
    how = "--fov " + Num(g.fov_deg) + " deg";
    if (fov_p) {
      report.overrides.push_back(
          {"field of view", Param(kFovParam, *fov_p), Num(g.fov_deg) + " deg (--fov)"});
    }
    if (res && !Agree(Span(beams, *res), g.fov_deg)) {
      report.warnings.push_back(Param(kResolutionParam, *res_p) + " disagrees with " + how +
                                " for " + std::to_string(beams) + " beams: resolution from " + how);
      report.overrides.push_back({"angular resolution", Param(kResolutionParam, *res_p),
                                  Num(g.fov_deg / gaps) + " deg (--fov)"});
      res.reset();
    }
  } else if (fov_p) {
    const double v = ParamNumber(kFovParam, *fov_p, name);
    if (!(v > 0.0) || v > 360.0) {
      throw InputError(Where(name, *fov_p) + ": PARAM " + kFovParam +
                       ": expected a field of view in (0, 360] deg (or up to 2 pi rad), got '" +
                       fov_p->value + "'");
    }
    const bool may_be_radians = v <= kTwoPi + 1e-6;
    const double as_rad = v * kDegPerRad;
    bool radians = false;
    if (res) {
      const double span = Span(beams, *res);
      if (Agree(span, v)) {
        g.fov_deg = v;
      } else if (may_be_radians && Agree(span, as_rad)) {
        radians = true;
      } else {
        throw InputError(Where(name, *fov_p) + ": PARAM " + kFovParam + " " + fov_p->value +
                         " disagrees with " + std::to_string(beams) + " beams at " +
                         Param(kResolutionParam, *res_p) + ", which span " + Num(span) +
                         " deg (read as " + Num(v) + " deg" +
                         (may_be_radians ? " or " + Num(as_rad) + " deg from radians" : "") +
                         "); give --fov DEG to decide");
      }
    } else {
      radians = may_be_radians;
      g.fov_deg = v;
    }
    how = Param(kFovParam, *fov_p);
    if (radians) {
      g.fov_deg = as_rad;
      how += " read as radians = " + Num(as_rad) + " deg";
      report.warnings.push_back(Param(kFovParam, *fov_p) + " read as radians (" + Num(as_rad) +
                                " deg): " +
                                (res ? std::to_string(beams) + " beams at " + Num(*res) +
                                           " deg span " + Num(Span(beams, *res)) + " deg"
                                     : "a fan of " + Num(v) + " deg is not a scanning laser's"));
      report.overrides.push_back(
          {"field of view", Param(kFovParam, *fov_p), Num(as_rad) + " deg (read as radians)"});
    }
  } else if (res) {
    g.fov_deg = Span(beams, *res);
    how = std::to_string(beams) + " beams at " + Param(kResolutionParam, *res_p);
    if (g.fov_deg > 360.0) {
      throw InputError(Where(name, *res_p) + ": PARAM " + kResolutionParam + " " + res_p->value +
                       ": " + std::to_string(beams) + " beams at " + res_p->value + " deg span " +
                       Num(g.fov_deg) +
                       " deg, more than a full turn (expected degrees); give --fov DEG");
    }
  } else {
    g.fov_deg = o.default_fov * kDegPerRad;
    how = "default " + Num(g.fov_deg) + " deg (no PARAM " + kFovParam + " or " + kResolutionParam +
          ")";
  }
  g.resolution_deg = res ? *res : g.fov_deg / std::max(gaps, 1);
  if (beams == 1 && !res) g.resolution_deg = 0.0;
  g.decision = Num(g.fov_deg) + " deg field of view from " + how + ", " + Num(g.resolution_deg) +
               " deg between beams";
  report.laser.push_back(g);
  return {-0.5 * g.fov_deg / kDegPerRad, g.resolution_deg / kDegPerRad};
}

CarmenRangeReport ResolveRange(const std::vector<const std::vector<double>*>& readings,
                               const Params& params, const CarmenReadOptions& o,
                               const std::string& name, CarmenReadReport& report) {
  CarmenRangeReport r;
  for (const std::vector<double>* scan : readings) {
    for (double v : *scan) {
      ++r.readings;
      if (v > r.largest_reading_m) {
        r.largest_reading_m = v;
        r.largest_reading_count = 0;
      }
      if (v == r.largest_reading_m) ++r.largest_reading_count;
    }
  }
  const auto it = params.find(kRangeParam);
  const ParamLine* p = it == params.end() ? nullptr : &it->second;
  if (p) {
    const double v = ParamNumber(kRangeParam, *p, name);
    if (!(v > 0.0)) {
      throw InputError(Where(name, *p) + ": PARAM " + kRangeParam +
                       ": expected a range > 0 m, got '" + p->value + "'");
    }
    r.param_m = v;
    for (const std::vector<double>* scan : readings) {
      r.readings_above_param += static_cast<int>(
          std::count_if(scan->begin(), scan->end(), [v](double x) { return x > v; }));
    }
  }
  const std::string above = p ? Param(kRangeParam, *p) + " is below " +
                                    std::to_string(r.readings_above_param) + " of the " +
                                    std::to_string(r.readings) + " readings (up to " +
                                    Num(r.largest_reading_m) + " m)"
                              : "";
  if (o.range_max) {
    r.range_max_m = *o.range_max;
    r.source = "--max-range";
    r.decision = "--max-range " + Num(r.range_max_m) + " m";
    report.overrides.push_back(
        {"maximum range", p ? Param(kRangeParam, *p) : "default " + Num(o.default_range_max) + " m",
         Num(r.range_max_m) + " m (--max-range)"});
  } else if (p && r.readings_above_param > 0 && !o.clip_to_range_param) {
    r.range_max_m = r.largest_reading_m;
    r.source = "the largest reading";
    r.decision = above + ": readings kept, maximum range raised to the largest reading " +
                 Num(r.largest_reading_m) + " m (--clip-to-max-range keeps the PARAM)";
    report.warnings.push_back(r.decision);
    report.overrides.push_back(
        {"maximum range", Param(kRangeParam, *p), Num(r.range_max_m) + " m (the largest reading)"});
  } else if (p) {
    r.range_max_m = *r.param_m;
    r.source = Param(kRangeParam, *p);
    r.decision = r.source;
    if (r.readings_above_param > 0) {
      r.decision = above + ": kept as the maximum range (--clip-to-max-range)";
      report.warnings.push_back(r.decision);
    }
  } else {
    r.range_max_m = o.default_range_max;
    r.source = "default";
    r.decision = "default " + Num(r.range_max_m) + " m (no PARAM " + kRangeParam + ")";
  }
  for (const std::vector<double>* scan : readings) {
    const double m = r.range_max_m;
    r.no_return += static_cast<int>(
        std::count_if(scan->begin(), scan->end(), [m](double x) { return x >= m; }));
  }
  r.decision += "; " + std::to_string(r.no_return) + " readings at or beyond " +
                Num(r.range_max_m) + " m are no return; largest reading " +
                Num(r.largest_reading_m) + " m (" + std::to_string(r.largest_reading_count) +
                " readings)";
  return r;
}

}  // namespace dsloc::carmen_detail
