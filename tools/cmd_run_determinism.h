// `dsloc run --check-determinism`: each scenario run twice in separate processes, the first
// differing trace row named; exit 1 when the traces differ.
// Source: README.md (Determinism); scenarios/determinism_check.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dsloc::cli {

struct DeterminismCliOptions {
  std::optional<std::uint64_t> seed;
  bool no_status_switching = false;
  bool json = false;
};

// Exit 0 when every scenario gave identical traces, 1 otherwise; InputError for bad input.
int RunDeterminismCommand(const std::vector<std::string>& files,
                          const DeterminismCliOptions& options);

}  // namespace dsloc::cli
