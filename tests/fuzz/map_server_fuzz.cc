// Fuzz target: ROS map_server maps (the YAML and the PGM it names).
// Source: ROS map_server map format (core/io/map_server.h).
#include <cstddef>
#include <cstdint>

#include "core/io/map_server.h"
#include "tests/fuzz/fuzz_files.h"

// Input: map.yaml, map.pgm, cut at kSeparator (seeds say image: map.pgm).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(data, size, {"map.yaml", "map.pgm"});
  dsloc::fuzz::ExpectCleanOutcome([&] { dsloc::LoadMapServerMap(paths[0]); });
  return 0;
}
