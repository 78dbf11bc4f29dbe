// CheckDeterminism through real child processes: a stand-in program (a shell script given the same
// arguments as dsloc) whose traces differ per process is reported at its first differing row and
// field; identical traces give no difference; a run that exits 2 is an InputError with its stderr.
// The real dsloc is checked end to end in tests/tools/cli_run_determinism_test.cc.
// Source: scenarios/determinism_check.h.
#include "scenarios/determinism_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

// A program `name` running `body` (shell) with $trace set to the --trace argument and $args to
// the other arguments.
std::string Program(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << "#!/bin/sh\n"
                         "trace= args=\n"
                         "while [ $# -gt 0 ]; do\n"
                         "  if [ \"$1\" = --trace ]; then trace=$2; shift\n"
                         "  else args=\"${args:+$args }$1\"; fi\n"
                         "  shift\n"
                         "done\n"
                      << body;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return path;
}

DeterminismCheckOptions With(const std::string& program) {
  DeterminismCheckOptions o;
  o.program = program;
  o.seed = 4;
  o.timeout_seconds = 60;
  return o;
}

TEST(DeterminismCheck, TracesThatDifferPerProcessAreNamedAtTheFirstRowAndField) {
  // Row 1 equal, row 2 carries the process id.
  const std::string p = Program("determinism_pid.sh",
                                "printf '{\"tick\":1,\"t\":0.1}\\n{\"tick\":2,\"pid\":%d}\\n' $$ "
                                "> \"$trace\"\nexit 1\n");
  const DeterminismReport r = CheckDeterminism("x.yaml", With(p));
  EXPECT_EQ(r.rows_first, 2u);
  EXPECT_EQ(r.rows_second, 2u);
  ASSERT_TRUE(r.difference.has_value());
  EXPECT_EQ(r.difference->line, 2u);
  EXPECT_EQ(r.difference->field, "pid");
  EXPECT_NE(r.difference->first, r.difference->second);
}

TEST(DeterminismCheck, IdenticalTracesAndTheArgumentsPassedOn) {
  // Both runs write the arguments they got (but --trace's) as their trace, and one of them keeps
  // a copy of it.
  const std::string copy = ::testing::TempDir() + "determinism_args.jsonl";
  std::filesystem::remove(copy);
  const std::string p = Program("determinism_args.sh",
                                "printf '{\"args\":\"%s\"}\\n' \"$args\" > \"$trace\"\n"
                                "cp \"$trace\" \"" +
                                    copy + "\"\n");
  DeterminismCheckOptions o = With(p);
  o.no_status_switching = true;
  const DeterminismReport r = CheckDeterminism("office.yaml", o);
  EXPECT_FALSE(r.difference.has_value());
  EXPECT_EQ(r.rows_first, 1u);
  std::ifstream in(copy);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "{\"args\":\"run office.yaml --seed 4 --no-status-switching\"}");
  EXPECT_EQ(DeterminismRunCommand("office.yaml", o),
            "dsloc run office.yaml --seed 4 --no-status-switching");
}

TEST(DeterminismCheck, ARunThatExitsTwoIsAnInputErrorWithItsMessage) {
  const std::string p =
      Program("determinism_bad.sh", "echo 'x.yaml:3:1: start: bad' >&2\nexit 2\n");
  try {
    CheckDeterminism("x.yaml", With(p));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.yaml:3:1: start: bad"));
    EXPECT_THAT(e.what(), HasSubstr("exited 2"));
  }
}

TEST(DeterminismCheck, TheTemporaryFolderIsRemoved) {
  const std::string p = Program("determinism_where.sh",
                                "printf '{\"tick\":1}\\n' > \"$trace\"\n"
                                "dirname \"$trace\" > \"" +
                                    ::testing::TempDir() + "determinism_where.txt\"\n");
  CheckDeterminism("x.yaml", With(p));
  std::ifstream in(::testing::TempDir() + "determinism_where.txt");
  std::string dir;
  std::getline(in, dir);
  ASSERT_FALSE(dir.empty());
  EXPECT_FALSE(std::filesystem::exists(dir)) << dir;
}

}  // namespace
}  // namespace dsloc
