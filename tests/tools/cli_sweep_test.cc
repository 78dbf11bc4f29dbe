// `dsloc sweep` in a child process: plan, strict spec validation, run on 1 and 2 workers and in
// shards (identical rows), resume, merge refusing other specs, report with CSV and PNG.
// Source: dsloc sweep schema (scenarios/sweeps/README.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/cli_run.h"
#include "tests/support/sweep_fixture.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_cli::RunCli;
using testing_sweep::TestDir;
using testing_sweep::TinySpec;
using testing_sweep::Write;

std::string Rows(const std::string& store) {
  const auto r = RunCli("sweep rows " + store);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

std::string Text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(CliSweep, PlanListsJobsInADeterministicOrder) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const auto a = RunCli("sweep plan " + spec);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr("8 jobs"));
  EXPECT_THAT(a.out,
              HasSubstr("0\ttiny.yaml\tseed 1\tcrowd.size=0 thresholds.corruption_percent=30"));
  EXPECT_THAT(a.out,
              HasSubstr("7\ttiny.yaml\tseed 2\tcrowd.size=2 thresholds.corruption_percent=50"));
  EXPECT_EQ(a.out, RunCli("sweep plan " + spec).out);
  const auto j = RunCli("sweep plan " + spec + " --json --shard 1/3");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_THAT(j.out,
              HasSubstr("{\"id\":1,\"scenario\":\"tiny.yaml\",\"overrides\":"
                        "{\"crowd.size\":0,\"thresholds.corruption_percent\":30},\"seed\":2}"));
  EXPECT_THAT(j.out, HasSubstr("{\"id\":4,"));
  EXPECT_THAT(j.out, Not(HasSubstr("{\"id\":2,")));
}

TEST(CliSweep, BadSpecsExitTwoWithFileLineAndKey) {
  const std::string dir = TestDir();
  TinySpec(dir);
  struct Case {
    std::string body, expected;
  };
  const Case cases[] = {
      {"scenarios: [tiny.yaml]\nseeds: [1]\nseedz: 3\n", "seedz"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.corruption_percent: [30, 150]\nseeds: [1]\n",
       "spec_bad.yaml:3:"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.corruption_percent: [30, 150]\nseeds: [1]\n",
       "expected a number in [0, 100]"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.bogus: [1]\nseeds: [1]\n",
       "grid.thresholds.bogus: unknown parameter"},
      {"scenarios: [tiny.yaml]\nlist:\n  - {samples.global: 12.5}\nseeds: [1]\n",
       "an integer in [10, 100000]"},
      {"scenarios: [tiny.yaml]\ngrid: {crowd.size: [5]}\nseeds: [1]\n",
       "the scenario has only 2 pedestrians"},
      {"scenarios: [tiny.yaml]\nseeds: [1, 1]\n", "listed twice"},
      {"scenarios: [tiny.yaml]\nseeds: [1]\nmetrics: [speed]\n", "unknown metric 'speed'"},
      {"scenarios: [missing.yaml]\nseeds: [1]\n", "missing.yaml: cannot open"},
  };
  for (const auto& c : cases) {
    const std::string spec = Write(dir + "spec_bad.yaml", c.body);
    const auto r = RunCli("sweep plan " + spec);
    EXPECT_EQ(r.exit_code, 2) << c.body;
    EXPECT_THAT(r.err, HasSubstr(c.expected)) << c.body;
  }
  EXPECT_EQ(
      RunCli("sweep run " + dir + "spec.yaml --out " + dir + "x.sqlite --shard 3/3").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "x.sqlite"));
}

TEST(CliSweep, RowsAreTheSameWhateverWorkersAndShards) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const auto one = RunCli("sweep run " + spec + " --out " + dir + "one.sqlite --jobs 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.err, HasSubstr("sweep: 8/8 jobs"));
  EXPECT_THAT(one.err, HasSubstr("ETA"));
  const std::string rows = Rows(dir + "one.sqlite");
  EXPECT_EQ(Lines(rows), 9) << rows;  // header + 8 jobs
  // Without walkers there is nothing to corrupt the scan; with two there is.
  EXPECT_THAT(rows, HasSubstr("\"crowd.size\":0"));
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + dir + "two.sqlite --jobs 2 -q").exit_code, 0);
  EXPECT_EQ(Rows(dir + "two.sqlite"), rows);
  for (int i = 0; i < 3; ++i) {
    const auto r = RunCli("sweep run " + spec + " --out " + dir + "s" + std::to_string(i) +
                          ".sqlite -q --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto m = RunCli("sweep merge " + dir + "s0.sqlite " + dir + "s1.sqlite " + dir +
                        "s2.sqlite -o " + dir + "all.sqlite");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_THAT(m.err, HasSubstr("holds 8 of 8 jobs (8 new)"));
  EXPECT_EQ(Rows(dir + "all.sqlite"), rows);
  // Merging again adds nothing and changes nothing.
  EXPECT_EQ(RunCli("sweep merge " + dir + "s1.sqlite -o " + dir + "all.sqlite").exit_code, 0);
  EXPECT_EQ(Rows(dir + "all.sqlite"), rows);
}

