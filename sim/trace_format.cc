// Numbers of traces, summaries and messages.
// Source: nlohmann-json number serialization; C strtod (correctly rounded decimal to double).
#include "sim/trace_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dsloc {

std::string FormatFixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

Json JsonFixed(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  return std::strtod(FormatFixed(v, digits).c_str(), nullptr);
}

Json JsonPose(const Pose2& p, int digits) {
  return Json::array({JsonFixed(p.x, digits), JsonFixed(p.y, digits), JsonFixed(p.theta, digits)});
}

std::string JsonText(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace dsloc
