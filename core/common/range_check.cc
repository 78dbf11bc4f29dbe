// Range checks of option values: a value outside its stated range is an error naming the key.
// Source: dsloc input rules (key path and what was expected in every message).
#include "core/common/range_check.h"

#include <cmath>
#include <stdexcept>

namespace dsloc {

void RequireNumberIn(double v, double lo, double hi, const std::string& key) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(key + ": expected a number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(v));
  }
}

void RequireIntegerIn(int v, int lo, int hi, const std::string& key) {
  if (v < lo || v > hi) {
    throw std::invalid_argument(key + ": expected an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(v));
  }
}

}  // namespace dsloc
