// The CARMEN reader's flags shared by every command that reads a log (`map build`, `replay`),
// and its report printed for people (stderr) and in `--json`. Source: core/io/carmen_report.h.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "core/io/carmen_log.h"
#include "scenarios/map_source.h"
#include "sim/trace_format.h"

namespace dsloc::cli {

struct CarmenCliOptions {
  std::optional<double> fov_deg, max_range, laser_offset;
  bool clip_to_range_param = false;
  bool skip_malformed = false;
};

// --fov, --max-range, --laser-offset, --clip-to-max-range, --skip-malformed.
void AddCarmenOptions(CLI::App* sub, CarmenCliOptions& o);

// --motion auto|odometry|scans (`what`: what the scans' motion is matched against, for the help).
void AddMotionOption(CLI::App* sub, std::string& motion, const std::string& what);
MotionSource MotionSourceNamed(const std::string& name);

// The reader's options for `input`; throws InputError when a log-only flag is given for a sim
// scenario (it has no log to apply it to).
CarmenReadOptions ReadOptionsFor(const CarmenCliOptions& o, const std::string& input);

// The report as one JSON object (the same content as PrintCarmenReport).
Json CarmenReportJson(const CarmenReadReport& r);
void PrintCarmenReport(std::ostream& out, const std::string& input, const CarmenReadReport& r);

}  // namespace dsloc::cli
