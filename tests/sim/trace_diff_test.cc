// FirstTraceDifference on inline traces: identical traces, a differing field (its line and both
// values), a missing key, a non-JSON row, one trace ending earlier, only the final newline.
// Source: sim/trace_diff.h.
#include "sim/trace_diff.h"

#include <gtest/gtest.h>

namespace dsloc {
namespace {

const std::string kTrace =
    "{\"tick\":1,\"t\":0.1,\"marking\":[\"P2\",\"P17\"],\"best\":[1.0,2.0,0.5]}\n"
    "{\"tick\":2,\"t\":0.2,\"marking\":[\"P2\",\"P17\"],\"best\":[1.1,2.0,0.5]}\n"
    "{\"tick\":3,\"t\":0.3,\"marking\":[\"P2\",\"P16\"],\"best\":[1.2,2.0,0.5]}\n";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(TraceDiff, IdenticalTracesHaveNoDifference) {
  EXPECT_FALSE(FirstTraceDifference(kTrace, kTrace).has_value());
  EXPECT_FALSE(FirstTraceDifference("", "").has_value());
  EXPECT_EQ(TraceRowCount(kTrace), 3u);
}

TEST(TraceDiff, NamesTheLineAndFieldOfTheFirstDifference) {
  // Two changes: the first one (line 2, best) is reported, not the later marking.
  std::string other = Replace(kTrace, "[1.1,2.0,0.5]", "[1.1,2.0,0.51]");
  other = Replace(other, "\"P16\"", "\"P15\"");
  const auto d = FirstTraceDifference(kTrace, other);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 2u);
  EXPECT_EQ(d->field, "best");
  EXPECT_EQ(d->first, "[1.1,2.0,0.5]");
  EXPECT_EQ(d->second, "[1.1,2.0,0.51]");
}

TEST(TraceDiff, AMissingKeyIsTheField) {
  const std::string other = Replace(kTrace, "\"tick\":3,", "");
  const auto d = FirstTraceDifference(kTrace, other);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 3u);
  EXPECT_EQ(d->field, "tick");
  EXPECT_EQ(d->first, "3");
  EXPECT_EQ(d->second, "(missing)");
  const auto back = FirstTraceDifference(other, kTrace);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->field, "tick");
  EXPECT_EQ(back->first, "(missing)");
}

TEST(TraceDiff, SameValuesInOtherBytesAreARowDifference) {
  // Key order differs: equal as JSON objects, not as trace text.
  const std::string other = Replace(kTrace, "{\"tick\":1,\"t\":0.1,", "{\"t\":0.1,\"tick\":1,");
  const auto d = FirstTraceDifference(kTrace, other);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 1u);
  EXPECT_EQ(d->field, "(row)");
}

TEST(TraceDiff, ANonJsonRowIsARowDifference) {
  const std::string other = Replace(kTrace, "{\"tick\":2", "garbage{\"tick\":2");
  const auto d = FirstTraceDifference(kTrace, other);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 2u);
  EXPECT_EQ(d->field, "(row)");
}

TEST(TraceDiff, AShorterTraceEndsAtTheFirstMissingRow) {
  const std::string shorter = kTrace.substr(0, kTrace.find("{\"tick\":3"));
  const auto d = FirstTraceDifference(kTrace, shorter);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 3u);
  EXPECT_EQ(d->second, "(end of trace)");
  EXPECT_EQ(FirstTraceDifference(shorter, kTrace)->first, "(end of trace)");
  EXPECT_EQ(FirstTraceDifference("", kTrace)->line, 1u);
}

TEST(TraceDiff, OnlyTheFinalNewlineDiffers) {
  const auto d = FirstTraceDifference(kTrace, kTrace.substr(0, kTrace.size() - 1));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->line, 3u);
  EXPECT_EQ(d->field, "(row)");
}

}  // namespace
}  // namespace dsloc
