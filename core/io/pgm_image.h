// A minimal strict reader/writer for 8-bit binary (P5) and ASCII (P2) PGM images.
// Source: Netpbm PGM format specification (pgm(5)); used by the map_server loader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dsloc {

struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, row 0 = top row
  std::uint8_t At(int col, int row) const {
    return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(col)];
  }
};

// Reads a P5 or P2 PGM with maxval <= 255 (values are rescaled to 0..255 when maxval < 255).
// Throws InputError("file: byte N: expected ...") on any malformed header or truncated data.
GrayImage ReadPgm(const std::string& path);

// The bytes of a binary P5 PGM with maxval 255.
std::string EncodePgm(const GrayImage& image);
// Writes EncodePgm(image) atomically (core/io/atomic_file.h). Throws InputError.
void WritePgm(const GrayImage& image, const std::string& path);

}  // namespace dsloc
