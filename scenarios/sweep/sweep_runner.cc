// Forked sweep workers with a shared job counter, one SQLite connection each.
// Source: POSIX fork/waitpid/mmap; SQLite "do not carry a connection across fork()".
#include "scenarios/sweep/sweep_runner.h"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <iostream>
#include <thread>

#include "scenarios/sweep/sweep_job.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "sim/trace.h"

namespace dsloc {
namespace {

using Clock = std::chrono::steady_clock;

struct Shared {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<long long> job_ns{0};
  std::atomic<int> failed{0};
};

SweepRow MakeRow(const SweepSpec& spec, const SweepJob& job, const SweepJobResult& r, double wall) {
  SweepRow row;
  row.job_id = job.id;
  row.scenario = spec.scenarios[static_cast<std::size_t>(job.scenario)];
  row.seed = job.seed;
  row.params = spec.points[static_cast<std::size_t>(job.point)];
  row.pass = r.pass;
  row.checks = r.checks;
  const auto& all = SweepMetricNames();
  for (const auto& name : spec.metrics) {
    const auto it = std::find(all.begin(), all.end(), name);
    row.metrics.push_back(r.metrics[static_cast<std::size_t>(it - all.begin())]);
  }
  row.trace_hash = HexDigest(r.trace_hash);
  row.wall_seconds = wall;
  return row;
}

[[noreturn]] void Worker(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                         const std::vector<SweepJob>& pending, const std::string& store_path,
                         Shared& shared) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed sweep takes its workers with it
  try {
    SweepStore store = SweepStore::Open(store_path, false);
    while (true) {
      const int i = shared.next.fetch_add(1);
      if (i >= static_cast<int>(pending.size())) break;
      const SweepJob& job = pending[static_cast<std::size_t>(i)];
      const auto t0 = Clock::now();
      const SweepJobResult r =
          RunSweepJob(bases[static_cast<std::size_t>(job.scenario)],
                      spec.points[static_cast<std::size_t>(job.point)], job.seed);
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0);
      store.Insert(MakeRow(spec, job, r, static_cast<double>(ns.count()) * 1e-9));
      shared.job_ns.fetch_add(ns.count());
      shared.done.fetch_add(1);
    }
  } catch (const std::exception& e) {
    std::cerr << "dsloc sweep: worker " << getpid() << ": " << e.what() << "\n";
    shared.failed.store(1);
    std::cerr.flush();
    _exit(3);
  }
  std::cerr.flush();
  _exit(0);
}

}  // namespace

SweepRunStats RunSweepWorkers(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                              const std::vector<SweepJob>& pending, const std::string& store_path,
                              int workers, const SweepProgress& progress) {
  SweepRunStats stats;
  const auto t0 = Clock::now();
  if (pending.empty()) return stats;
  workers = std::max(1, std::min(workers, static_cast<int>(pending.size())));
  void* mem =
      mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error("mmap failed");
  Shared* shared = new (mem) Shared;
  std::vector<pid_t> children;
  std::cout.flush();
  std::cerr.flush();
  for (int w = 0; w < workers; ++w) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) Worker(spec, bases, pending, store_path, *shared);
    children.push_back(pid);
  }
  int shown = -1;
  std::size_t alive = children.size();
  while (alive > 0) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      --alive;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) stats.failed = true;
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const int done = shared->done.load();
    if (progress && done != shown) {
      progress(done, static_cast<int>(pending.size()),
               std::chrono::duration<double>(Clock::now() - t0).count(), false);
      shown = done;
    }
  }
  stats.finished = shared->done.load();
  stats.job_seconds = static_cast<double>(shared->job_ns.load()) * 1e-9;
  stats.failed = stats.failed || shared->failed.load() != 0;
  stats.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (progress)
    progress(stats.finished, static_cast<int>(pending.size()), stats.wall_seconds, true);
  shared->~Shared();
  munmap(mem, sizeof(Shared));
  return stats;
}

}  // namespace dsloc
