// Runs gnuplot in a child process and collects its error output.
// Source: POSIX fork/execvp/waitpid, pipe(2); gnuplot 5.4 manual (command line -e).
#include "scenarios/sweep/gnuplot_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/io/input_error.h"

namespace dsloc {

bool GnuplotAvailable() {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string exe = (dir.empty() ? "." : dir) + "/gnuplot";
    if (access(exe.c_str(), X_OK) == 0 && !std::filesystem::is_directory(exe)) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

std::string GnuplotMissingMessage() {
  return "gnuplot is not installed (plots need it): apt-get install gnuplot-nox, or run "
         "tools/install_deps.sh";
}

void RunGnuplot(const std::string& dir, const std::string& script,
                const std::vector<std::pair<std::string, std::string>>& variables) {
  if (!GnuplotAvailable()) throw InputError(GnuplotMissingMessage());
  std::string assign;
  for (const auto& [k, v] : variables) assign += k + "=\"" + v + "\"; ";
  int err[2];
  if (pipe(err) != 0) throw InputError("gnuplot: cannot create a pipe");
  const pid_t pid = fork();
  if (pid < 0) throw InputError("gnuplot: cannot fork");
  if (pid == 0) {
    dup2(err[1], 2);
    dup2(err[1], 1);
    close(err[0]);
    close(err[1]);
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp("gnuplot", "gnuplot", "-e", assign.c_str(), script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(err[1]);
  std::string output;
  char buf[4096];
  ssize_t n = 0;
  while ((n = read(err[0], buf, sizeof buf)) > 0) {
    if (output.size() < 16384) output.append(buf, static_cast<std::size_t>(n));
  }
  close(err[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) throw InputError(GnuplotMissingMessage());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw InputError("gnuplot failed on " + dir + "/" + script + ": " +
                     (output.empty() ? "no message" : output));
  }
}

}  // namespace dsloc
