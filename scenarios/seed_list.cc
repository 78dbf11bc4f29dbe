// Parsing of seed lists ("1-100", "1-10,15").
// Source: dsloc CLI (README.md, `dsloc run --seeds`).
#include "scenarios/seed_list.h"

#include <algorithm>
#include <charconv>
#include <optional>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::optional<std::uint64_t> ParseSeed(const std::string& s) {
  std::uint64_t v = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

}  // namespace

std::vector<std::uint64_t> ParseSeedList(const std::string& text, const std::string& what) {
  const std::string expected =
      what + ": expected seeds and ranges separated by commas (e.g. 1-100 or 1-10,15), got '";
  std::vector<std::uint64_t> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = text.find(',', at);
    const std::string item =
        text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    const std::size_t dash = item.find('-');
    const auto lo = ParseSeed(item.substr(0, dash));
    const auto hi = dash == std::string::npos ? lo : ParseSeed(item.substr(dash + 1));
    if (!lo || !hi) throw InputError(expected + item + "' in '" + text + "'");
    if (*hi < *lo) throw InputError(what + ": the range '" + item + "' runs backwards");
    if (*hi - *lo >= kMaxSeeds || out.size() + (*hi - *lo + 1) > kMaxSeeds) {
      throw InputError(what + ": at most " + std::to_string(kMaxSeeds) + " seeds, '" + text +
                       "' has more");
    }
    for (std::uint64_t s = *lo;; ++s) {
      out.push_back(s);
      if (s == *hi) break;
    }
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  std::sort(out.begin(), out.end());
  const auto repeat = std::adjacent_find(out.begin(), out.end());
  if (repeat != out.end()) {
    throw InputError(what + ": seed " + std::to_string(*repeat) + " is listed twice in '" + text +
                     "'");
  }
  return out;
}

}  // namespace dsloc
