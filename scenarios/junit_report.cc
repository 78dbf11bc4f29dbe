// JUnit XML through pugixml: suites, properties, testcases, failures and errors.
// Source: scenarios/junit_report.h.
#include "scenarios/junit_report.h"

#include <cstdio>
#include <filesystem>
#include <pugixml.hpp>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::string Seconds(const double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s < 0 ? 0.0 : s);
  return buf;
}

void AddProperty(pugi::xml_node props, const char* name, const std::string& value) {
  pugi::xml_node p = props.append_child("property");
  p.append_attribute("name") = name;
  p.append_attribute("value") = value.c_str();
}

void AddSuite(pugi::xml_node root, const JUnitSuite& s, const std::string& commit) {
  const std::string name = s.scenario_name + " seed " + std::to_string(s.seed);
  int tests = 0, failures = 0, errors = 0;
  if (s.error) {
    tests = 1;
    errors = 1;
  } else {
    for (const ExpectationResult& c : s.checks) {
      ++tests;
      failures += c.pass ? 0 : 1;
    }
  }
  pugi::xml_node suite = root.append_child("testsuite");
  suite.append_attribute("name") = name.c_str();
  suite.append_attribute("tests") = tests;
  suite.append_attribute("failures") = failures;
  suite.append_attribute("errors") = errors;
  suite.append_attribute("skipped") = 0;
  suite.append_attribute("time") = Seconds(s.time_s).c_str();
  pugi::xml_node props = suite.append_child("properties");
  AddProperty(props, "seed", std::to_string(s.seed));
  AddProperty(props, "trace_hash", s.trace_hash.empty() ? "none" : s.trace_hash);
  AddProperty(props, "scenario", s.scenario_path);
  AddProperty(props, "commit", commit.empty() ? "unknown" : commit);
  if (s.error) {
    pugi::xml_node tc = suite.append_child("testcase");
    tc.append_attribute("name") = "run";
    tc.append_attribute("classname") = s.scenario_name.c_str();
    tc.append_attribute("time") = Seconds(s.time_s).c_str();
    pugi::xml_node e = tc.append_child("error");
    e.append_attribute("message") = s.error->c_str();
    e.append_child(pugi::node_pcdata).set_value(s.error->c_str());
    return;
  }
  for (const ExpectationResult& c : s.checks) {
    pugi::xml_node tc = suite.append_child("testcase");
    tc.append_attribute("name") = c.name.c_str();
    tc.append_attribute("classname") = s.scenario_name.c_str();
    // The checks are judged together after the run: no time of their own.
    tc.append_attribute("time") = "0.000";
    if (!c.pass) {
      pugi::xml_node f = tc.append_child("failure");
      f.append_attribute("message") = (c.name + ": " + c.detail).c_str();
      f.append_child(pugi::node_pcdata).set_value(c.detail.c_str());
    }
  }
}

}  // namespace

std::string JUnitXml(const std::vector<JUnitSuite>& suites, const std::string& commit) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("testsuites");
  int tests = 0, failures = 0, errors = 0;
  double time_s = 0.0;
  for (const JUnitSuite& s : suites) {
    AddSuite(root, s, commit);
    const pugi::xml_node last = root.last_child();
    tests += last.attribute("tests").as_int();
    failures += last.attribute("failures").as_int();
    errors += last.attribute("errors").as_int();
    time_s += s.time_s < 0 ? 0.0 : s.time_s;
  }
  root.append_attribute("name") = "dsloc run";
  root.append_attribute("tests") = tests;
  root.append_attribute("failures") = failures;
  root.append_attribute("errors") = errors;
  root.append_attribute("time") = Seconds(time_s).c_str();
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

std::string BuildCommit() {
#ifdef DSLOC_GIT_COMMIT
  return DSLOC_GIT_COMMIT;
#else
  return "unknown";
#endif
}

void CheckJUnitPath(const std::string& junit, const std::vector<std::string>& inputs) {
  if (junit.empty()) throw InputError("--junit: expected a file name, got an empty one");
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(junit, ec);
  for (const std::string& in : inputs) {
    const bool same =
        fs::exists(junit) ? fs::equivalent(junit, in, ec) : fs::weakly_canonical(in, ec) == out;
    if (same) {
      throw InputError("--junit " + junit + ": is the input " + in +
                       "; expected a new file name for the report");
    }
  }
}

void WriteJUnit(const std::string& path, const std::vector<JUnitSuite>& suites,
                const std::string& commit) {
  WriteFileAtomically(path, JUnitXml(suites, commit));
}

}  // namespace dsloc
