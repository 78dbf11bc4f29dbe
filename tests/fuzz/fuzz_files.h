// One fuzz input split into named files in a private temporary folder, for loaders that read paths.
// Source: libFuzzer's entry point contract (one byte buffer per call, LLVMFuzzerTestOneInput).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace dsloc::fuzz {

// The line between two files of one input (a YAML comment, so a part that swallows it stays YAML).
inline constexpr std::string_view kSeparator = "\n#%%\n";

// The input cut at kSeparator into at most `max_parts` parts (the last keeps the rest).
std::vector<std::string_view> SplitParts(std::string_view data, std::size_t max_parts);

// This process's own folder under TMPDIR (made on first use, removed at exit).
const std::string& PrivateFolder();

// Writes part i of the input to PrivateFolder()/names[i]; a name without a part is removed.
// Returns the paths in the order of `names`.
std::vector<std::string> WriteParts(const std::uint8_t* data, std::size_t size,
                                    const std::vector<std::string>& names);

// Calls `load`: returning or throwing InputError (a clear input error) is the contract; any
// other exception is a finding and aborts with its message (libFuzzer keeps the input).
void ExpectCleanOutcome(const std::function<void()>& load);

}  // namespace dsloc::fuzz
