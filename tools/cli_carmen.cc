// The CARMEN reader's flags and report output (stderr for people, an object in --json).
// Source: core/io/carmen_report.h; dsloc CLI conventions (exit 2 on bad input).
#include "tools/cli_carmen.h"

#include <numbers>

#include "core/io/input_error.h"
#include "tools/cli_common.h"

namespace dsloc::cli {

void AddCarmenOptions(CLI::App* sub, CarmenCliOptions& o) {
  sub->add_option("--fov", o.fov_deg,
                  "CARMEN logs: the front laser's field of view in degrees, in (0, 360], over "
                  "the log's PARAMs")
      ->check(NumberIn(1e-3, 360.0, "deg"));
  sub->add_option("--max-range", o.max_range,
                  "CARMEN logs: the front laser's maximum range in m, in (0, 1000]; readings at "
                  "or beyond it are no return")
      ->check(NumberIn(1e-3, kCarmenMaxRangeCap, "m"));
  sub->add_option("--laser-offset", o.laser_offset,
                  "CARMEN logs: the front laser's offset ahead of the robot centre in m, in "
                  "[-10, 10], applied (the log's PARAM is recorded, not applied)")
      ->check(NumberIn(-kCarmenOffsetCap, kCarmenOffsetCap, "m"));
  sub->add_flag("--clip-to-max-range", o.clip_to_range_param,
                "CARMEN logs: readings beyond the maximum range PARAM are no return even when "
                "they occur (default: kept, the range raised to the largest reading)");
  sub->add_flag("--skip-malformed", o.skip_malformed, "skip and count malformed log lines");
}

void AddMotionOption(CLI::App* sub, std::string& motion, const std::string& what) {
  sub->add_option("--motion", motion,
                  "motion between scans: auto (from the scans when the log's odometry is too "
                  "sparse: fewer ODOM messages than half the scans), odometry, or scans (" +
                      what + ")")
      ->check(CLI::IsMember({"auto", "odometry", "scans"}));
}

MotionSource MotionSourceNamed(const std::string& name) {
  return name == "odometry" ? MotionSource::kOdometry
         : name == "scans"  ? MotionSource::kScans
                            : MotionSource::kAuto;
}

CarmenReadOptions ReadOptionsFor(const CarmenCliOptions& o, const std::string& input) {
  const bool sim = input.ends_with(".yaml") || input.ends_with(".yml");
  if (sim && (o.fov_deg || o.max_range || o.laser_offset || o.clip_to_range_param)) {
    throw InputError(input +
                     ": --fov, --max-range, --laser-offset and --clip-to-max-range apply to "
                     "CARMEN logs only; a sim scenario's laser is set in its robot file");
  }
  CarmenReadOptions r;
  r.skip_malformed = o.skip_malformed;
  if (o.fov_deg) r.fov = *o.fov_deg * std::numbers::pi / 180.0;
  r.range_max = o.max_range;
  r.laser_offset = o.laser_offset;
  r.clip_to_range_param = o.clip_to_range_param;
  return r;
}

Json CarmenReportJson(const CarmenReadReport& r) {
  Json j;
  Json messages = Json::object();
  for (const auto& [type, c] : r.messages) {
    messages[type.empty() ? "(empty)" : type] = {
        {"read", c.read}, {"skipped", c.skipped}, {"ignored", c.ignored}};
  }
  j["messages"] = std::move(messages);
  Json params = Json::array();
  for (const CarmenParamUse& p : r.params_used) {
    params.push_back({{"name", p.name}, {"value", p.value}, {"line", p.line}, {"use", p.meaning}});
  }
  j["params_used"] = std::move(params);
  Json overrides = Json::array();
  for (const CarmenOverride& o : r.overrides) {
    overrides.push_back({{"what", o.what}, {"from", o.from}, {"to", o.to}});
  }
  j["overrides"] = std::move(overrides);
  Json laser = Json::array();
  for (const CarmenLaserGeometry& g : r.laser) {
    laser.push_back({{"beams", g.beams},
                     {"fov_deg", JsonFixed(g.fov_deg, 4)},
                     {"resolution_deg", JsonFixed(g.resolution_deg, 4)},
                     {"decision", g.decision}});
  }
  j["laser"] = std::move(laser);
  const CarmenTimestampReport& t = r.timestamps;
  j["timestamps"] = {{"usable", t.usable},
                     {"scans_not_increasing", t.scans_not_increasing},
                     {"odometry_backwards", t.odometry_backwards},
                     {"distinct_scan_times", t.distinct_scan_times},
                     {"distinct_odometry_times", t.distinct_odometry_times},
                     {"decision", t.decision}};
  j["odometry"] = {{"usable", r.odometry.usable},
                   {"messages", r.odometry.messages},
                   {"scans", r.odometry.scans},
                   {"decision", r.odometry.decision}};
  const CarmenRangeReport& m = r.range;
  j["range"] = {{"range_max_m", JsonFixed(m.range_max_m, 4)},
                {"source", m.source},
                {"param_m", m.param_m ? JsonFixed(*m.param_m, 4) : Json(nullptr)},
                {"readings_above_param", m.readings_above_param},
                {"largest_reading_m", JsonFixed(m.largest_reading_m, 4)},
                {"largest_reading_count", m.largest_reading_count},
                {"no_return", m.no_return},
                {"readings", m.readings},
                {"decision", m.decision}};
  j["laser_offset"] = r.laser_offset;
  j["warnings"] = r.warnings;
  return j;
}

void PrintCarmenReport(std::ostream& out, const std::string& input, const CarmenReadReport& r) {
  out << "log " << input << "\n  messages:";
  for (const auto& [type, c] : r.messages) {
    out << "\n    " << (type.empty() ? "(empty)" : type) << ": " << c.read << " read, " << c.skipped
        << " skipped, " << c.ignored << " ignored";
  }
  out << "\n  PARAMs used:";
  if (r.params_used.empty()) out << " none";
  for (const CarmenParamUse& p : r.params_used) {
    out << "\n    " << p.name << " " << p.value << " (line " << p.line << "): " << p.meaning;
  }
  out << "\n  overridden:";
  if (r.overrides.empty()) out << " nothing";
  for (const CarmenOverride& o : r.overrides) {
    out << "\n    " << o.what << ": " << o.from << " -> " << o.to;
  }
  for (const CarmenLaserGeometry& g : r.laser) {
    out << "\n  laser (" << g.beams << " beams): " << g.decision;
  }
  out << "\n  maximum range: " << r.range.decision << "\n  laser offset: " << r.laser_offset
      << "\n  timestamps: " << r.timestamps.decision << "\n  odometry: " << r.odometry.decision
      << "\n";
  for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
}

}  // namespace dsloc::cli
