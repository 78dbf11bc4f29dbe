// JUnit XML for CI test reporters: one testsuite per scenario and seed, one testcase per
// expectation check, a failure carrying the check's expected and actual values, an error for a
// run that could not be done.
// Source: the JUnit XML layout read by Jenkins, GitLab and GitHub test reporters (testsuites,
// testsuite, properties, testcase, failure, error); scenarios/expectations.h (the checks).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/expectations.h"

namespace dsloc {

// One run of one scenario on one seed.
struct JUnitSuite {
  std::string scenario_name;  // the classname of its testcases
  std::string scenario_path;
  std::uint64_t seed = 0;
  std::string trace_hash;  // empty when the run was not done
  double time_s = 0.0;     // wall time of the run
  std::vector<ExpectationResult> checks;
  std::optional<std::string> error;  // the run could not be done: one <error> testcase
};

// The document: <testsuites> with one <testsuite> per entry, in the given order. `commit` goes
// into every suite's properties ("unknown" when the build does not know it). Deterministic apart
// from the times.
std::string JUnitXml(const std::vector<JUnitSuite>& suites, const std::string& commit);

// The git commit this program was built from when the build defines DSLOC_GIT_COMMIT, else
// "unknown".
std::string BuildCommit();

// InputError when `junit` names the same file as one of `inputs` (the report never overwrites
// an input), or is empty.
void CheckJUnitPath(const std::string& junit, const std::vector<std::string>& inputs);

// JUnitXml written to `path` atomically (a temporary beside it, then a rename).
void WriteJUnit(const std::string& path, const std::vector<JUnitSuite>& suites,
                const std::string& commit);

}  // namespace dsloc
