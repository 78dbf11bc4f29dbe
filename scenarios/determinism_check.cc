// Two runs of one scenario in separate processes and their traces compared.
// Source: POSIX posix_spawn (file actions for stdout/stderr), waitpid, mkdtemp.
#include "scenarios/determinism_check.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/io/input_error.h"

extern char** environ;

namespace dsloc {
namespace {

// A fresh folder under the system's temporary folder, removed with everything in it.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "dsloc-determinism-XXXXXX");
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder: " + std::string(strerror(errno)));
    }
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::vector<std::string> RunArguments(const std::string& scenario_path,
                                      const DeterminismCheckOptions& o) {
  std::vector<std::string> args = {o.program, "run", scenario_path};
  if (o.seed) {
    args.push_back("--seed");
    args.push_back(std::to_string(*o.seed));
  }
  if (o.no_status_switching) args.push_back("--no-status-switching");
  return args;
}

pid_t Spawn(std::vector<std::string> args, const std::filesystem::path& trace,
            const std::filesystem::path& log) {
  args.push_back("--trace");
  args.push_back(trace.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + args[0] + ": " + std::string(strerror(rc)));
  }
  return pid;
}

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Waits for both children; kills both when the time is up. Returns the wait statuses.
std::array<int, 2> WaitBoth(const std::array<pid_t, 2>& pids, double timeout_s) {
  std::array<int, 2> status = {0, 0};
  std::array<bool, 2> done = {false, false};
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  while (!done[0] || !done[1]) {
    for (int k = 0; k < 2; ++k) {
      if (done[k]) continue;
      const pid_t r = ::waitpid(pids[k], &status[k], WNOHANG);
      if (r == pids[k] || (r < 0 && errno != EINTR)) done[k] = true;
    }
    if (done[0] && done[1]) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (int k = 0; k < 2; ++k) {
        if (done[k]) continue;
        ::kill(pids[k], SIGKILL);
        ::waitpid(pids[k], &status[k], 0);
      }
      throw std::runtime_error("the two runs did not finish within " +
                               std::to_string(static_cast<int>(timeout_s)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

}  // namespace

std::string DeterminismRunCommand(const std::string& scenario_path,
                                  const DeterminismCheckOptions& options) {
  std::string out = "dsloc";
  const std::vector<std::string> args = RunArguments(scenario_path, options);
  for (std::size_t i = 1; i < args.size(); ++i) out += " " + args[i];
  return out;
}

DeterminismReport CheckDeterminism(const std::string& scenario_path,
                                   const DeterminismCheckOptions& options) {
  if (!(options.timeout_seconds > 0.0)) throw InputError("determinism check: timeout must be > 0");
  const TempFolder dir;
  const std::vector<std::string> args = RunArguments(scenario_path, options);
  std::array<pid_t, 2> pids = {0, 0};
  pids[0] = Spawn(args, dir.path() / "run1.jsonl", dir.path() / "run1.err");
  try {
    pids[1] = Spawn(args, dir.path() / "run2.jsonl", dir.path() / "run2.err");
  } catch (...) {
    ::kill(pids[0], SIGKILL);
    ::waitpid(pids[0], nullptr, 0);
    throw;
  }
  const std::array<int, 2> status = WaitBoth(pids, options.timeout_seconds);
  for (int k = 0; k < 2; ++k) {
    const int s = status[k];
    if (WIFEXITED(s) && (WEXITSTATUS(s) == 0 || WEXITSTATUS(s) == 1)) continue;
    std::string err = ReadAll(dir.path() / ("run" + std::to_string(k + 1) + ".err"));
    while (!err.empty() && err.back() == '\n') err.pop_back();
    const std::string how = WIFEXITED(s) ? "exited " + std::to_string(WEXITSTATUS(s))
                                         : "was killed by signal " + std::to_string(WTERMSIG(s));
    const std::string message = "determinism check: run " + std::to_string(k + 1) + " (" +
                                DeterminismRunCommand(scenario_path, options) + ") " + how +
                                (err.empty() ? "" : ": " + err);
    if (WIFEXITED(s) && WEXITSTATUS(s) == 2) throw InputError(message);
    throw std::runtime_error(message);
  }
  const std::string first = ReadAll(dir.path() / "run1.jsonl");
  const std::string second = ReadAll(dir.path() / "run2.jsonl");
  DeterminismReport report;
  report.rows_first = TraceRowCount(first);
  report.rows_second = TraceRowCount(second);
  report.difference = FirstTraceDifference(first, second);
  return report;
}

}  // namespace dsloc
