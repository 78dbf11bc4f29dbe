// `dsloc replay`: feeds a log's (odometry, scan) pairs to DiscreteStatusLocalizer, unknown start.
// Source: dsloc issue 5; core/LOCALIZER.md.
#include "tools/cmd_replay.h"

#include <cstdio>
#include <iostream>

#include "core/localizer/discrete_status_localizer.h"
#include "core/features/feature_map.h"
#include "core/io/map_server.h"
#include "core/io/petri_net_yaml.h"
#include "core/common/trajectory_error.h"
#include "scenarios/run_scenario.h"
#include "tools/cli_common.h"
#include "tools/map_inputs.h"

namespace dsloc::cli {
namespace {

struct ReplayOptions {
  std::string log, map, localization;
  std::uint64_t seed = 1;
  bool features = false, skip_malformed = false, json = false, quiet = false;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s = "{";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s + "}";
}

int RunReplay(const ReplayOptions& o) {
  LocalizerParams params;  // bad parameters fail before the log is read
  if (!o.localization.empty()) {
    params = LoadLocalizerParams(o.localization, params, DriveType::kDifferential);
  }
  const MapSource src = LoadMapSource(o.log, o.skip_malformed);
  const OccupancyGrid map = LoadMapServerMap(o.map);
  std::optional<FeatureMap> features;
  if (o.features) features = ExtractFeatureMap(map);
  LoadedPetriNet net = LoadLocalizationNet();
  params.laser_in_base = src.laser_mount;
  DiscreteStatusLocalizer loc(map, features, std::move(net.net), std::move(net.initial), params,
                              o.seed);
  std::string last;
  std::optional<double> first_p16;
  std::vector<Pose2> est, ref, est16, ref16;  // after the first P16; while in P16
  std::string timeline_json;
  for (std::size_t i = 0; i < src.inputs.size(); ++i) {
    const LocalizerStep s = loc.Update(src.inputs[i].odometry, src.inputs[i].scan);
    const std::string m = Join(s.marking);
    const double t = src.times[i];
    const double err = Distance(s.best, src.reference[i]);
    if (m != last) {
      if (!o.json) {
        std::cout << "t " << Fixed(t, 2) << " s  scan " << i << "  " << m << "  error "
                  << Fixed(err, 2) << " m\n";
      }
      timeline_json += std::string(timeline_json.empty() ? "" : ",") + "{\"t\":" + Fixed(t, 3) +
                       ",\"scan\":" + std::to_string(i) + ",\"marking\":" + JsonString(m) + "}";
      last = m;
    }
    if (s.source == PositionSource::kLocalizer && !first_p16) first_p16 = t;
    if (first_p16) {
      est.push_back(s.best);
      ref.push_back(src.reference[i]);
    }
    if (s.source == PositionSource::kLocalizer) {
      est16.push_back(s.best);
      ref16.push_back(src.reference[i]);
    }
    if (!o.quiet && (i + 1) % 100 == 0)
      std::cerr << "replay: " << i + 1 << "/" << src.inputs.size() << "\n";
  }
  const TrajectoryError e = CompareTrajectories(est, ref);
  const TrajectoryError e16 = CompareTrajectories(est16, ref16);
  if (o.json) {
    std::cout << "{\"scans\":" << src.inputs.size()
              << ",\"first_p16_s\":" << (first_p16 ? Fixed(*first_p16, 3) : "null")
              << ",\"error_after_p16\":{\"mean\":" << Fixed(e.mean, 4)
              << ",\"rmse\":" << Fixed(e.rmse, 4) << ",\"max\":" << Fixed(e.max, 4)
              << ",\"count\":" << e.count << "},\"error_in_p16\":{\"mean\":" << Fixed(e16.mean, 4)
              << ",\"rmse\":" << Fixed(e16.rmse, 4) << ",\"max\":" << Fixed(e16.max, 4)
              << ",\"count\":" << e16.count << "},\"timeline\":[" << timeline_json << "]}\n";
  } else {
    std::cout << "scans        " << src.inputs.size() << "\n"
              << "first P16    " << (first_p16 ? Fixed(*first_p16, 2) + " s" : "never") << "\n"
              << "error after first P16 (" << e.count << " scans): mean " << Fixed(e.mean, 3)
              << " m, RMSE " << Fixed(e.rmse, 3) << " m, max " << Fixed(e.max, 3) << " m\n"
              << "error while P16 (" << e16.count << " scans): mean " << Fixed(e16.mean, 3)
              << " m, RMSE " << Fixed(e16.rmse, 3) << " m, max " << Fixed(e16.max, 3) << " m\n";
  }
  return kExitOk;
}

}  // namespace

void AddReplayCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* c = app.add_subcommand("replay", "Discrete-status localizer on a recorded log");
  c->add_option("log", o->log, "CARMEN log (.log, .gz) or sim scenario (.yaml)")->required();
  c->add_option("--map", o->map, "map_server map YAML")->required();
  c->add_option("--seed", o->seed, "localizer seed");
  c->add_option("--localization", o->localization,
                "YAML of localizer parameters (the keys of a scenario's localization: block)");
  c->add_flag("--features", o->features, "extract a feature map from the grid (ASF, P1/P9)");
  c->add_flag("--skip-malformed", o->skip_malformed, "skip and count malformed log lines");
  c->add_flag("--json", o->json, "machine-readable output");
  c->add_flag("--quiet", o->quiet, "no progress on stderr");
  c->callback([o, &exit_code]() { exit_code = RunReplay(*o); });
}

}  // namespace dsloc::cli
