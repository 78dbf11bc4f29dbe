// `dsloc sweep`: plan, run (N workers, shard i/K, resumable), merge, report, rows.
// Source: dsloc CLI conventions (exit 0 ok, 1 failed, 2 bad input); scenarios/sweeps/README.md.
#include "tools/cmd_sweep.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "core/io/input_error.h"
#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_spec.h"
#include "sim/trace.h"
#include "tools/cli_common.h"
#include "tools/sweep_plot.h"
#include "tools/sweep_report.h"
#include "tools/sweep_runner.h"
#include "tools/sweep_store.h"

namespace dsloc::cli {
namespace {

struct SweepCliOptions {
  std::string spec;
  std::string out;
  std::string shard;
  int jobs = 1;
  bool json = false;
  bool quiet = false;
  std::vector<std::string> inputs;
  std::string csv, plot, metric;
};

struct Shard {
  int index = 0, count = 1;
};

Shard ParseShard(const std::string& s) {
  if (s.empty()) return {};
  const auto slash = s.find('/');
  Shard sh;
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("");
    sh.index = std::stoi(s.substr(0, slash), &a);
    sh.count = std::stoi(s.substr(slash + 1), &b);
    if (a != slash || b != s.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw InputError("--shard: expected i/K (e.g. 0/4), got '" + s + "'");
  }
  if (sh.count < 1 || sh.index < 0 || sh.index >= sh.count) {
    throw InputError("--shard " + s + ": expected 0 <= i < K");
  }
  return sh;
}

SweepMeta MetaOf(const SweepSpec& spec, std::size_t jobs) {
  SweepMeta m;
  m.spec_hash = HexDigest(spec.hash);
  m.spec_file = spec.file;
  m.parameters = spec.parameters;
  m.metrics = spec.metrics;
  m.jobs = static_cast<std::int64_t>(jobs);
  return m;
}

int Plan(const SweepCliOptions& o) {
  const SweepSpec spec = LoadSweepSpec(o.spec);
  const Shard sh = ParseShard(o.shard);
  const auto jobs = ShardJobs(PlanSweep(spec), sh.index, sh.count);
  if (o.json) {
    std::string s = "{\"spec\":" + JsonString(spec.file) + ",\"spec_hash\":\"" +
                    HexDigest(spec.hash) + "\",\"jobs\":[";
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const auto& j = jobs[i];
      s += std::string(i ? "," : "") + "{\"id\":" + std::to_string(j.id) +
           ",\"scenario\":" + JsonString(spec.scenarios[static_cast<std::size_t>(j.scenario)]) +
           ",\"overrides\":" + PointJson(j.point) + ",\"seed\":" + std::to_string(j.seed) + "}";
    }
    std::cout << s << "]}\n";
    return kExitOk;
  }
  std::cout << "sweep " << spec.file << ": spec hash " << HexDigest(spec.hash) << ", "
            << jobs.size() << " jobs" << (o.shard.empty() ? "" : " in shard " + o.shard) << "\n";
  for (const auto& j : jobs) {
    std::cout << j.id << "\t" << spec.scenarios[static_cast<std::size_t>(j.scenario)] << "\tseed "
              << j.seed << "\t" << FormatPoint(j.point) << "\n";
  }
  return kExitOk;
}

int Run(const SweepCliOptions& o) {
  if (o.jobs < 1 || o.jobs > 1024) throw InputError("--jobs: expected 1..1024");
  const SweepSpec spec = LoadSweepSpec(o.spec);
  const Shard sh = ParseShard(o.shard);
  const auto all = PlanSweep(spec);
  const auto jobs = ShardJobs(all, sh.index, sh.count);
  std::vector<RunScenario> bases;
  for (const auto& p : spec.scenario_paths) bases.push_back(LoadRunScenario(p));
  const auto dir = std::filesystem::path(o.out).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw InputError("--out " + o.out + ": folder " + dir.string() + " does not exist");
  }
  SweepStore store = SweepStore::Open(o.out, true);
  store.Bind(MetaOf(spec, all.size()));
  const std::set<std::int64_t> finished = store.FinishedJobs();
  std::vector<SweepJob> pending;
  for (const auto& j : jobs) {
    if (!finished.count(j.id)) pending.push_back(j);
  }
  if (!o.quiet) {
    std::cerr << "sweep " << spec.file << " (" << HexDigest(spec.hash) << "): " << jobs.size()
              << " jobs" << (o.shard.empty() ? "" : " in shard " + o.shard) << ", "
              << jobs.size() - pending.size() << " already in " << o.out << ", running "
              << pending.size() << " on " << o.jobs << " worker(s)\n";
  }
  const SweepRunStats st = RunSweepWorkers(spec, bases, pending, o.out, o.jobs, !o.quiet);
  if (!o.quiet && st.finished > 0) {
    const double per_job = st.job_seconds / st.finished;
    const double throughput = st.finished / st.wall_seconds;
    const int w = std::min<int>(o.jobs, static_cast<int>(pending.size()));
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "sweep: %d jobs in %.2f s: %.3f jobs/s on %d worker(s); mean job %.3f s; "
                  "overhead beyond the jobs %.4f s per job\n",
                  st.finished, st.wall_seconds, throughput, w, per_job,
                  (st.wall_seconds * w - st.job_seconds) / st.finished);
    std::cerr << buf;
  }
  if (st.failed) {
    std::cerr << "dsloc sweep: a worker failed; finished rows are kept, run again to resume\n";
    return kExitFailed;
  }
  return kExitOk;
}

