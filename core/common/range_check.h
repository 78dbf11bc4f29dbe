// Range checks of option values: a value outside its stated range is an error naming the key.
// Source: dsloc input rules (key path and what was expected in every message).
#pragma once

#include <string>

namespace dsloc {

// Throws std::invalid_argument "<key>: expected a number in [lo, hi], got v" for a non-finite v
// or one outside [lo, hi].
void RequireNumberIn(double v, double lo, double hi, const std::string& key);

// Throws std::invalid_argument "<key>: expected an integer in [lo, hi], got v" outside [lo, hi].
void RequireIntegerIn(int v, int lo, int hi, const std::string& key);

}  // namespace dsloc
