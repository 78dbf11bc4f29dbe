// Forked seed runs: one child per seed, its result back through a pipe as JSON.
// Source: POSIX fork/pipe/poll/waitpid, Linux prctl(PR_SET_PDEATHSIG); scenarios/checked_run.h.
#include "scenarios/seed_runs.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>

#include "core/io/input_error.h"
#include "scenarios/checked_run.h"
#include "scenarios/run_metrics.h"
#include "sim/trace.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

Json Opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

std::optional<double> OptFrom(const Json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}

// The wire format between a child and the parent (exact doubles, not the printed decimals).
Json ToWire(const SeedRun& r) {
  Json j;
  j["seed"] = r.seed;
  j["pass"] = r.pass;
  Json failed = Json::array();
  for (const ExpectationResult& c : r.failed) failed.push_back({c.name, c.detail});
  j["failed"] = std::move(failed);
  Json checks = Json::array();
  for (const ExpectationResult& c : r.checks) checks.push_back({c.name, c.pass, c.detail});
  j["checks"] = std::move(checks);
  j["wall_seconds"] = r.wall_seconds;
  const PublishedErrorFigures& p = r.published;
  j["published"] = {p.published_scans,      p.grace_scans,          p.wrong_published_scans,
                    Opt(p.worst_error_m),   Opt(p.worst_angle_deg), Opt(p.worst_error_at_s),
                    Opt(p.first_correct_s), p.p16_left_count,       Opt(p.first_wrong_s)};
  j["first_p16_s"] = Opt(r.first_p16_s);
  j["final_error_m"] = Opt(r.final_error_m);
  j["trace_hash"] = r.trace_hash;
  return j;
}

SeedRun FromWire(const Json& j) {
  SeedRun r;
  r.seed = j["seed"].get<std::uint64_t>();
  r.pass = j["pass"].get<bool>();
  for (const Json& c : j["failed"]) {
    r.failed.push_back({c[0].get<std::string>(), false, c[1].get<std::string>()});
  }
  for (const Json& c : j["checks"]) {
    r.checks.push_back({c[0].get<std::string>(), c[1].get<bool>(), c[2].get<std::string>()});
  }
  r.wall_seconds = j["wall_seconds"].get<double>();
  const Json& p = j["published"];
  r.published = {p[0].get<int>(), p[1].get<int>(), p[2].get<int>(), OptFrom(p[3]), OptFrom(p[4]),
                 OptFrom(p[5]),   OptFrom(p[6]),   p[7].get<int>(), OptFrom(p[8])};
  r.first_p16_s = OptFrom(j["first_p16_s"]);
  r.final_error_m = OptFrom(j["final_error_m"]);
  r.trace_hash = j["trace_hash"].get<std::string>();
  return r;
}

SeedRun RunOneSeed(const RunScenario& scenario, std::uint64_t seed,
                   const std::optional<bool>& status_switching) {
  RunOptions o;
  o.seed = seed;
  o.status_switching = status_switching;
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult run = RunAndCheck(scenario, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunMetrics m = MeasureRun(run);
  SeedRun r;
  r.seed = seed;
  r.pass = AllPassed(run.checks);
  r.checks = run.checks;
  r.wall_seconds = wall;
  for (const ExpectationResult& c : run.checks) {
    if (!c.pass) r.failed.push_back(c);
  }
  r.published = m.published;
  r.first_p16_s = m.first_p16_s;
  r.final_error_m = m.final_error_m;
  r.trace_hash = HexDigest(run.trace_hash);
  return r;
}

SeedRun ErrorRun(std::uint64_t seed, const std::string& error) {
  SeedRun r;
  r.seed = seed;
  r.pass = false;
  r.error = error;
  return r;
}

void WriteAll(int fd, const std::string& text) {
  std::size_t at = 0;
  while (at < text.size()) {
    const ssize_t n = write(fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(4);
    at += static_cast<std::size_t>(n);
  }
}

// The child: run, write {"run": ...} or {"error": ..., "input": bool}, exit without unwinding.
[[noreturn]] void Child(int fd, const RunScenario& scenario, std::uint64_t seed,
                        const std::optional<bool>& status_switching) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed parent takes its workers with it
  Json out;
  int code = 0;
  try {
    out["run"] = ToWire(RunOneSeed(scenario, seed, status_switching));
  } catch (const InputError& e) {
    out = {{"error", e.what()}, {"input", true}};
    code = 3;
  } catch (const std::exception& e) {
    out = {{"error", e.what()}, {"input", false}};
    code = 3;
  }
  WriteAll(fd, out.dump());
  close(fd);
  _exit(code);
}

struct Worker {
  pid_t pid = 0;
  int fd = -1;
  std::size_t task = 0;
  std::string text;  // what the child wrote so far
};

}  // namespace

