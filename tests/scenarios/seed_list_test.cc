// Seed lists of `dsloc run --seeds`: ranges and single seeds, sorted, repeats and huge lists
// rejected with the option named. Source: scenarios/seed_list.h.
#include "scenarios/seed_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseSeedList(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SeedList, RangesAndSingleSeedsInAscendingOrder) {
  EXPECT_THAT(ParseSeedList("1-3"), ElementsAre(1, 2, 3));
  EXPECT_THAT(ParseSeedList("15,1-3"), ElementsAre(1, 2, 3, 15));
  EXPECT_THAT(ParseSeedList("7"), ElementsAre(7));
  EXPECT_THAT(ParseSeedList("0-0"), ElementsAre(0));
  EXPECT_EQ(ParseSeedList("1-100000").size(), kMaxSeeds);
  EXPECT_THAT(ParseSeedList("18446744073709551615"), ElementsAre(18446744073709551615ULL));
}

TEST(SeedList, BadListsNameTheOptionAndTheItem) {
  EXPECT_THAT(ErrorOf("1-x"), HasSubstr("--seeds: expected seeds and ranges separated by commas "
                                        "(e.g. 1-100 or 1-10,15), got '1-x' in '1-x'"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("got '' in ''"));
  EXPECT_THAT(ErrorOf("1,,2"), HasSubstr("got '' in '1,,2'"));
  EXPECT_THAT(ErrorOf("-3"), HasSubstr("got '-3'"));
  EXPECT_THAT(ErrorOf("1-2-3"), HasSubstr("got '1-2-3'"));
  EXPECT_THAT(ErrorOf(" 1"), HasSubstr("got ' 1'"));
  EXPECT_THAT(ErrorOf("5-2"), HasSubstr("--seeds: the range '5-2' runs backwards"));
  EXPECT_THAT(ErrorOf("1-10,5"), HasSubstr("--seeds: seed 5 is listed twice in '1-10,5'"));
  EXPECT_THAT(ErrorOf("1-100001"), HasSubstr("--seeds: at most 100000 seeds"));
  EXPECT_THAT(ErrorOf("1-60000,70000-130000"), HasSubstr("at most 100000 seeds"));
  EXPECT_THAT(ErrorOf("0-18446744073709551615"), HasSubstr("at most 100000 seeds"));
}

}  // namespace
}  // namespace dsloc
