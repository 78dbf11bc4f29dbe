// PNG encoding and the map loader's PNG reading: grey and BGR round trips, colour read as the mean
// of its channels with alpha ignored, 16-bit and non-PNG files refused with the file's name.
// Source: core/io/png_image.h.
#include "core/io/png_image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A PNG written by libpng itself in `format` (e.g. PNG_FORMAT_RGBA, PNG_FORMAT_LINEAR_Y).
void WriteLibpng(const std::string& path, int w, int h, png_uint_32 format, const void* data) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = format;
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, data, 0, nullptr));
}

TEST(PngImage, GreyRoundTripKeepsEveryPixel) {
  // 3 x 2 pixels, rows 4 bytes apart (one byte of padding per row, not part of the image).
  const std::vector<std::uint8_t> rows = {0, 100, 255, 9, 1, 2, 254, 9};
  const std::string path = Temp("grey.png");
  WriteBytes(path, EncodePng(3, 2, PngPixels::kGray, rows.data(), 4));
  ASSERT_TRUE(LooksLikePng(path));
  const GrayImage img = ReadPngAsGray(path);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0, 100, 255, 1, 2, 254}));
}

TEST(PngImage, ColourIsTheMeanOfItsChannelsAndAlphaIsIgnored) {
  const std::vector<std::uint8_t> bgr = {30, 60, 90, 0, 0, 255};  // two pixels, B G R order
  const std::string path = Temp("bgr.png");
  WriteBytes(path, EncodePng(2, 1, PngPixels::kBgr, bgr.data(), 6));
  EXPECT_EQ(ReadPngAsGray(path).pixels, (std::vector<std::uint8_t>{60, 85}));
  const std::vector<std::uint8_t> rgba = {200, 100, 0, 0, 10, 20, 30, 128};
  const std::string with_alpha = Temp("rgba.png");
  WriteLibpng(with_alpha, 2, 1, PNG_FORMAT_RGBA, rgba.data());
  EXPECT_EQ(ReadPngAsGray(with_alpha).pixels, (std::vector<std::uint8_t>{100, 20}));
}

TEST(PngImage, SixteenBitBrokenAndOtherFilesAreInputErrors) {
  const std::vector<std::uint16_t> deep = {0, 65535};
  const std::string sixteen = Temp("deep.png");
  WriteLibpng(sixteen, 2, 1, PNG_FORMAT_LINEAR_Y, deep.data());
  try {
    ReadPngAsGray(sixteen);
    FAIL() << "a 16-bit PNG was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.png: expected an 8-bit image"), std::string::npos);
  }
  const std::vector<std::uint8_t> px = {1, 2, 3, 4};
  const std::string cut = Temp("cut.png");
  WriteBytes(cut, EncodePng(2, 2, PngPixels::kGray, px.data(), 2).substr(0, 40));
  EXPECT_TRUE(LooksLikePng(cut));
  EXPECT_THROW(ReadPngAsGray(cut), InputError);
  const std::string jpeg = Temp("map.jpg");
  WriteBytes(jpeg, "\xff\xd8\xff\xe0 not a png");
  EXPECT_FALSE(LooksLikePng(jpeg));
  EXPECT_FALSE(LooksLikePng(Temp("no_such_file.png")));
  EXPECT_THROW(EncodePng(0, 1, PngPixels::kGray, px.data(), 1), std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
