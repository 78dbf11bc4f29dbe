// `dsloc sweep report` (tables, CSV, gnuplot plots, HTML) and `dsloc sweep job` (one job again,
// as the HTML report's reproduce commands run it). Source: dsloc CLI conventions;
// scenarios/sweeps/README.md.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/io/input_error.h"
#include "scenarios/checked_run.h"
#include "scenarios/sweep/sweep_cells.h"
#include "scenarios/sweep/sweep_html.h"
#include "scenarios/sweep/sweep_job.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_plot.h"
#include "scenarios/sweep/sweep_report.h"
#include "sim/trace.h"
#include "tools/cli_common.h"
#include "tools/cmd_sweep_parts.h"

namespace dsloc::cli {
namespace {

Json CellsJson(const SweepMeta& meta, const std::vector<SweepCell>& cells) {
  Json list = Json::array();
  for (const SweepCell& c : cells) {
    Json j;
    j["scenario"] = c.scenario;
    j["point"] = PointToJson(c.point);
    j["jobs"] = c.jobs;
    j["passed"] = c.passed;
    j["success"] = JsonFixed(c.Rate(), 4);
    j["wilson95"] = Json::array({JsonFixed(c.ci.lo, 4), JsonFixed(c.ci.hi, 4)});
    Json m = Json::object();
    for (std::size_t k = 0; k < meta.metrics.size(); ++k) {
      const MetricQuantiles& q = c.metrics[k];
      m[meta.metrics[k]] = q.n ? Json{{"n", q.n},
                                      {"p10", JsonFixed(q.p10, 4)},
                                      {"p50", JsonFixed(q.p50, 4)},
                                      {"p90", JsonFixed(q.p90, 4)}}
                               : Json(nullptr);
    }
    j["metrics"] = std::move(m);
    list.push_back(std::move(j));
  }
  return list;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The plot's SVG for the HTML report: the --plot one, or one drawn in a temporary folder.
std::string PlotSvg(const SweepCliOptions& o, const SweepMeta& meta,
                    const std::vector<SweepRow>& rows, const std::string& metric,
                    const std::string& plotted_svg) {
  if (!plotted_svg.empty()) return ReadText(plotted_svg);
  namespace fs = std::filesystem;
  const fs::path dir = TempPathBeside(o.html);
  fs::create_directories(dir);
  try {
    const PlotFiles f = WriteSweepPlot((dir / "plot.png").string(), meta, rows, metric);
    const std::string svg = ReadText(f.svg);
    fs::remove_all(dir);
    return svg;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
}

int Report(const SweepCliOptions& o) {
  const SweepStore s = SweepStore::OpenReadOnly(o.spec);
  const auto meta = s.Meta();
  if (!meta) throw InputError(o.spec + ": empty results store (no sweep)");
  const std::string metric = o.metric.empty() ? DefaultErrorMetric(*meta) : o.metric;
  if (!o.metric.empty() &&
      std::find(meta->metrics.begin(), meta->metrics.end(), metric) == meta->metrics.end()) {
    throw InputError("--metric " + metric + ": not kept by this sweep");
  }
  if (!o.plot.empty() && std::filesystem::path(o.plot).extension() != ".png") {
    throw InputError("--plot " + o.plot + ": expected a .png file");
  }
  const auto rows = s.Rows();
  const std::size_t planned = static_cast<std::size_t>(meta->jobs) + s.ExtraJobs().size();
  if ((!o.plot.empty() || !o.html.empty()) && rows.empty()) {
    throw InputError(o.spec + ": no finished jobs to plot");
  }
  const auto groups = SummarizeSweep(*meta, rows);
  const auto cells = SummarizeCells(*meta, rows);
  const auto regions = BestRegions(cells);
  if (o.json) {
    Json out;
    out["spec"] = meta->spec_file;
    out["spec_hash"] = meta->spec_hash;
    out["commit"] = meta->commit;
    out["jobs_planned"] = planned;
    out["jobs_finished"] = rows.size();
    out["cells"] = CellsJson(*meta, cells);
    Json best = Json::array();
    for (const BestRegion& r : regions) {
      Json members = Json::array();
      for (int i : r.members) members.push_back(i);
      best.push_back({{"scenario", r.scenario}, {"best", r.best}, {"cells", members}});
    }
    out["best_regions"] = std::move(best);
    std::cout << JsonText(out) << "\n";
  } else {
    std::cout << SweepReportTable(*meta, groups) << CellTable(*meta, cells)
              << BestRegionTable(cells, regions);
    if (meta->parameters.size() == 1) {
      std::cout << EdgeTable(SweepEdges(cells, meta->parameters[0]), meta->parameters[0]);
    }
    std::cout << "\n" << rows.size() << " of " << planned << " jobs finished\n";
  }
  if (!o.csv.empty()) WriteFileAtomically(o.csv, SweepReportCsv(*meta, groups));
  std::string svg_path;
  if (!o.plot.empty()) {
    const PlotFiles f = WriteSweepPlot(o.plot, *meta, rows, metric);
    std::cerr << "sweep report: wrote " << f.png << ", " << f.svg << " and their gnuplot script "
              << f.gp << " with data " << f.dat << "\n";
    svg_path = f.svg;
  }
  if (!o.html.empty()) {
    HtmlReportInput in;
    in.store = o.spec;
    in.svg = PlotSvg(o, *meta, rows, metric, svg_path);
    WriteFileAtomically(o.html, SweepHtml(*meta, rows, in));
    std::cerr << "sweep report: wrote " << o.html << "\n";
  }
  return kExitOk;
}

int Job(const SweepCliOptions& o) {
  const SweepStore s = SweepStore::OpenReadOnly(o.spec);
  const auto meta = s.Meta();
  if (!meta) throw InputError(o.spec + ": empty results store (no sweep)");
  const SweepSpec spec = LoadSweepSpec(meta->spec_file);
  if (HexDigest(spec.hash) != meta->spec_hash) {
    throw InputError(meta->spec_file + ": the spec or its scenarios changed since " + o.spec +
                     " was written (hash " + HexDigest(spec.hash) + ", store " + meta->spec_hash +
                     ")");
  }
  int scenario = -1;
  SweepPoint point;
  std::uint64_t seed = 0;
  const auto plan = PlanSweep(spec);
  if (o.job_id >= 0 && o.job_id < static_cast<std::int64_t>(plan.size())) {
    const SweepJob& j = plan[static_cast<std::size_t>(o.job_id)];
    scenario = j.scenario;
    point = spec.points[static_cast<std::size_t>(j.point)];
    seed = j.seed;
  }
  for (const ExtraJob& j : s.ExtraJobs()) {
    if (j.id == o.job_id) scenario = j.scenario, point = j.point, seed = j.seed;
  }
  if (scenario < 0) throw InputError("job " + std::to_string(o.job_id) + ": not in " + o.spec);
  const std::string& name = spec.scenarios[static_cast<std::size_t>(scenario)];
  std::cout << "job " << o.job_id << ": " << name << " seed " << seed << " " << FormatPoint(point)
            << "\n";
  RunOptions options;
  options.seed = seed;
  const RunScenario base = LoadRunScenario(spec.scenario_paths[static_cast<std::size_t>(scenario)]);
  const RunResult run = RunAndCheck(JobScenario(base, point), options);
  for (const auto& c : run.checks) {
    std::cout << (c.pass ? "PASS " : "FAIL ") << c.name << ": " << c.detail << "\n";
  }
  const auto values = ComputeSweepMetrics(run);
  const auto& names = SweepMetricNames();
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::cout << "  " << names[k] << " = " << (values[k] ? Fixed(*values[k], 3) : "-") << "\n";
  }
  return AllPassed(run.checks) ? kExitOk : kExitFailed;
}

}  // namespace

void AddSweepReportCommands(CLI::App* sweep, const std::shared_ptr<SweepCliOptions>& o,
                            int& exit_code) {
  CLI::App* report = sweep->add_subcommand(
      "report",
      "Success rate (Wilson 95 % interval) and metric quantiles per parameter value "
      "and per point, the best region; plots and an HTML report");
  report->add_option("store", o->spec, "Results store (opened read-only)")->required();
  report->add_option("--csv", o->csv, "Write the per-value summary as CSV");
  report->add_option("--plot", o->plot,
                     "Write the plot as this PNG, with the SVG, the gnuplot script (.gp) and its "
                     "data (.dat) beside it (needs gnuplot)");
  report->add_option("--html", o->html,
                     "Write one self-contained HTML report: tables, the plot (inline SVG), the "
                     "spec, the commit, and a reproduce command per failing job (needs gnuplot)");
  report->add_option("--metric", o->metric, "Metric of the plot (default max_error_m)");
  report->add_flag("--json", o->json, "Print the cells and best regions as JSON");
  report->callback([o, &exit_code] { exit_code = Report(*o); });
  CLI::App* job = sweep->add_subcommand(
      "job", "Run one job of a store again and print its checks and metrics (exit 1 if it fails)");
  job->add_option("store", o->spec, "Results store (its spec file must be where it was)")
      ->required();
  job->add_option("id", o->job_id, "Job id (as in sweep plan, rows and the HTML report)")
      ->required();
  job->callback([o, &exit_code] { exit_code = Job(*o); });
}

}  // namespace dsloc::cli
