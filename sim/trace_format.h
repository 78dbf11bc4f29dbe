// Numbers of traces, summaries and messages: fixed decimals as text, and as JSON values.
// Source: nlohmann-json (json.nlohmann.me, ordered_json, number serialization); dsloc determinism.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/common/pose2.h"

namespace dsloc {

// JSON objects keep their keys in insertion order, so every output has a fixed key order.
using Json = nlohmann::ordered_json;

// `v` with `digits` decimals ("%.*f").
std::string FormatFixed(double v, int digits = 2);

// The number rule of every JSON output: `v` rounded to `digits` decimals, stored as the double
// nearest that decimal text, so nlohmann prints the decimal back (trailing zeros dropped, at
// least one decimal: 1.5000 -> 1.5, 2.0000 -> 2.0); null when `v` is not finite. The trace
// hashes never see this text: they are taken over the bits of the records.
Json JsonFixed(double v, int digits);
// [x, y, theta], each by JsonFixed.
Json JsonPose(const Pose2& p, int digits);
// Compact text (no spaces); bytes that are not UTF-8 become U+FFFD instead of throwing.
std::string JsonText(const Json& j);

}  // namespace dsloc
