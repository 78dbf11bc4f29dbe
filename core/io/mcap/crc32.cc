// CRC-32 (IEEE, reflected), table-driven, one byte at a time.
// Source: MCAP specification (mcap.dev/spec, "CRC" fields); ISO 3309 / ITU-T V.42 CRC-32.
#include "core/io/mcap/crc32.h"

#include <array>

namespace dsloc::mcap {
namespace {

constexpr std::array<std::uint32_t, 256> MakeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = MakeTable();

}  // namespace

void Crc32::Update(std::string_view bytes) {
  std::uint32_t c = state_;
  for (const char ch : bytes) {
    c = kTable[(c ^ static_cast<std::uint8_t>(ch)) & 0xFFu] ^ (c >> 8);
  }
  state_ = c;
}

std::uint32_t ComputeCrc32(std::string_view bytes) {
  Crc32 crc;
  crc.Update(bytes);
  return crc.Value();
}

}  // namespace dsloc::mcap
