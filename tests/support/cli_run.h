// Runs the dsloc program in a child process and captures its exit code, stdout and stderr.
// Source: dsloc CLI tests (POSIX popen with stderr redirected to a file).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace dsloc::testing_cli {

struct CliResult {
  int exit_code;
  std::string out;
  std::string err;
};

inline CliResult RunCli(const std::string& args) {
  // One stderr file per call and process: CTest runs test cases of this program in parallel.
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "dsloc_cli_stderr_" +
                               std::to_string(getpid()) + "_" + std::to_string(++calls) + ".txt";
  const std::string cmd = std::string(DSLOC_CLI) + " " + args + " 2>" + err_file;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  std::remove(err_file.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, ss.str()};
}

}  // namespace dsloc::testing_cli
