// The first difference between two JSONL traces (one JSON object per line): its line, its field
// and both values; what `dsloc run --check-determinism` reports.
// Source: JSON Lines (jsonlines.org); README.md (Determinism).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace dsloc {

struct TraceDifference {
  std::size_t line = 0;  // 1-based line number in both traces
  // The first key (in the first trace's order) whose value differs, or is missing in one
  // trace; "(row)" when a line is not a JSON object or one trace ends earlier.
  std::string field;
  std::string first, second;  // the two values as JSON text; "(missing)" / "(end of trace)"
};

// Compares line by line; nullopt when the traces are byte-identical. Lines are compared as text
// first, so two lines that parse to equal JSON but differ in bytes still count as a difference
// (the field is then "(row)").
std::optional<TraceDifference> FirstTraceDifference(const std::string& first,
                                                    const std::string& second);

// Non-empty lines of a trace text.
std::size_t TraceRowCount(const std::string& text);

}  // namespace dsloc
