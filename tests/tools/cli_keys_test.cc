// `dsloc keys` prints every key of the localization key table, as text and as Markdown.
// Source: core/localizer/localizer_keys.h; scenarios/README.md (the key list).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/localizer/localizer_key_text.h"
#include "core/localizer/localizer_keys.h"
#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

TEST(CliKeys, ListsEveryKeyOfTheTable) {
  const auto r = RunCli("keys");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, LocalizerKeysText());
  for (const LocalizerKey& k : LocalizerKeys()) EXPECT_THAT(r.out, HasSubstr(std::string(k.name)));
}

TEST(CliKeys, MarkdownIsTheReadmeTable) {
  const auto r = RunCli("keys --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, LocalizerKeysMarkdown());
  EXPECT_THAT(r.out, HasSubstr("| `thresholds.corruption_percent` |"));
}

TEST(CliKeys, RejectsAnUnknownFlag) { EXPECT_EQ(RunCli("keys --bogus").exit_code, 2); }

}  // namespace
}  // namespace dsloc
