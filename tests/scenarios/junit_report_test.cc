// JUnit XML: the structure the common readers accept (testsuites > testsuite with counts that
// match its testcases, properties, a message on every failure and error, non-negative times).
// Source: scenarios/junit_report.h.
#include "scenarios/junit_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <string>

#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

pugi::xml_document Parse(const std::string& xml) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_string(xml.c_str());
  EXPECT_TRUE(r) << r.description() << "\n" << xml;
  return doc;
}

std::string Property(const pugi::xml_node suite, const std::string& name) {
  for (const pugi::xml_node p : suite.child("properties").children("property")) {
    if (p.attribute("name").value() == name) return p.attribute("value").value();
  }
  return "(missing)";
}

// The counts of a suite agree with its testcases; every time is a non-negative number.
void ExpectConsistent(const pugi::xml_node suite) {
  int tests = 0, failures = 0, errors = 0;
  for (const pugi::xml_node tc : suite.children("testcase")) {
    ++tests;
    EXPECT_FALSE(std::string(tc.attribute("name").value()).empty());
    EXPECT_FALSE(std::string(tc.attribute("classname").value()).empty());
    EXPECT_GE(tc.attribute("time").as_double(-1), 0.0);
    if (const pugi::xml_node f = tc.child("failure")) {
      ++failures;
      EXPECT_FALSE(std::string(f.attribute("message").value()).empty());
    }
    if (const pugi::xml_node e = tc.child("error")) {
      ++errors;
      EXPECT_FALSE(std::string(e.attribute("message").value()).empty());
    }
  }
  EXPECT_EQ(suite.attribute("tests").as_int(-1), tests);
  EXPECT_EQ(suite.attribute("failures").as_int(-1), failures);
  EXPECT_EQ(suite.attribute("errors").as_int(-1), errors);
  EXPECT_GE(suite.attribute("time").as_double(-1), 0.0);
}

std::vector<JUnitSuite> ThreeSuites() {
  JUnitSuite pass{
      "office",    "a/office.yaml", 1, "abc123", 0.25, {{"marking sequence", true, "ok"}},
      std::nullopt};
  JUnitSuite fail{"office",
                  "a/office.yaml",
                  2,
                  "def456",
                  0.5,
                  {{"marking sequence", true, "ok"},
                   {"final position error", false, "expected < 0.001 m, got 0.042 m"}},
                  std::nullopt};
  JUnitSuite error{"office", "a/office.yaml", 3, "", 0.0, {}, "goals[0]: outside the map"};
  return {pass, fail, error};
}

TEST(JUnitReport, SuitesCasesFailuresAndErrorsAsReadersExpect) {
  const pugi::xml_document doc = Parse(JUnitXml(ThreeSuites(), "unknown"));
  const pugi::xml_node root = doc.document_element();
  EXPECT_STREQ(root.name(), "testsuites");
  EXPECT_EQ(root.attribute("tests").as_int(), 4);
  EXPECT_EQ(root.attribute("failures").as_int(), 1);
  EXPECT_EQ(root.attribute("errors").as_int(), 1);
  std::vector<pugi::xml_node> suites;
  for (const pugi::xml_node s : root.children("testsuite")) suites.push_back(s);
  ASSERT_EQ(suites.size(), 3u);
  for (const pugi::xml_node s : suites) ExpectConsistent(s);
  EXPECT_STREQ(suites[0].attribute("name").value(), "office seed 1");
  EXPECT_EQ(Property(suites[0], "seed"), "1");
  EXPECT_EQ(Property(suites[0], "trace_hash"), "abc123");
  EXPECT_EQ(Property(suites[0], "scenario"), "a/office.yaml");
  EXPECT_EQ(Property(suites[0], "commit"), "unknown");
  EXPECT_FALSE(suites[0].child("testcase").child("failure"));
  const pugi::xml_node failed =
      suites[1].find_child_by_attribute("testcase", "name", "final position error");
  EXPECT_STREQ(failed.attribute("classname").value(), "office");
  EXPECT_THAT(failed.child("failure").attribute("message").value(),
              HasSubstr("expected < 0.001 m, got 0.042 m"));
  EXPECT_THAT(suites[2].child("testcase").child("error").attribute("message").value(),
              HasSubstr("outside the map"));
  EXPECT_EQ(Property(suites[2], "trace_hash"), "none");
}

TEST(JUnitReport, DeterministicApartFromTimesAndEscaped) {
  std::vector<JUnitSuite> a = ThreeSuites();
  a[1].checks[1].detail = "expected < 1 m & \"quoted\" > 0, got <2> m";
  std::vector<JUnitSuite> b = a;
  EXPECT_EQ(JUnitXml(a, "c0ffee"), JUnitXml(b, "c0ffee"));
  const pugi::xml_document doc = Parse(JUnitXml(a, "c0ffee"));
  const pugi::xml_node f = doc.document_element()
                               .find_child_by_attribute("testsuite", "name", "office seed 2")
                               .find_child_by_attribute("testcase", "name", "final position error")
                               .child("failure");
  EXPECT_THAT(f.attribute("message").value(), HasSubstr("& \"quoted\" > 0, got <2> m"));
  EXPECT_EQ(Property(doc.document_element().child("testsuite"), "commit"), "c0ffee");
}

TEST(JUnitReport, RefusesToOverwriteAnInput) {
  const std::string in = testing_files::WriteTemp("junit_in.yaml", "x: 1\n");
  EXPECT_THAT(testing_files::InputErrorOf([](const std::string& p) { CheckJUnitPath(p, {p}); }, in),
              HasSubstr("is the input"));
  EXPECT_THAT(testing_files::InputErrorOf([&in](const std::string& p) { CheckJUnitPath(p, {in}); },
                                          ::testing::TempDir() + "./junit_in.yaml"),
              HasSubstr("is the input"));
  EXPECT_EQ(testing_files::InputErrorOf([&in](const std::string& p) { CheckJUnitPath(p, {in}); },
                                        ::testing::TempDir() + "junit_out.xml"),
            "no error");
  EXPECT_THAT(
      testing_files::InputErrorOf([&in](const std::string& p) { CheckJUnitPath(p, {in}); }, ""),
      HasSubstr("expected a file name"));
}

TEST(JUnitReport, WrittenAtomically) {
  const std::string out = ::testing::TempDir() + "junit_written.xml";
  WriteJUnit(out, ThreeSuites(), "unknown");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(out.c_str()));
  EXPECT_STREQ(doc.document_element().name(), "testsuites");
}

}  // namespace
}  // namespace dsloc
