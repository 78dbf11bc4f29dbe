// Reading a localizer step in tests: whether a place of the localization net is marked.
// Source: tests only (core/localizer/discrete_status_localizer.h, LocalizerStep::marking).
#pragma once

#include <algorithm>
#include <string>

#include "core/localizer/discrete_status_localizer.h"

namespace dsloc::testing_steps {

// True when `place` (e.g. "P16") is among the step's marked places.
inline bool Marked(const LocalizerStep& step, const std::string& place) {
  return std::find(step.marking.begin(), step.marking.end(), place) != step.marking.end();
}

}  // namespace dsloc::testing_steps
