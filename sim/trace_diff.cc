// The first difference between two JSONL traces.
// Source: JSON Lines (jsonlines.org); nlohmann-json (ordered_json, parse without exceptions).
#include "sim/trace_diff.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include "sim/trace_format.h"

namespace dsloc {
namespace {

std::vector<std::string_view> Lines(const std::string& text) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    out.emplace_back(text.data() + at, end - at);
    at = end + 1;
  }
  return out;
}

// The differing field of two lines that are not byte-identical.
TraceDifference DiffLine(std::size_t line, std::string_view a, std::string_view b) {
  const Json ja = Json::parse(a.begin(), a.end(), nullptr, false);
  const Json jb = Json::parse(b.begin(), b.end(), nullptr, false);
  if (ja.is_object() && jb.is_object()) {
    for (auto it = ja.begin(); it != ja.end(); ++it) {
      const auto other = jb.find(it.key());
      if (other == jb.end()) return {line, it.key(), JsonText(it.value()), "(missing)"};
      if (*other != it.value()) return {line, it.key(), JsonText(it.value()), JsonText(*other)};
    }
    for (auto it = jb.begin(); it != jb.end(); ++it) {
      if (!ja.contains(it.key())) return {line, it.key(), "(missing)", JsonText(it.value())};
    }
  }
  return {line, "(row)", std::string(a), std::string(b)};
}

}  // namespace

std::optional<TraceDifference> FirstTraceDifference(const std::string& first,
                                                    const std::string& second) {
  if (first == second) return std::nullopt;
  const std::vector<std::string_view> a = Lines(first), b = Lines(second);
  const std::size_t common = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (a[i] != b[i]) return DiffLine(i + 1, a[i], b[i]);
  }
  if (a.size() != b.size()) {
    const bool first_longer = a.size() > b.size();
    const std::string rest(first_longer ? a[common] : b[common]);
    return TraceDifference{common + 1, "(row)", first_longer ? rest : "(end of trace)",
                           first_longer ? "(end of trace)" : rest};
  }
  // Same lines, different bytes: only the final newline differs.
  return TraceDifference{
      common, "(row)",
      "(ends with a newline: " + std::string(first.back() == '\n' ? "yes" : "no") + ")",
      "(ends with a newline: " + std::string(second.back() == '\n' ? "yes" : "no") + ")"};
}

std::size_t TraceRowCount(const std::string& text) {
  std::size_t n = 0;
  for (const std::string_view l : Lines(text)) n += l.empty() ? 0 : 1;
  return n;
}

}  // namespace dsloc
