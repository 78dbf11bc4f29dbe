// The table of localization keys: each value a `localization:` block or a sweep sets, with type,
// range, default (the struct's), unit and doc. Source: Lee & Chung (2006) Sec. III.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/localizer/localizer_params.h"

namespace dsloc {

enum class KeyType { kNumber, kInteger, kBool, kChoice };

// A closed interval (or half-open at lo) of the values a key accepts, in the key's YAML unit.
struct KeyRange {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool lo_open = false;  // true: value must be > lo
  bool Contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};

// One key. Values cross the table as doubles in the key's YAML unit (degrees where the name ends
// in _deg): an integer as itself, a bool as 0 or 1, a choice as its index in `choices`.
struct LocalizerKey {
  std::string_view name;  // as written in YAML, e.g. "thresholds.corruption_percent"
  KeyType type;
  KeyRange range;                         // kNumber and kInteger only
  std::vector<std::string_view> choices;  // kChoice only
  std::string_view unit;                  // "m", "deg", "%", "m^2" or ""
  std::string_view doc;
  double (*get)(const LocalizerParams&);
  void (*set)(LocalizerParams&, double);
};

// Every key, in the order the reader takes them (grouped by the map they sit in).
const std::vector<LocalizerKey>& LocalizerKeys();
// nullptr for a name that is not in the table.
const LocalizerKey* FindLocalizerKey(std::string_view name);

// The struct default of a key: its value in LocalizerParams{}.
double KeyDefault(const LocalizerKey& k);
// A spread scores spread_candidates x samples.global poses at once: the memory bound on them.
inline constexpr long kMaxSpreadPoses = 2'000'000;
// Empty when p respects the bound, else what spread_candidates must be.
std::string CheckSpreadBound(const LocalizerParams& p);

}  // namespace dsloc
