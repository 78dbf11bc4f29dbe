// Joins the results stores of one sweep's shards into one store: rows by job id, a job found
// twice must have the same result, stores of another spec are refused.
// Source: dsloc sweep schema (scenarios/sweeps/README.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dsloc {

struct SweepMergeResult {
  std::size_t rows = 0;   // in `out` after the merge
  std::int64_t jobs = 0;  // in the whole sweep
  int added = 0;          // rows `out` did not hold before
};

// `out` may exist already (its rows take part); InputError on any conflict, before writing.
SweepMergeResult MergeSweepStores(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace dsloc
