// Test values for the localization key table: a valid value other than the default per key.
// Source: core/localizer/localizer_keys.h.
#pragma once

#include <cmath>

#include "core/localizer/localizer_keys.h"

namespace dsloc::testing_keys {

// In range, not the default, an integer for integer keys, 0/1 for bools, an index for choices.
inline double OtherValue(const LocalizerKey& k) {
  const double d = KeyDefault(k);
  const double big = 1e300;
  switch (k.type) {
    case KeyType::kNumber: {
      const double lo = k.range.lo;
      const double v = k.range.hi < big ? lo + 0.37 * (k.range.hi - lo) : lo + 0.37;
      return v == d ? v + 0.01 : v;
    }
    case KeyType::kInteger: {
      const double v = k.range.lo + 37;
      return v == d ? v + 1 : v;
    }
    case KeyType::kBool:
      return 1.0 - d;
    case KeyType::kChoice:
      return std::fmod(d + 1.0, static_cast<double>(k.choices.size()));
  }
  return d;
}

}  // namespace dsloc::testing_keys
