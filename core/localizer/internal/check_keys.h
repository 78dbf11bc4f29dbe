// The keys of the localizer's checks beyond the paper: the lost detector, the ambiguity check
// and the re-registration. Source: core/LOCALIZER.md (Lost detector, Ambiguity, Re-registration).
#pragma once

#include <vector>

#include "core/localizer/localizer_keys.h"

namespace dsloc::internal {

// In table order; localizer_keys.cc places them before risf_floor.
std::vector<LocalizerKey> CheckKeys();

}  // namespace dsloc::internal
