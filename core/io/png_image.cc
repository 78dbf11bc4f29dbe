// PNG encoding and decoding through libpng's simplified API.
// Source: libpng 1.6 manual, "Simplified API" (png.h: png_image, PNG_FORMAT_*).
#include "core/io/png_image.h"

#include <png.h>

#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/io/input_error.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {
namespace {

// A png_image freed on every path out.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

}  // namespace

std::string EncodePng(int width, int height, PngPixels pixels, const std::uint8_t* data,
                      std::size_t row_stride) {
  if (width <= 0 || height <= 0 || data == nullptr) {
    throw std::invalid_argument("EncodePng: an empty image");
  }
  PngImage p;
  p.image.width = static_cast<png_uint_32>(width);
  p.image.height = static_cast<png_uint_32>(height);
  p.image.format = pixels == PngPixels::kGray ? PNG_FORMAT_GRAY : PNG_FORMAT_BGR;
  const auto stride = static_cast<png_int_32>(row_stride);
  // Room for the worst case (stored, not compressed), so that the image is compressed once.
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(p.image);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&p.image, out.data(), &size, 0, data, stride, nullptr)) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + p.image.message);
  }
  out.resize(size);
  return out;
}

bool LooksLikePng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), sizeof sig);
  return in.gcount() == sizeof sig && png_sig_cmp(sig, 0, sizeof sig) == 0;
}

GrayImage ReadPngAsGray(const std::string& path) {
  PngImage p;
  if (!png_image_begin_read_from_file(&p.image, path.c_str())) {
    throw InputError(path + ": cannot open or decode PNG (" + p.image.message + ")");
  }
  if (p.image.format & PNG_FORMAT_FLAG_LINEAR) {
    throw InputError(path + ": expected an 8-bit image, got a 16-bit PNG");
  }
  const std::string too_big = GridSizeProblem(p.image.width, p.image.height);
  if (!too_big.empty()) throw InputError(path + ": " + too_big);
  const int w = static_cast<int>(p.image.width), h = static_cast<int>(p.image.height);
  // Every file as RGBA (grey replicated into R, G, B; alpha kept aside, never composited).
  p.image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  if (!png_image_finish_read(&p.image, nullptr, rgba.data(), 0, nullptr)) {
    throw InputError(path + ": cannot decode PNG (" + p.image.message + ")");
  }
  GrayImage img{w, h, {}};
  img.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const std::uint8_t* px = &rgba[i * 4];
    img.pixels[i] = static_cast<std::uint8_t>((px[0] + px[1] + px[2]) / 3);
  }
  return img;
}

}  // namespace dsloc
