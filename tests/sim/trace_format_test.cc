// The number rule of JSON outputs: fixed decimals, the shortest text back, null when not finite.
// Source: sim/trace_format.h.
#include "sim/trace_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace dsloc {
namespace {

TEST(TraceFormat, JsonNumbersAreRoundedToTheirDecimals) {
  EXPECT_EQ(JsonText(JsonFixed(0.123456, 4)), "0.1235");
  EXPECT_EQ(JsonText(JsonFixed(1.5, 4)), "1.5");
  EXPECT_EQ(JsonText(JsonFixed(2.0, 2)), "2.0");
  EXPECT_EQ(JsonText(JsonFixed(12.6776499, 4)), "12.6776");
  EXPECT_EQ(JsonText(JsonFixed(0.1 + 0.2, 3)), "0.3");
  EXPECT_EQ(JsonText(JsonFixed(-3.14159, 2)), "-3.14");
  EXPECT_EQ(JsonFixed(0.123456, 4).get<double>(), 0.1235);
}

TEST(TraceFormat, NotFiniteIsNull) {
  EXPECT_TRUE(JsonFixed(std::numeric_limits<double>::quiet_NaN(), 2).is_null());
  EXPECT_TRUE(JsonFixed(std::numeric_limits<double>::infinity(), 2).is_null());
  EXPECT_EQ(JsonText(JsonPose({1.0, std::numeric_limits<double>::infinity(), 0.25}, 3)),
            "[1.0,null,0.25]");
}

TEST(TraceFormat, KeysKeepTheirOrderAndTextIsEscaped) {
  Json j;
  j["z"] = 1;
  j["a"] = "say \"hi\"\n";
  EXPECT_EQ(JsonText(j), "{\"z\":1,\"a\":\"say \\\"hi\\\"\\n\"}");
  EXPECT_EQ(FormatFixed(2.345, 1), "2.3");
  EXPECT_NO_THROW(JsonText(Json(std::string("\xff bad utf-8"))));
}

}  // namespace
}  // namespace dsloc
