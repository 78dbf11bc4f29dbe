// `dsloc run --junit FILE`: the report of a passing and a failing run and of a --seeds run parses
// with pugixml into the structure JUnit readers accept; the report never overwrites an input; a
// child's input error becomes an <error> testcase (exit 2).
// Source: README.md (`dsloc run --junit`); scenarios/junit_report.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <pugixml.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

std::string Scenario(const std::string& name, const std::string& body) {
  return testing_files::OfficeScenario(name, 2, body);
}

std::string Property(const pugi::xml_node suite, const std::string& name) {
  for (const pugi::xml_node p : suite.child("properties").children("property")) {
    if (p.attribute("name").value() == name) return p.attribute("value").value();
  }
  return "(missing)";
}

// The suites of a report, each checked: counts match the testcases, messages, times >= 0.
std::vector<pugi::xml_node> Suites(const pugi::xml_document& doc) {
  const pugi::xml_node root = doc.document_element();
  EXPECT_STREQ(root.name(), "testsuites");
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node s : root.children("testsuite")) {
    int tests = 0, failures = 0, errors = 0;
    for (const pugi::xml_node tc : s.children("testcase")) {
      ++tests;
      EXPECT_GE(tc.attribute("time").as_double(-1), 0.0);
      EXPECT_FALSE(std::string(tc.attribute("name").value()).empty());
      if (tc.child("failure")) {
        ++failures;
        EXPECT_FALSE(std::string(tc.child("failure").attribute("message").value()).empty());
      }
      if (tc.child("error")) {
        ++errors;
        EXPECT_FALSE(std::string(tc.child("error").attribute("message").value()).empty());
      }
    }
    EXPECT_EQ(s.attribute("tests").as_int(-1), tests);
    EXPECT_EQ(s.attribute("failures").as_int(-1), failures);
    EXPECT_EQ(s.attribute("errors").as_int(-1), errors);
    EXPECT_GE(s.attribute("time").as_double(-1), 0.0);
    EXPECT_EQ(Property(s, "commit").empty(), false);
    out.push_back(s);
  }
  return out;
}

// The file's text with every time="..." attribute blanked.
std::string WithoutTimes(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return std::regex_replace(ss.str(), std::regex("time=\"[0-9.]+\""), "time=\"\"");
}

TEST(CliRunJUnit, PassingAndFailingRun) {
  const std::string ok = Scenario("junit_ok.yaml", "");
  const std::string out = ::testing::TempDir() + "junit_ok.xml";
  auto r = RunCli("run " + ok + " --junit " + out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(out.c_str())) << out;
  auto suites = Suites(doc);
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_STREQ(suites[0].attribute("name").value(), "junit_ok seed 1");
  EXPECT_EQ(suites[0].attribute("failures").as_int(), 0);
  EXPECT_GE(suites[0].attribute("tests").as_int(), 1);
  EXPECT_EQ(Property(suites[0], "seed"), "1");
  EXPECT_EQ(Property(suites[0], "scenario"), ok);
  EXPECT_EQ(Property(suites[0], "trace_hash").size(), 16u);
  EXPECT_STREQ(suites[0].child("testcase").attribute("classname").value(), "junit_ok");

  // An impossible bound: the final position error below 1 nm.
  const std::string bad =
      Scenario("junit_bad.yaml", "expect:\n  pose_error: {final_below: 1e-9}\n");
  const std::string bad_out = ::testing::TempDir() + "junit_bad.xml";
  r = RunCli("run " + bad + " --seed 4 --junit " + bad_out);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  ASSERT_TRUE(doc.load_file(bad_out.c_str()));
  suites = Suites(doc);
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_STREQ(suites[0].attribute("name").value(), "junit_bad seed 4");
  EXPECT_EQ(suites[0].attribute("failures").as_int(), 1);
  bool found = false;
  for (const pugi::xml_node tc : suites[0].children("testcase")) {
    if (!tc.child("failure")) continue;
    found = true;
    EXPECT_THAT(tc.child("failure").attribute("message").value(), HasSubstr(" m"));
  }
  EXPECT_TRUE(found);
}

TEST(CliRunJUnit, SeedsRunOneSuitePerSeed) {
  const std::string ok = Scenario("junit_seeds.yaml", "");
  const std::string out = ::testing::TempDir() + "junit_seeds.xml";
  const auto r = RunCli("run " + ok + " --seeds 1-3 --jobs 2 --junit " + out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(out.c_str()));
  const auto suites = Suites(doc);
  ASSERT_EQ(suites.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(std::string(suites[i].attribute("name").value()),
              "junit_seeds seed " + std::to_string(i + 1));
    EXPECT_EQ(Property(suites[i], "seed"), std::to_string(i + 1));
    EXPECT_EQ(Property(suites[i], "trace_hash").size(), 16u);
  }
  // Apart from the times, the report does not depend on the number of workers.
  const std::string one = ::testing::TempDir() + "junit_seeds_one.xml";
  EXPECT_EQ(RunCli("run " + ok + " --seeds 1-3 --jobs 1 --junit " + one).exit_code, 0);
  EXPECT_EQ(WithoutTimes(one), WithoutTimes(out));
}

TEST(CliRunJUnit, ChildInputErrorBecomesAnErrorTestcase) {
  const std::string goal = Scenario("junit_goal.yaml", "behaviour: {goals: [[12.0, 2.5]]}\n");
  const std::string out = ::testing::TempDir() + "junit_goal.xml";
  const auto r = RunCli("run " + goal + " --seeds 1-2 --junit " + out);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("is outside the map"));
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(out.c_str()));
  const auto suites = Suites(doc);
  ASSERT_EQ(suites.size(), 2u);
  for (const pugi::xml_node s : suites) {
    EXPECT_EQ(s.attribute("errors").as_int(), 1);
    EXPECT_THAT(s.child("testcase").child("error").attribute("message").value(),
                HasSubstr("is outside the map"));
  }
}

TEST(CliRunJUnit, SingleRunThatCannotStartIsAnError) {
  const std::string goal = Scenario("junit_goal1.yaml", "behaviour: {goals: [[12.0, 2.5]]}\n");
  const std::string out = ::testing::TempDir() + "junit_goal1.xml";
  const auto r = RunCli("run " + goal + " --seed 2 --junit " + out);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(out.c_str()));
  const auto suites = Suites(doc);
  ASSERT_EQ(suites.size(), 1u);
  EXPECT_STREQ(suites[0].attribute("name").value(), "junit_goal1 seed 2");
  EXPECT_THAT(suites[0].child("testcase").child("error").attribute("message").value(),
              HasSubstr("is outside the map"));
}

TEST(CliRunJUnit, NeverOntoAnInput) {
  const std::string ok = Scenario("junit_self.yaml", "");
  const auto r = RunCli("run " + ok + " --junit " + ok);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--junit " + ok + ": is the input"));
  EXPECT_EQ(RunCli("run " + ok + " --seeds 1-2 --junit " + ok).exit_code, 2);
}

}  // namespace
}  // namespace dsloc
