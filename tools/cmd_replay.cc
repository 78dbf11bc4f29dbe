// `dsloc replay`: feeds a log's (odometry, scan) pairs to DiscreteStatusLocalizer, unknown start.
// Source: core/LOCALIZER.md; scenarios/log_replay.h.
#include "tools/cmd_replay.h"

#include <iostream>

#include "core/io/map_server.h"
#include "core/io/output_batch.h"
#include "scenarios/log_replay.h"
#include "scenarios/map_source.h"
#include "scenarios/mcap/run_mcap.h"
#include "scenarios/run_scenario.h"
#include "sim/trace_format.h"
#include "tools/cli_carmen.h"
#include "tools/cli_common.h"
#include "tools/cli_mcap.h"

namespace dsloc::cli {
namespace {

struct ReplayCliOptions {
  std::string log, map, localization;
  std::string trajectory;  // per-scan CSV, if given
  McapCliOptions mcap;
  std::optional<std::uint64_t> seed;  // default 1
  bool features = false, json = false, quiet = false;
  std::string motion = "auto";
  CarmenCliOptions log_options;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s = "{";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s + "}";
}

// Mean, RMSE and max are null over no scans.
Json ErrorJson(const TrajectoryError& e) {
  const auto value = [&e](double v) { return e.count > 0 ? JsonFixed(v, 4) : Json(nullptr); };
  Json j;
  j["mean"] = value(e.mean);
  j["rmse"] = value(e.rmse);
  j["max"] = value(e.max);
  j["count"] = e.count;
  return j;
}

std::string ErrorLine(const TrajectoryError& e) {
  if (e.count == 0) return "none";
  return "mean " + Fixed(e.mean, 3) + " m, RMSE " + Fixed(e.rmse, 3) + " m, max " +
         Fixed(e.max, 3) + " m";
}

int RunReplay(const ReplayCliOptions& o) {
  std::vector<std::string> outputs;
  if (!o.mcap.file.empty()) outputs.push_back(o.mcap.file);
  if (!o.trajectory.empty()) outputs.push_back(o.trajectory);
  if (!outputs.empty()) {
    std::vector<std::string> inputs = MapSourceFiles(o.log);
    for (const std::string& f : MapServerFiles(o.map)) inputs.push_back(f);
    inputs.push_back(o.localization);
    PrepareOutputs(outputs, inputs);
  }
  ReplayOptions ro;  // bad parameters fail before the log is read
  ro.seed = o.seed.value_or(1);
  ro.features = o.features;
  ro.motion = MotionSourceNamed(o.motion);
  if (!o.localization.empty()) {
    const ReplayLocalization l =
        LoadReplayLocalization(o.localization, ro.params, MapSourceDrive(o.log));
    ro.params = l.params;
    ro.initial_pose_known = l.initial_pose_known;
    ro.features = o.features || l.feature_map;
  }
  const MapSource src = LoadMapSource(o.log, ReadOptionsFor(o.log_options, o.log));
  if (src.log_report) PrintCarmenReport(std::cerr, o.log, *src.log_report);
  const OccupancyGrid map = LoadMapServerMap(o.map);
  if (!o.quiet) {
    ro.progress = [](std::size_t done, std::size_t total) {
      std::cerr << "replay: " << done << "/" << total << "\n";
    };
  }
  const ReplayResult r = o.mcap.file.empty()
                             ? ReplayLog(src, map, ro)
                             : WriteReplayMcap(o.mcap.file, src, map, ro, o.mcap.Export());
  if (!o.trajectory.empty()) {
    OutputBatch batch;
    batch.Add(o.trajectory, ReplayCsv(r.rows));
    batch.Commit();
  }
  const TrajectoryError& e = r.after_p16;
  const TrajectoryError& e16 = r.in_p16;
  if (o.json) {
    Json timeline = Json::array();
    for (const ReplayMarkingChange& c : r.timeline) {
      Json entry;
      entry["t"] = JsonFixed(c.time, 3);
      entry["scan"] = c.scan;
      entry["marking"] = Join(c.marking);
      timeline.push_back(std::move(entry));
    }
    Json j;
    j["scans"] = r.scans;
    j["motion"] = r.motion_from_scans ? "scans" : "odometry";
    if (src.log_report) j["log"] = CarmenReportJson(*src.log_report);
    j["first_p16_s"] = r.first_p16_s ? JsonFixed(*r.first_p16_s, 3) : Json(nullptr);
    j["error_after_p16"] = ErrorJson(e);
    j["error_in_p16"] = ErrorJson(e16);
    AddPublishedErrorJson(r.published, j);
    j["timeline"] = std::move(timeline);
    std::cout << JsonText(j) << "\n";
  } else {
    for (const ReplayMarkingChange& c : r.timeline) {
      std::cout << "t " << Fixed(c.time, 2) << " s  scan " << c.scan << "  " << Join(c.marking)
                << "  error " << Fixed(c.error_m, 2) << " m\n";
    }
    std::cout << "scans        " << r.scans << "\n"
              << "motion       " << (r.motion_from_scans ? "from the scans" : "odometry") << "\n"
              << "first P16    " << (r.first_p16_s ? Fixed(*r.first_p16_s, 2) + " s" : "never")
              << "\n"
              << "error after first P16 (" << e.count << " scans): " << ErrorLine(e) << "\n"
              << "error while P16 (" << e16.count << " scans): " << ErrorLine(e16) << "\n"
              << DescribePublishedError(r.published) << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddReplayCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayCliOptions>();
  CLI::App* c = app.add_subcommand("replay", "Discrete-status localizer on a recorded log");
  c->add_option("log", o->log, "CARMEN log (.log, .gz) or sim scenario (.yaml)")->required();
  c->add_option("--map", o->map, "map_server map YAML")->required();
  AddSeedOption(c, o->seed, "localizer seed (default 1)");
  c->add_option("--localization", o->localization,
                "YAML of localizer parameters (the keys of a scenario's localization: block; "
                "initial_pose: known starts at the log's first reference pose, feature_map: "
                "true is --features, map_resolution is refused)");
  c->add_flag("--features", o->features, "extract a feature map from the grid (ASF, P1/P9)");
  AddMotionOption(
      c, o->motion,
      "each matched against the previous scan, then against the map around the estimate");
  AddCarmenOptions(c, o->log_options);
  c->add_option("--trajectory", o->trajectory,
                "Write a CSV of every scan: marking, position source, published pose, estimate, "
                "reference pose, their errors, v(s), reliability and corruption");
  c->add_flag("--json", o->json, "machine-readable output");
  c->add_flag("--quiet", o->quiet, "no progress on stderr");
  AddMcapOptions(c, o->mcap);
  c->callback([o, &exit_code]() { exit_code = RunReplay(*o); });
}

}  // namespace dsloc::cli
