// Range checks of option values: in-range values pass, others are errors naming key and range.
// Source: dsloc input rules (key path and what was expected in every message).
#include "core/common/range_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

using testing::HasSubstr;

template <typename F>
std::string MessageOf(F check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RangeCheck, NumbersInTheClosedRangePass) {
  EXPECT_EQ(MessageOf([] { RequireNumberIn(0.0, 0.0, 1.0, "a b"); }), "accepted");
  EXPECT_EQ(MessageOf([] { RequireNumberIn(1.0, 0.0, 1.0, "a b"); }), "accepted");
}

TEST(RangeCheck, NumbersOutsideOrNonFiniteNameTheKeyAndTheRange) {
  const std::string m = MessageOf([] { RequireNumberIn(1.5, 0.0, 1.0, "ambiguity radius"); });
  EXPECT_THAT(m, HasSubstr("ambiguity radius: expected a number in [0.000000, 1.000000]"));
  EXPECT_THAT(m, HasSubstr("got 1.5"));
  EXPECT_THAT(
      MessageOf([] { RequireNumberIn(std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0, "k"); }),
      HasSubstr("k: expected a number"));
  EXPECT_THAT(MessageOf([] { RequireNumberIn(-1e-9, 0.0, 1.0, "k"); }), HasSubstr("got"));
}

TEST(RangeCheck, IntegersOutsideNameTheKeyAndTheRange) {
  EXPECT_EQ(MessageOf([] { RequireIntegerIn(10, 0, 10, "k"); }), "accepted");
  EXPECT_EQ(MessageOf([] { RequireIntegerIn(11, 0, 10, "re_registration fault_scans"); }),
            "re_registration fault_scans: expected an integer in [0, 10], got 11");
  EXPECT_THAT(MessageOf([] { RequireIntegerIn(-1, 0, 10, "k"); }), HasSubstr("got -1"));
}

}  // namespace
}  // namespace dsloc
