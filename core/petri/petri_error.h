// The error type of the Petri net engine: an invalid net, a disabled firing or a broken invariant.
// Source: dsloc house rule "violations are reported as errors, not asserted silently".
#pragma once

#include <stdexcept>

namespace dsloc {

class PetriNetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dsloc
