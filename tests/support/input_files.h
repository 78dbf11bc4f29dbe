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
