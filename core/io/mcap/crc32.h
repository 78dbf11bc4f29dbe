// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF), the
// checksum of MCAP's Chunk, DataEnd and Footer records. Source: MCAP specification (mcap.dev/spec).
#pragma once

#include <cstdint>
#include <string_view>

namespace dsloc::mcap {

// An incremental CRC-32: Update over consecutive pieces gives the CRC of their concatenation.
class Crc32 {
 public:
  void Update(std::string_view bytes);
  std::uint32_t Value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t ComputeCrc32(std::string_view bytes);

}  // namespace dsloc::mcap
