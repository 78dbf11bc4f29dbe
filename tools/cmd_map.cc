// `dsloc map build` and `dsloc map compare`: registration + HIMM maps, and map agreement.
// Source: Lee & Chung (2006) Sec. II-C and Fig. 5.
#include "tools/cmd_map.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "core/common/trajectory_error.h"
#include "core/io/input_error.h"
#include "core/io/map_server.h"
#include "core/io/output_batch.h"
#include "core/io/png_image.h"
#include "core/mapping/map_builder.h"
#include "core/mapping/map_compare.h"
#include "scenarios/map_build.h"
#include "scenarios/map_source.h"
#include "tools/cli_carmen.h"
#include "tools/cli_common.h"

namespace dsloc::cli {
namespace {

namespace fs = std::filesystem;

struct BuildOptions {
  std::string input, output, himm = "modified", poses = "registered", matcher = "field";
  std::string trajectory;  // CSV of the built poses against the reference, if given
  double resolution = 0.05;
  bool no_registration = false, no_loop_closure = false, no_odometry_fallback = false;
  bool json = false;
  std::string motion = "auto";
  CarmenCliOptions log;
};

int RunBuild(const BuildOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string pgm = fs::path(o.output).replace_extension(".pgm").string();
  PrepareOutputs({o.output, pgm, o.trajectory}, MapSourceFiles(o.input));
  const MapSource src = LoadMapSource(o.input, ReadOptionsFor(o.log, o.input));
  if (src.log_report) PrintCarmenReport(std::cerr, o.input, *src.log_report);
  MapBuildOptions mo;
  mo.original_himm = o.himm == "original";
  mo.reference_poses = o.poses == "reference";
  mo.registration = !o.no_registration;
  mo.loop_closure = !o.no_loop_closure;
  mo.matcher = o.matcher;
  mo.resolution = o.resolution;
  mo.motion = MotionSourceNamed(o.motion);
  mo.odometry_fallback = !o.no_odometry_fallback;
  const int n = static_cast<int>(src.inputs.size());
  // The loop closure search follows the last scan (tens of seconds on a long log): say so.
  const bool closing = mo.registration && mo.loop_closure && !mo.reference_poses;
  mo.progress = [n, closing](int done, int) {
    if (done % 100 == 0 || done == n)
      std::cerr << "\rmap build: " << done << "/" << n << std::flush;
    if (done == n && closing) std::cerr << ", loop closures and pose graph ..." << std::flush;
  };
  const MapBuildReport report = BuildMapFromSource(src, mo);
  if (!mo.reference_poses) std::cerr << "\n";
  const MapBuildResult& r = report.map;
  OutputBatch outputs;  // the map and the trajectory, all or none
  AddMapServerMap(outputs, r.grid, o.output);
  if (!o.trajectory.empty()) outputs.Add(o.trajectory, TrajectoryCsv(src, r.poses));
  outputs.Commit();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const TrajectoryError& ate = report.ate;
  const std::optional<MapAgreement>& truth = report.truth;
  const std::size_t phantom = report.phantom_cells;
  if (o.json) {
    Json j;
    j["input"] = o.input;
    j["output"] = o.output;
    j["scans"] = src.inputs.size();
    j["registered"] = r.registered;
    j["rejected"] = r.rejected;
    j["loop_closures"] = r.loop_closures;
    j["motion"] = report.motion_from_scans ? "scans" : "odometry";
    if (report.choice) {
      j["poses"] = report.choice->odometry_chosen ? "odometry" : "registered";
      j["end_point_agreement"] = {{"registered", JsonFixed(report.choice->registered, 4)},
                                  {"odometry", JsonFixed(report.choice->odometry, 4)}};
    }
    j["himm"] = o.himm;
    j["occupied_cells"] = r.grid.CountOf(Cell::kOccupied);
    j["ate_mean_m"] = JsonFixed(ate.mean, 4);
    j["ate_rmse_m"] = JsonFixed(ate.rmse, 4);
    j["ate_max_m"] = JsonFixed(ate.max, 4);
    if (truth) {
      j["truth_f1"] = JsonFixed(truth->f1, 4);
      j["truth_precision"] = JsonFixed(truth->precision, 4);
      j["truth_recall"] = JsonFixed(truth->recall, 4);
      j["phantom_cells"] = phantom;
    }
    j["skipped_lines"] = src.skipped_lines;
    if (src.log_report) j["log"] = CarmenReportJson(*src.log_report);
    j["wall_seconds"] = JsonFixed(wall, 3);
    std::cout << JsonText(j) << "\n";
  } else {
    std::cout << "scans       " << src.inputs.size() << " (" << r.registered << " registered, "
              << r.rejected << " kept the odometry prediction, " << r.loop_closures
              << " loop closures)\n";
    if (report.choice) {
      const PoseChoice& ch = *report.choice;
      std::cout << "poses       " << (ch.odometry_chosen ? "odometry" : "registered")
                << " (end points on occupied cells: registered " << Fixed(100 * ch.registered, 1)
                << " %, odometry "
                << (ch.odometry < 0 ? std::string("no map, grid cap")
                                    : Fixed(100 * ch.odometry, 1) + " %")
                << ")\n";
    }
    std::cout << "map         " << o.output << " (" << r.grid.width() << " x " << r.grid.height()
              << " cells, " << r.grid.CountOf(Cell::kOccupied) << " occupied, " << o.himm
              << " HIMM)\n"
              << "trajectory  vs reference poses: mean " << Fixed(ate.mean, 3) << " m, RMSE "
              << Fixed(ate.rmse, 3) << " m, max " << Fixed(ate.max, 3) << " m\n";
    if (truth) {
      std::cout << "truth grid  F1 " << Fixed(truth->f1, 3) << " (precision "
                << Fixed(truth->precision, 3) << ", recall " << Fixed(truth->recall, 3) << "), "
                << phantom << " occupied cells > 2 cells from any obstacle\n";
    }
    if (src.skipped_lines > 0) std::cout << "skipped     " << src.skipped_lines << " lines\n";
    std::cout << "time        " << Fixed(wall, 2) << " s\n";
  }
  return kExitOk;
}

// The largest `map compare --tolerance`: each cell looks at (2 t + 1)^2 neighbours.
constexpr int kMaxToleranceCells = 20;

struct CompareOptions {
  std::string built, reference, diff;
  int tolerance = 1;
  bool json = false;
};

int RunCompare(const CompareOptions& o) {
  const std::string diff =
      o.diff.empty() ? fs::path(o.built).replace_extension("").string() + "_diff.png" : o.diff;
  std::vector<std::string> inputs = MapServerFiles(o.built);
  for (const std::string& f : MapServerFiles(o.reference)) inputs.push_back(f);
  PrepareOutputs({diff}, inputs);
  const OccupancyGrid built = LoadMapServerMap(o.built);
  const OccupancyGrid ref = LoadMapServerMap(o.reference);
  const MapAgreement a = CompareOccupied(built, ref, o.tolerance);
  const cv::Mat image = DifferenceImage(built, ref, o.tolerance);
  WriteFileAtomically(
      diff, EncodePng(image.cols, image.rows, PngPixels::kBgr, image.data, image.step[0]));
  if (o.json) {
    Json j;
    j["built_occupied"] = a.built_occupied;
    j["reference_occupied"] = a.reference_occupied;
    j["precision"] = JsonFixed(a.precision, 4);
    j["recall"] = JsonFixed(a.recall, 4);
    j["f1"] = JsonFixed(a.f1, 4);
    j["difference_png"] = diff;
    std::cout << JsonText(j) << "\n";
  } else {
    std::cout << "occupied    built " << a.built_occupied << ", reference " << a.reference_occupied
              << " (within " << o.tolerance << " cell)\n"
              << "precision   " << Fixed(a.precision, 3) << "\nrecall      " << Fixed(a.recall, 3)
              << "\nF1          " << Fixed(a.f1, 3) << "\n"
              << "difference  " << diff << " (black both, red built only, blue reference only)\n";
  }
  return kExitOk;
}

}  // namespace

void AddMapCommand(CLI::App& app, int& exit_code) {
  CLI::App* map = app.add_subcommand("map", "Build maps from logs or simulations, compare maps");
  map->require_subcommand(1);
  auto b = std::make_shared<BuildOptions>();
  CLI::App* build = map->add_subcommand("build", "Scan registration + HIMM -> map_server map");
  build->add_option("input", b->input, "CARMEN log (.log, .gz) or sim scenario (.yaml)")
      ->required();
  build->add_option("-o,--output", b->output, "map YAML (a PGM is written beside it)")->required();
  build->add_option("--himm", b->himm, "original (0..15, GRO) or modified (unbounded)")
      ->check(CLI::IsMember({"original", "modified"}));
  build->add_option("--poses", b->poses, "registered, or reference (the log's corrected poses)")
      ->check(CLI::IsMember({"registered", "reference"}));
  build->add_flag("--no-registration", b->no_registration, "odometry poses only");
  build->add_flag("--no-loop-closure", b->no_loop_closure,
                  "the registration's poses without the loop closures' pose graph");
  build->add_flag("--no-odometry-fallback", b->no_odometry_fallback,
                  "keep the registered poses even when the odometry's map holds more of its "
                  "scans' end points on occupied cells");
  build->add_option("--trajectory", b->trajectory,
                    "CSV of the built poses vs the reference poses (time_s,x,y,theta,ref_...)");
  build
      ->add_option("--matcher", b->matcher,
                   "field (distance-field search + Gauss-Newton) or risf (RISF pattern search)")
      ->check(CLI::IsMember({"field", "risf"}));
  build->add_option("--resolution", b->resolution, "m per cell, in [0.01, 1] (default 0.05)")
      ->check(NumberIn(0.01, 1.0, "m per cell"));
  AddMotionOption(build, b->motion,
                  "each matched against the previous one, as the registration's prediction; "
                  "--no-registration keeps the odometry");
  AddCarmenOptions(build, b->log);
  build->add_flag("--json", b->json, "machine-readable summary");
  build->callback([b, &exit_code]() { exit_code = RunBuild(*b); });
  auto c = std::make_shared<CompareOptions>();
  CLI::App* cmp = map->add_subcommand("compare", "Occupied-cell precision/recall/F1 + diff PNG");
  cmp->add_option("built", c->built, "map YAML")->required();
  cmp->add_option("reference", c->reference, "map YAML")->required();
  cmp->add_option("--diff", c->diff, "difference PNG (default: <built>_diff.png)");
  cmp->add_option("--tolerance", c->tolerance, "cells, in [0, 20] (default 1)")
      ->check(NumberIn(0, kMaxToleranceCells, "cells"));
  cmp->add_flag("--json", c->json, "machine-readable summary");
  cmp->callback([c, &exit_code]() { exit_code = RunCompare(*c); });
}

}  // namespace dsloc::cli
