// PNG images: 8-bit grey or BGR pixels encoded to PNG bytes, and a PNG read as the map_server
// loader reads colour (the mean of the colour channels, alpha ignored).
// Source: libpng 1.6 simplified API (png_image_begin_read_from_file, png_image_write_to_memory).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/pgm_image.h"

namespace dsloc {

enum class PngPixels { kGray, kBgr };  // 1 or 3 bytes per pixel

// The PNG file of `height` rows of `width` pixels starting at `data`, rows `row_stride` bytes
// apart. Throws std::invalid_argument on a bad size, std::runtime_error if libpng fails.
std::string EncodePng(int width, int height, PngPixels pixels, const std::uint8_t* data,
                      std::size_t row_stride);

// True when `path` starts with the PNG signature (false when it cannot be read).
bool LooksLikePng(const std::string& path);

// An 8-bit PNG (grey, grey + alpha, palette, RGB or RGBA) as grey levels: the mean of the colour
// channels of each pixel, alpha ignored. libpng's simplified reader converts a file whose gAMA
// chunk is not sRGB's to sRGB (map files rarely carry one; OpenCV used to read the raw values).
// Throws InputError naming the file for an unreadable or malformed file, a 16-bit image or a size
// beyond the grid cap (core/map/occupancy_grid.h).
GrayImage ReadPngAsGray(const std::string& path);

}  // namespace dsloc