std::vector<std::vector<SeedRun>> RunSeeds(const std::vector<RunScenario>& scenarios,
                                           const std::vector<std::uint64_t>& seeds,
                                           const SeedRunOptions& options) {
  std::vector<std::vector<SeedRun>> out(scenarios.size(), std::vector<SeedRun>(seeds.size()));
  const std::size_t total = scenarios.size() * seeds.size();
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  std::vector<Worker> running;
  std::size_t next = 0;
  int done = 0;
  auto kill_all = [&running] {
    for (const Worker& w : running) {
      kill(w.pid, SIGKILL);
      waitpid(w.pid, nullptr, 0);
      close(w.fd);
    }
  };
  while (next < total || !running.empty()) {
    while (running.size() < jobs && next < total) {
      int p[2];
      if (pipe(p) != 0) {
        kill_all();
        throw std::runtime_error("pipe failed");
      }
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = fork();
      if (pid < 0) {
        kill_all();
        throw std::runtime_error("fork failed");
      }
      const RunScenario& s = scenarios[next / seeds.size()];
      if (pid == 0) {
        close(p[0]);
        Child(p[1], s, seeds[next % seeds.size()], options.status_switching);
      }
      close(p[1]);
      running.push_back({pid, p[0], next++, ""});
    }
    std::vector<pollfd> fds;
    for (const Worker& w : running) fds.push_back({w.fd, POLLIN, 0});
    if (poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) {
      kill_all();
      throw std::runtime_error("poll failed");
    }
    for (std::size_t i = fds.size(); i-- > 0;) {
      if (fds[i].revents == 0) continue;
      Worker& w = running[i];
      char buf[4096];
      const ssize_t n = read(w.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.text.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      close(w.fd);
      int status = 0;
      waitpid(w.pid, &status, 0);
      const Worker finished = w;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      const RunScenario& s = scenarios[finished.task / seeds.size()];
      const std::uint64_t seed = seeds[finished.task % seeds.size()];
      const std::string who = s.sim.file + " seed " + std::to_string(seed) + ": ";
      const Json j = Json::parse(finished.text, nullptr, /*allow_exceptions=*/false);
      SeedRun& r = out[finished.task / seeds.size()][finished.task % seeds.size()];
      if (!j.is_object() || (!j.contains("run") && !j.contains("error"))) {
        const std::string how = WIFSIGNALED(status)
                                    ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exit " + std::to_string(WEXITSTATUS(status));
        const std::string what = who + "the worker died without a result (" + how + ")";
        if (!options.keep_errors) {
          kill_all();
          throw std::runtime_error(what);
        }
        r = ErrorRun(seed, what);
      } else if (j.contains("error")) {
        const std::string what = j["error"].get<std::string>();
        const bool input = j["input"].get<bool>();
        if (!options.keep_errors) {
          kill_all();
          if (input) throw InputError(what);
          throw std::runtime_error(who + what);
        }
        r = ErrorRun(seed, input ? what : who + what);
      } else {
        r = FromWire(j["run"]);
      }
      ++done;
      if (options.progress) options.progress(done, static_cast<int>(total), s, r);
    }
  }
  return out;
}

SeedRunTotals TotalOverSeeds(const std::vector<SeedRun>& runs) {
  SeedRunTotals t;
  std::vector<double> first_correct;
  for (const SeedRun& r : runs) {
    const PublishedErrorFigures& p = r.published;
    ++t.seeds;
    t.passed += r.pass ? 1 : 0;
    t.published_scans += p.published_scans;
    t.wrong_published_scans += p.wrong_published_scans;
    t.seeds_with_wrong += p.wrong_published_scans > 0 ? 1 : 0;
    t.p16_left_count += p.p16_left_count;
    if (p.worst_error_m)
      t.worst_error_m = std::max(t.worst_error_m.value_or(0.0), *p.worst_error_m);
    if (p.worst_angle_deg) {
      t.worst_angle_deg = std::max(t.worst_angle_deg.value_or(0.0), *p.worst_angle_deg);
    }
    if (p.first_correct_s) {
      first_correct.push_back(*p.first_correct_s);
    } else {
      ++t.never_correct;
    }
  }
  if (!first_correct.empty()) {
    std::sort(first_correct.begin(), first_correct.end());
    const std::size_t n = first_correct.size();
    t.median_first_correct_s =
        n % 2 ? first_correct[n / 2] : 0.5 * (first_correct[n / 2 - 1] + first_correct[n / 2]);
  }
  return t;
}

}  // namespace dsloc