int Merge(const SweepCliOptions& o) {
  if (o.inputs.empty()) throw InputError("merge: give at least one input store");
  std::optional<SweepMeta> meta;
  std::map<std::int64_t, std::pair<std::string, SweepRow>> rows;  // by job id: (source, row)
  auto add = [&](const std::string& source, const SweepStore& s) {
    for (const auto& r : s.Rows()) {
      const auto it = rows.find(r.job_id);
      if (it == rows.end()) {
        rows.emplace(r.job_id, std::make_pair(source, r));
      } else if (RowText(it->second.second) != RowText(r)) {
        throw InputError(source + ": job " + std::to_string(r.job_id) + " differs from " +
                         it->second.first + " (same spec, different result)");
      }
    }
  };
  for (const auto& in : o.inputs) {
    const SweepStore s = SweepStore::Open(in, false);
    const auto m = s.Meta();
    if (!m) throw InputError(in + ": empty results store (no sweep)");
    if (meta && meta->spec_hash != m->spec_hash) {
      throw InputError(in + ": spec hash " + m->spec_hash + " (" + m->spec_file +
                       ") differs from " + o.inputs.front() + "'s " + meta->spec_hash + " (" +
                       meta->spec_file + "): refusing to merge different sweeps");
    }
    meta = m;
    add(in, s);
  }
  if (std::filesystem::exists(o.out)) {
    const SweepStore existing = SweepStore::Open(o.out, false);
    const auto m = existing.Meta();
    if (m && m->spec_hash != meta->spec_hash) {
      throw InputError(o.out + ": holds another sweep (spec hash " + m->spec_hash + ")");
    }
    add(o.out, existing);
  }
  SweepStore out = SweepStore::Open(o.out, true);
  out.Bind(*meta);
  std::vector<SweepRow> all;
  for (const auto& [id, v] : rows) all.push_back(v.second);
  const int added = out.InsertAll(all);
  std::cerr << "sweep merge: " << o.out << " holds " << all.size() << " of " << meta->jobs
            << " jobs (" << added << " new)\n";
  return kExitOk;
}

int Report(const SweepCliOptions& o) {
  const SweepStore s = SweepStore::Open(o.spec, false);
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
  const auto groups = SummarizeSweep(*meta, rows);
  std::cout << SweepReportTable(*meta, groups);
  std::cout << "\n" << rows.size() << " of " << meta->jobs << " jobs finished\n";
  if (!o.csv.empty()) WriteFileAtomically(o.csv, SweepReportCsv(*meta, groups));
  if (!o.plot.empty()) {
    if (groups.empty()) throw InputError(o.spec + ": no finished jobs to plot");
    WriteFileAtomically(o.plot, SweepPlotPng(*meta, groups, metric));
  }
  return kExitOk;
}

int Rows(const SweepCliOptions& o) {
  const SweepStore s = SweepStore::Open(o.spec, false);
  const auto meta = s.Meta();
  if (!meta) throw InputError(o.spec + ": empty results store (no sweep)");
  std::cout << "# spec " << meta->spec_hash << "\tjob\tscenario\tseed\tparams\tpass\ttrace";
  for (const auto& m : meta->metrics) std::cout << "\t" << m;
  std::cout << "\tchecks...\n";
  for (const auto& r : s.Rows()) std::cout << RowText(r) << "\n";
  return kExitOk;
}

}  // namespace

void AddSweepCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SweepCliOptions>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Parameter sweeps: many seeded scenario runs into a SQLite results store");
  sweep->require_subcommand(1);
  CLI::App* plan = sweep->add_subcommand("plan", "Print the deterministic job list of a spec");
  plan->add_option("spec", o->spec, "Sweep spec YAML")->required();
  plan->add_option("--shard", o->shard, "Only shard i of K (jobs with id % K == i)");
  plan->add_flag("--json", o->json, "Print the job list as JSON");
  plan->callback([o, &exit_code] { exit_code = Plan(*o); });
  CLI::App* run = sweep->add_subcommand(
      "run", "Run the jobs not yet in the store (resumes an interrupted sweep)");
  run->add_option("spec", o->spec, "Sweep spec YAML")->required();
  run->add_option("--out", o->out, "Results store (SQLite)")->required();
  run->add_option("--jobs,-j", o->jobs, "Worker processes (default 1)");
  run->add_option("--shard", o->shard, "Only shard i of K (jobs with id % K == i)");
  run->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  run->callback([o, &exit_code] { exit_code = Run(*o); });
  CLI::App* merge = sweep->add_subcommand("merge", "Join shard stores of one spec");
  merge->add_option("inputs", o->inputs, "Shard stores")->required();
  merge->add_option("-o,--out", o->out, "Merged store")->required();
  merge->callback([o, &exit_code] { exit_code = Merge(*o); });
  CLI::App* report =
      sweep->add_subcommand("report", "Success rate and metric quantiles per parameter value");
  report->add_option("store", o->spec, "Results store")->required();
  report->add_option("--csv", o->csv, "Write the summary as CSV");
  report->add_option("--plot", o->plot, "Write plots as PNG");
  report->add_option("--metric", o->metric, "Error metric of the plot (default max_error_m)");
  report->callback([o, &exit_code] { exit_code = Report(*o); });
  CLI::App* rows =
      sweep->add_subcommand("rows", "Print every row but its wall time (compare stores with diff)");
  rows->add_option("store", o->spec, "Results store")->required();
  rows->callback([o, &exit_code] { exit_code = Rows(*o); });
}

}  // namespace dsloc::cli
