// `dsloc sweep report` in a child process: table, CSV, plots, HTML, JSON; stores opened read-only.
// Source: dsloc sweep schema (scenarios/sweeps/README.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/sweep_fixture.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_cli::RunCli;
using testing_sweep::ReadText;
using testing_sweep::TestDir;
using testing_sweep::TinySpec;
using testing_sweep::Write;

TEST(CliSweep, ReportPrintsATableAndWritesCsvAndPng) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + dir + "r.sqlite -q --jobs 2").exit_code, 0);
  const auto r =
      RunCli("sweep report " + dir + "r.sqlite --csv " + dir + "r.csv --plot " + dir + "r.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("tiny.yaml  by crowd.size"));
  EXPECT_THAT(r.out, HasSubstr("tiny.yaml  by thresholds.corruption_percent"));
  EXPECT_THAT(r.out, HasSubstr("8 of 8 jobs finished"));
  std::ifstream csv(dir + "r.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr("scenario,parameter,value,jobs,passed,success_percent,"
                                "final_error_m_n,final_error_m_p10"));
  int n = 0;
  while (std::getline(csv, line)) {
    ++n;
    EXPECT_THAT(line, HasSubstr("tiny.yaml,"));
    EXPECT_THAT(line, HasSubstr(",4,"));  // every parameter value has 4 jobs
  }
  EXPECT_EQ(n, 4);  // 2 parameters x 2 values
  std::ifstream png(dir + "r.png", std::ios::binary);
  std::string magic(4, '\0');
  png.read(magic.data(), 4);
  EXPECT_EQ(magic, "\x89PNG");
  // gnuplot drew it: its script and data stay beside the PNG and the SVG; a heatmap of the two
  // parameters, cells annotated with their Wilson interval.
  const std::string gp = ReadText(dir + "r.gp"), dat = ReadText(dir + "r.dat"),
                    svg = ReadText(dir + "r.svg");
  EXPECT_THAT(gp, HasSubstr("boxxyerror"));
  EXPECT_THAT(gp, HasSubstr("dat = \"r.dat\""));
  EXPECT_THAT(dat, HasSubstr("tiny.yaml: crowd.size thresholds.corruption_percent"));
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(r.out, HasSubstr("best region"));
  EXPECT_THAT(r.out, HasSubstr("per point: success with its Wilson 95 % interval"));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_THAT(e.path().filename().string(), Not(HasSubstr(".tmp"))) << "left behind";
  }
  EXPECT_EQ(RunCli("sweep report " + dir + "r.sqlite --plot " + dir + "r.jpg").exit_code, 2);
  // A plot file that is a FIFO is refused and stays a FIFO; nothing else of that plot is written.
  std::filesystem::remove(dir + "f.svg");
  ASSERT_EQ(::mkfifo((dir + "f.svg").c_str(), 0600), 0);
  const auto fifo = RunCli("sweep report " + dir + "r.sqlite --plot " + dir + "f.png");
  EXPECT_EQ(fifo.exit_code, 2);
  EXPECT_THAT(fifo.err, HasSubstr("not a device or FIFO"));
  EXPECT_TRUE(std::filesystem::is_fifo(dir + "f.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "f.png"));
  EXPECT_EQ(RunCli("sweep report " + dir + "none.sqlite").exit_code, 2);
  // The HTML report: one file, the plot inline, the spec, the commit, no network.
  const auto h = RunCli("sweep report " + dir + "r.sqlite --html " + dir + "r.html");
  ASSERT_EQ(h.exit_code, 0) << h.err;
  const std::string html = ReadText(dir + "r.html");
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, HasSubstr("scenarios: [tiny.yaml]"));
  EXPECT_THAT(html, HasSubstr("dsloc commit <code>"));
  EXPECT_THAT(html, Not(HasSubstr("http://www.w3.org/Graphics")));  // no external doctype
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));
  const auto j = RunCli("sweep report " + dir + "r.sqlite --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_THAT(j.out, HasSubstr("\"wilson95\":["));
}

// Reports never create, change or switch the journal of a file; a locked store says so.
TEST(CliSweep, ReportsOpenStoresReadOnly) {
  const std::string dir = TestDir();
  Write(dir + "empty.sqlite", "");
  const auto e = RunCli("sweep report " + dir + "empty.sqlite");
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_THAT(e.err, HasSubstr("empty results store"));
  EXPECT_EQ(std::filesystem::file_size(dir + "empty.sqlite"), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir + "empty.sqlite-wal"));
  // A foreign database in rollback-journal mode stays so, for report, rows and run.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir + "foreign.db").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(db, "CREATE TABLE t(x); INSERT INTO t VALUES (1)", nullptr, nullptr, nullptr),
      SQLITE_OK);
  sqlite3_close(db);
  const std::string before = ReadText(dir + "foreign.db");
  for (const std::string& cmd :
       {"sweep report " + dir + "foreign.db", "sweep rows " + dir + "foreign.db",
        "sweep run " + TinySpec(dir) + " --out " + dir + "foreign.db -q"}) {
    const auto f = RunCli(cmd);
    EXPECT_EQ(f.exit_code, 2) << cmd;
    EXPECT_THAT(f.err, HasSubstr("not a dsloc sweep store")) << cmd;
  }
  EXPECT_EQ(ReadText(dir + "foreign.db"), before);
  // A store held in an exclusive lock (an sqlite3 session) is reported as locked.
  ASSERT_EQ(sqlite3_open((dir + "foreign.db").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto locked = RunCli("sweep report " + dir + "foreign.db");
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(locked.exit_code, 2);
  EXPECT_THAT(locked.err, HasSubstr("locked by another process"));
}

}  // namespace
}  // namespace dsloc
