// The one error type for bad input files (YAML, maps, logs): carries file, key path or line.
// Source: dsloc house rule "bad input gets a clear error"; the CLI maps it to exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace dsloc {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dsloc
