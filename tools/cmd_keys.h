// `dsloc keys`: the localization keys of a scenario's `localization:` block and of a sweep, with
// type, range, default and doc. Source: dsloc CLI; core/localizer/localizer_keys.h.
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

void AddKeysCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
