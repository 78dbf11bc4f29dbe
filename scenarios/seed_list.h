// A list of seeds as `dsloc run --seeds` takes it: ranges and single seeds, comma-separated
// ("1-100", "1-10,15"), ascending without repeats, at most kMaxSeeds of them.
// Source: dsloc CLI (README.md, `dsloc run --seeds`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dsloc {

inline constexpr std::size_t kMaxSeeds = 100000;

// The seeds of `text` in ascending order. Throws InputError naming `what` (the option) and the
// offending item: not a number, an empty or reversed range, a repeat, more than kMaxSeeds.
std::vector<std::uint64_t> ParseSeedList(const std::string& text,
                                         const std::string& what = "--seeds");

}  // namespace dsloc
