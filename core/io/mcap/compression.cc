// Chunk compression through libzstd's one-shot API.
// Source: MCAP specification (mcap.dev/spec, Chunk); zstd manual (facebook.github.io/zstd).
#include "core/io/mcap/compression.h"

#include <zstd.h>

#include <stdexcept>

namespace dsloc::mcap {
namespace {

constexpr int kZstdLevel = 3;

}  // namespace

std::string CompressionName(Compression c) { return c == Compression::kZstd ? "zstd" : ""; }

Compression ParseCompression(std::string_view name) {
  if (name == "zstd") return Compression::kZstd;
  if (name == "none") return Compression::kNone;
  throw std::invalid_argument("expected 'zstd' or 'none', got '" + std::string(name) + "'");
}

std::string Compress(Compression c, std::string_view bytes) {
  if (c == Compression::kNone) return std::string(bytes);
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  const std::size_t n =
      ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), kZstdLevel);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::string Decompress(std::string_view compression, std::string_view bytes,
                       std::uint64_t uncompressed_size) {
  if (compression.empty()) {
    if (bytes.size() != uncompressed_size) {
      throw std::runtime_error("uncompressed chunk holds " + std::to_string(bytes.size()) +
                               " bytes, its header says " + std::to_string(uncompressed_size));
    }
    return std::string(bytes);
  }
  if (compression != "zstd") {
    throw std::runtime_error("unsupported chunk compression '" + std::string(compression) + "'");
  }
  std::string out(static_cast<std::size_t>(uncompressed_size), '\0');
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), bytes.data(), bytes.size());
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != uncompressed_size) {
    throw std::runtime_error("zstd chunk decompresses to " + std::to_string(n) +
                             " bytes, its header says " + std::to_string(uncompressed_size));
  }
  return out;
}

}  // namespace dsloc::mcap
