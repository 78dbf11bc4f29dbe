// `dsloc sweep refine`: runs a spec's jobs, then rounds of refinement along one axis into the same
// store until no neighbouring cells need more points or seeds. Source: dsloc CLI conventions;
// scenarios/sweep/sweep_refine.h.
#include <filesystem>
#include <iostream>
#include <set>

#include "core/io/input_error.h"
#include "scenarios/sweep/sweep_cells.h"
#include "scenarios/sweep/sweep_overrides.h"
#include "scenarios/sweep/sweep_refine.h"
#include "tools/cli_common.h"
#include "tools/cmd_sweep_parts.h"

namespace dsloc::cli {
namespace {

int Refine(const SweepCliOptions& o) {
  if (o.jobs < 1 || o.jobs > 1024) throw InputError("--jobs: expected 1..1024");
  if (o.max_rounds < 0 || o.max_rounds > 1000) throw InputError("--max-rounds: expected 0..1000");
  const SweepSpec spec = LoadSweepSpec(o.spec);
  RefineOptions ro;
  ro.axis = o.axis;
  ro.step = o.step;
  ro.min_change = o.min_change;
  ro.max_width = o.max_width;
  ro.max_seeds = o.max_seeds;
  CheckRefineOptions(spec, ro);
  std::vector<RunScenario> bases;
  for (const auto& p : spec.scenario_paths) bases.push_back(LoadRunScenario(p));
  const auto dir = std::filesystem::path(o.out).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw InputError("--out " + o.out + ": folder " + dir.string() + " does not exist");
  }
  const auto plan = PlanSweep(spec);
  SweepStore store = SweepStore::Open(o.out, true);
  store.Bind(MetaOf(spec, plan.size()));
  std::size_t extra_count = 0;
  for (int round = 0;; ++round) {
    const std::vector<ExtraJob> extras = store.ExtraJobs();
    extra_count = extras.size();
    if (plan.size() + extras.size() > kMaxSweepJobs) {
      throw InputError(o.out + ": refinement would pass the cap of " +
                       std::to_string(kMaxSweepJobs) + " jobs");
    }
    const std::set<std::int64_t> finished = store.FinishedJobs();
    SweepSpec ext = spec;  // the spec's points, then those of the pending refinement jobs
    std::vector<SweepJob> pending;
    for (const SweepJob& j : plan) {
      if (!finished.count(j.id)) pending.push_back(j);
    }
    for (const ExtraJob& e : extras) {
      if (finished.count(e.id)) continue;
      ext.points.push_back(e.point);
      pending.push_back(
          {static_cast<int>(e.id), e.scenario, static_cast<int>(ext.points.size() - 1), e.seed});
    }
    if (!pending.empty()) {
      if (!o.quiet) {
        std::cerr << "sweep refine: round " << round << ": running " << pending.size()
                  << " jobs on " << o.jobs << " worker(s)\n";
      }
      if (!RunPending(ext, bases, pending, o)) return kExitFailed;
    }
    if (round >= o.max_rounds) {
      std::cerr << "sweep refine: stopped after --max-rounds " << o.max_rounds << "\n";
      break;
    }
    const std::vector<SweepRow> rows = store.Rows();
    const std::vector<ExtraJob> next =
        NextRefinement(spec, rows, ro, static_cast<std::int64_t>(plan.size() + extras.size()));
    if (next.empty()) break;
    std::set<std::pair<int, SweepPoint>> checked;
    for (const ExtraJob& j : next) {
      if (!checked.insert({j.scenario, j.point}).second) continue;
      const OverrideResult r = ApplyPoint(bases[static_cast<std::size_t>(j.scenario)], j.point);
      if (!r.error.empty()) {
        throw InputError("--to " + FormatValue(o.step) + ": " + FormatPoint(j.point) + " on " +
                         spec.scenarios[static_cast<std::size_t>(j.scenario)] + ": " + r.error);
      }
    }
    store.AddExtraJobs(next);  // planned before they run: an interrupted refinement resumes
    if (!o.quiet) {
      std::cerr << "sweep refine: round " << round + 1 << ": " << next.size() << " new jobs ("
                << checked.size() << " points)\n";
    }
  }
  const auto meta = store.Meta();
  const std::vector<SweepRow> rows = store.Rows();
  const auto cells = SummarizeCells(*meta, rows);
  std::cout << "sweep refine " << spec.file << " along " << o.axis << " to step "
            << FormatValue(o.step) << ": " << plan.size() << " jobs of the spec + " << extra_count
            << " refinement jobs = " << plan.size() + extra_count << " jobs, " << cells.size()
            << " cells\n"
            << EdgeTable(SweepEdges(cells, o.axis), o.axis);
  return kExitOk;
}

}  // namespace

void AddSweepRefineCommand(CLI::App* sweep, const std::shared_ptr<SweepCliOptions>& o,
                           int& exit_code) {
  CLI::App* refine = sweep->add_subcommand(
      "refine",
      "Run a spec, then add points along one axis only where the success rate changes between "
      "neighbours, and seeds only where their intervals are too wide (same store, resumable)");
  refine->add_option("spec", o->spec, "Sweep spec YAML")->required();
  refine->add_option("--out", o->out, "Results store (SQLite), created or resumed")->required();
  refine->add_option("--axis", o->axis, "The parameter to refine")->required();
  refine->add_option("--to", o->step, "The finest step between axis values")->required();
  refine->add_option("--min-change", o->min_change,
                     "A rate difference between neighbours that counts as a change (fraction, "
                     "default 0.2; a crossing of 50 % always does)");
  refine->add_option("--max-width", o->max_width,
                     "At the finest step, cells of a changing pair whose 95 % interval is wider "
                     "get twice the seeds (fraction, default 0.3)");
  refine->add_option("--max-seeds", o->max_seeds,
                     "Seeds per cell at most (default 4 x the spec's)");
  refine->add_option("--max-rounds", o->max_rounds, "Refinement rounds at most (default 20)");
  refine->add_option("--jobs,-j", o->jobs, "Worker processes (default 1)");
  refine->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  refine->callback([o, &exit_code] { exit_code = Refine(*o); });
}

}  // namespace dsloc::cli
