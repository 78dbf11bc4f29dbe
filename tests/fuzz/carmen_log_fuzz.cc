// Fuzz target: the CARMEN log reader (plain text or gzip), strict and skipping malformed lines.
// Source: CARMEN logger message formats (core/io/carmen_log.h).
#include <cstddef>
#include <cstdint>

#include "core/io/carmen_log.h"
#include "tests/fuzz/fuzz_files.h"

// Input: the log file's bytes.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(data, size, {"run.log"});
  dsloc::fuzz::ExpectCleanOutcome([&] { dsloc::ReadCarmenLog(paths[0]); });
  dsloc::fuzz::ExpectCleanOutcome([&] {
    dsloc::CarmenReadOptions options;
    options.skip_malformed = true;
    options.include_rear_laser = true;
    dsloc::ReadCarmenLog(paths[0], options);
  });
  return 0;
}
