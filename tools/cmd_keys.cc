// `dsloc keys [--markdown]`: prints the table of localization keys.
// Source: dsloc CLI; core/localizer/localizer_keys.h.
#include "tools/cmd_keys.h"

#include <iostream>
#include <memory>

#include "core/localizer/localizer_key_text.h"
#include "tools/cli_common.h"

namespace dsloc::cli {

void AddKeysCommand(CLI::App& app, int& exit_code) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "keys", "List the localization keys (scenario localization: block, sweep parameters)");
  sub->add_flag("--markdown", *markdown, "A Markdown table (the list in scenarios/README.md)");
  sub->callback([markdown, &exit_code] {
    std::cout << (*markdown ? LocalizerKeysMarkdown() : LocalizerKeysText());
    exit_code = kExitOk;
  });
}

}  // namespace dsloc::cli
