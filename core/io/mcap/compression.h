// The chunk compressions dsloc writes: "zstd" (libzstd, one frame per chunk) or "" (none).
// Source: MCAP specification (mcap.dev/spec, Chunk "compression"); Zstandard (RFC 8878).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace dsloc::mcap {

enum class Compression { kNone, kZstd };

// The Chunk record's compression string: "" or "zstd".
std::string CompressionName(Compression c);
// "zstd" or "none" (CLI spelling) -> Compression; throws std::invalid_argument otherwise.
Compression ParseCompression(std::string_view name);

// Deterministic for the same input and libzstd version (fixed level, single thread).
std::string Compress(Compression c, std::string_view bytes);
// Undoes Compress for the record's compression string; throws std::runtime_error for an
// unknown compression or when the result is not exactly `uncompressed_size` bytes.
std::string Decompress(std::string_view compression, std::string_view bytes,
                       std::uint64_t uncompressed_size);

}  // namespace dsloc::mcap
