// `dsloc sweep`: plan, run (N workers, shard i/K, resumable), merge, rows; report, job and refine
// live beside it (cmd_sweep_report.cc, cmd_sweep_refine.cc).
// Source: dsloc CLI conventions (exit 0 ok, 1 failed, 2 bad input); scenarios/sweeps/README.md.
#include "tools/cmd_sweep.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "core/io/input_error.h"
#include "dsloc_commit.h"
#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_merge.h"
#include "scenarios/sweep/sweep_runner.h"
#include "scenarios/sweep/sweep_spec.h"
#include "scenarios/sweep/sweep_store.h"
#include "sim/trace.h"
#include "tools/cli_common.h"
#include "tools/cmd_sweep_parts.h"

namespace dsloc::cli {
namespace {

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

std::string Duration(double s) {
  char buf[64];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

void PrintProgress(int done, int total, double elapsed, bool tty) {
  const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "sweep: %d/%d jobs (%.0f %%), %s elapsed, ETA %s", done, total,
                total ? 100.0 * done / total : 100.0, Duration(elapsed).c_str(),
                done > 0 ? Duration(eta).c_str() : "?");
  std::cerr << (tty ? "\r" : "") << buf << (tty ? "" : "\n") << std::flush;
}

}  // namespace

SweepProgress StderrProgress() {
  struct State {
    bool tty = isatty(2) != 0;
    int shown = -1;
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  };
  auto st = std::make_shared<State>();
  return [st](int done, int total, double elapsed, bool last) {
    if (last) {
      if (st->shown != done) {
        PrintProgress(done, total, elapsed, st->tty);
        if (st->tty) std::cerr << "\n";
      }
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (done != st->shown && (now - st->last > std::chrono::seconds(1) || st->tty)) {
      PrintProgress(done, total, elapsed, st->tty);
      st->shown = done;
      st->last = now;
    }
  };
}

SweepMeta MetaOf(const SweepSpec& spec, std::size_t jobs) {
  SweepMeta m;
  m.spec_hash = HexDigest(spec.hash);
  m.spec_file = spec.file;
  m.parameters = spec.parameters;
  m.metrics = spec.metrics;
  m.jobs = static_cast<std::int64_t>(jobs);
  std::ifstream in(spec.file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  m.spec_text = text.str();
  m.commit = kDslocCommit;
  return m;
}

bool RunPending(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                const std::vector<SweepJob>& pending, const SweepCliOptions& o) {
  const SweepRunStats st =
      RunSweepWorkers(spec, bases, pending, o.out, o.jobs, o.quiet ? nullptr : StderrProgress());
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
  }
  return !st.failed;
}

namespace {

int Plan(const SweepCliOptions& o) {
  const SweepSpec spec = LoadSweepSpec(o.spec);
  const Shard sh = ParseShard(o.shard);
  const auto jobs = ShardJobs(PlanSweep(spec), sh.index, sh.count);
  if (o.json) {
    Json list = Json::array();
    for (const auto& j : jobs) {
      Json job;
      job["id"] = j.id;
      job["scenario"] = spec.scenarios[static_cast<std::size_t>(j.scenario)];
      job["overrides"] = PointToJson(spec.points[static_cast<std::size_t>(j.point)]);
      job["seed"] = j.seed;
      list.push_back(std::move(job));
    }
    Json out;
    out["spec"] = spec.file;
    out["spec_hash"] = HexDigest(spec.hash);
    out["jobs"] = std::move(list);
    std::cout << JsonText(out) << "\n";
    return kExitOk;
  }
  std::cout << "sweep " << spec.file << ": spec hash " << HexDigest(spec.hash) << ", "
            << jobs.size() << " jobs" << (o.shard.empty() ? "" : " in shard " + o.shard) << "\n";
  for (const auto& j : jobs) {
    std::cout << j.id << "\t" << spec.scenarios[static_cast<std::size_t>(j.scenario)] << "\tseed "
              << j.seed << "\t" << FormatPoint(spec.points[static_cast<std::size_t>(j.point)])
              << "\n";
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
  return RunPending(spec, bases, pending, o) ? kExitOk : kExitFailed;
}

int Merge(const SweepCliOptions& o) {
  const SweepMergeResult r = MergeSweepStores(o.inputs, o.out);
  std::cerr << "sweep merge: " << o.out << " holds " << r.rows << " of " << r.jobs << " jobs ("
            << r.added << " new)\n";
  return kExitOk;
}

int Rows(const SweepCliOptions& o) {
  const SweepStore s = SweepStore::OpenReadOnly(o.spec);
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
  AddSweepReportCommands(sweep, o, exit_code);
  AddSweepRefineCommand(sweep, o, exit_code);
  CLI::App* rows =
      sweep->add_subcommand("rows", "Print every row but its wall time (compare stores with diff)");
  rows->add_option("store", o->spec, "Results store")->required();
  rows->callback([o, &exit_code] { exit_code = Rows(*o); });
}

}  // namespace dsloc::cli
