// Test helpers for input files: write a temporary file, and the InputError message of a load.
// Source: dsloc tests (inputs are built inline, errors compared by substring).
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/io/input_error.h"

namespace dsloc::testing_files {

// Writes `text` to a file `name` in the test's temporary folder and returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// A closed-loop scenario file `name`: PSR2 in the office from a known start at (3, 2.5, 0) for
// `duration` s, then `tail` as given (e.g. an `expect:` block). Returns its path.
inline std::string OfficeScenario(const std::string& name, double duration,
                                  const std::string& tail) {
  return WriteTemp(
      name, std::string("world: ") + DSLOC_SOURCE_DIR +
                "/sim/worlds/office.yaml\nrobot: " + DSLOC_SOURCE_DIR +
                "/robots/psr2.yaml\nstart: [3.0, 2.5, 0]\nduration: " + std::to_string(duration) +
                "\nlocalization: {initial_pose: known}\n" + tail);
}

// The message of the InputError that `load(path)` throws, or "no error".
template <typename Load>
std::string InputErrorOf(Load load, const std::string& path) {
  try {
    load(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace dsloc::testing_files