TEST(CliSweep, ResumeSkipsFinishedJobsAndOtherSpecsAreRefused) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const std::string store = dir + "r.sqlite";
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + store + " -q --shard 0/2").exit_code, 0);
  EXPECT_EQ(Lines(Rows(store)), 5);
  const auto again = RunCli("sweep run " + spec + " --out " + store);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("8 jobs, 4 already in"));
  const std::string rows = Rows(store);
  EXPECT_EQ(Lines(rows), 9);
  const auto done = RunCli("sweep run " + spec + " --out " + store);
  EXPECT_THAT(done.err, HasSubstr("8 already in " + store + ", running 0"));
  // A different spec (one seed) has another hash: run and merge refuse it, nothing is written.
  const std::string other = TinySpec(dir, "other.yaml", 1);
  const auto refused = RunCli("sweep run " + other + " --out " + store + " -q");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("holds results of another sweep spec"));
  EXPECT_EQ(Rows(store), rows);
  ASSERT_EQ(RunCli("sweep run " + other + " --out " + dir + "o.sqlite -q").exit_code, 0);
  const auto mm = RunCli("sweep merge " + store + " " + dir + "o.sqlite -o " + dir + "m.sqlite");
  EXPECT_EQ(mm.exit_code, 2);
  EXPECT_THAT(mm.err, HasSubstr("refusing to merge different sweeps"));
  EXPECT_FALSE(std::filesystem::exists(dir + "m.sqlite"));
}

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
  const std::string gp = Text(dir + "r.gp"), dat = Text(dir + "r.dat"), svg = Text(dir + "r.svg");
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
  const std::string html = Text(dir + "r.html");
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, HasSubstr("scenarios: [tiny.yaml]"));
  EXPECT_THAT(html, HasSubstr("dsloc commit <code>"));
  EXPECT_THAT(html, Not(HasSubstr("http://www.w3.org/Graphics")));  // no external doctype
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));
  const auto j = RunCli("sweep report " + dir + "r.sqlite --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_THAT(j.out, HasSubstr("\"wilson95\":["));
}

// A key that only a scenario or robot file held runs end to end: lost_after_updates and the
// laser's dropout; sweep job reproduces a row.
TEST(CliSweep, NewlySweepableKeysRunEndToEnd) {
  const std::string dir = TestDir();
  TinySpec(dir);
  const std::string spec = Write(dir + "keys.yaml",
                                 "scenarios: [tiny.yaml]\n"
                                 "grid:\n  lost_after_updates: [1, 5]\n"
                                 "  laser.dropout: [0, 0.3]\n  duration: [2, 3]\n"
                                 "seeds: [1]\nmetrics: [sim_seconds, wrong_published_scans]\n");
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + dir + "k.sqlite -q").exit_code, 0);
  const std::string rows = Rows(dir + "k.sqlite");
  EXPECT_EQ(Lines(rows), 9);
  EXPECT_THAT(rows, HasSubstr("\"duration\":2,\"laser.dropout\":0.3,\"lost_after_updates\":5"));
  EXPECT_THAT(rows, HasSubstr("\t2\t0\t"));  // sim_seconds 2, no wrong published scan
  const auto job = RunCli("sweep job " + dir + "k.sqlite 0");
  EXPECT_THAT(job.out, HasSubstr("job 0: tiny.yaml seed 1 duration=2 laser.dropout=0"));
  EXPECT_THAT(job.out, HasSubstr("sim_seconds = 2.000"));
  const auto bad = RunCli("sweep plan " + Write(dir + "bad.yaml",
                                                "scenarios: [tiny.yaml]\n"
                                                "grid: {laser.dropout: [0, 1.5]}\nseeds: [1]\n"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("jinny.yaml"));
  EXPECT_THAT(bad.err, HasSubstr("dropout: expected a number in [0, 1], got '1.5'"));
}

TEST(CliSweep, RefineAddsPointsOnlyAtTheEdgeAndResumes) {
  const std::string dir = TestDir();
  TinySpec(dir);
  const std::string spec = Write(dir + "drop.yaml",
                                 "scenarios: [tiny.yaml]\n"
                                 "grid: {laser.dropout: [0, 0.3]}\n"
                                 "seeds: {from: 1, count: 2}\nmetrics: [max_error_m]\n");
  const std::string store = dir + "d.sqlite";
  const auto r = RunCli("sweep refine " + spec + " --out " + store +
                        " --axis laser.dropout --to 0.1 --max-seeds 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 0 passes, 0.3 fails: 0.2 is added (the lattice point nearest halfway), then 0.1.
  EXPECT_THAT(r.out, HasSubstr("4 jobs of the spec + "));
  EXPECT_THAT(r.out, HasSubstr("50 % edges along laser.dropout: 1"));
  const std::string rows = Rows(store);
  EXPECT_THAT(rows, HasSubstr("\"laser.dropout\":0.2"));
  EXPECT_THAT(rows, Not(HasSubstr("\"laser.dropout\":0.05")));
  // Again: nothing left to do, the same rows.
  const auto again = RunCli("sweep refine " + spec + " --out " + store +
                            " --axis laser.dropout --to 0.1 --max-seeds 2 -q");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  EXPECT_EQ(Rows(store), rows);
  EXPECT_EQ(
      RunCli("sweep refine " + spec + " --out " + store + " --axis duration --to 1").exit_code, 2);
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
  const std::string before = Text(dir + "foreign.db");
  for (const std::string& cmd :
       {"sweep report " + dir + "foreign.db", "sweep rows " + dir + "foreign.db",
        "sweep run " + TinySpec(dir) + " --out " + dir + "foreign.db -q"}) {
    const auto f = RunCli(cmd);
    EXPECT_EQ(f.exit_code, 2) << cmd;
    EXPECT_THAT(f.err, HasSubstr("not a dsloc sweep store")) << cmd;
  }
  EXPECT_EQ(Text(dir + "foreign.db"), before);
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
