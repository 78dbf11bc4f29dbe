// A minimal strict reader/writer for 8-bit binary (P5) and ASCII (P2) PGM images.
// Source: Netpbm PGM format specification (pgm(5)).
#include "core/io/pgm_image.h"

#include <cctype>
#include <fstream>
#include <iterator>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {
namespace {

// Cursor over the file bytes that reports positions in its errors.
class PgmCursor {
 public:
  PgmCursor(std::string path, std::vector<char> bytes)
      : path_(std::move(path)), bytes_(std::move(bytes)) {}

  [[noreturn]] void Fail(const std::string& expected) const {
    throw InputError(path_ + ": byte " + std::to_string(pos_) + ": expected " + expected);
  }
  bool AtEnd() const { return pos_ >= bytes_.size(); }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }
  unsigned char Byte(std::size_t i) const { return static_cast<unsigned char>(bytes_[i]); }

  // Skips whitespace and '#' comments between header tokens.
  void SkipSpace() {
    while (!AtEnd()) {
      const unsigned char c = Byte(pos_);
      if (c == '#') {
        while (!AtEnd() && Byte(pos_) != '\n') ++pos_;
      } else if (std::isspace(c)) {
        ++pos_;
      } else {
        return;
      }
    }
  }
  // A decimal integer in [lo, hi] after optional whitespace.
  long Integer(long lo, long hi, const std::string& what) {
    SkipSpace();
    if (AtEnd() || !std::isdigit(Byte(pos_))) Fail(what);
    long v = 0;
    while (!AtEnd() && std::isdigit(Byte(pos_))) {
      v = v * 10 + (Byte(pos_) - '0');
      if (v > hi) Fail(what + " (at most " + std::to_string(hi) + ")");
      ++pos_;
    }
    if (v < lo) Fail(what + " (at least " + std::to_string(lo) + ")");
    return v;
  }
  void Advance(std::size_t n) { pos_ += n; }

 private:
  std::string path_;
  std::vector<char> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

GrayImage ReadPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open image file");
  PgmCursor cur(path, std::vector<char>(std::istreambuf_iterator<char>(in), {}));
  if (cur.size() < 2 || cur.Byte(0) != 'P' || (cur.Byte(1) != '5' && cur.Byte(1) != '2')) {
    cur.Fail("a PGM image starting with magic 'P5' or 'P2'");
  }
  const bool binary = cur.Byte(1) == '5';
  cur.Advance(2);
  GrayImage img;
  img.width = static_cast<int>(cur.Integer(1, 1 << 16, "image width"));
  img.height = static_cast<int>(cur.Integer(1, 1 << 16, "image height"));
  const long maxval = cur.Integer(1, 255, "maxval in [1, 255] (16-bit PGM is not supported)");
  const std::string too_big = GridSizeProblem(img.width, img.height);
  if (!too_big.empty()) throw InputError(path + ": " + too_big);
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  img.pixels.resize(n);
  const auto scale = [maxval](long v) {
    return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
  };
  if (binary) {
    if (cur.AtEnd() || !std::isspace(cur.Byte(cur.pos()))) {
      cur.Fail("one whitespace byte after maxval");
    }
    cur.Advance(1);
    if (cur.size() - cur.pos() < n) {
      cur.Fail(std::to_string(n) + " pixel bytes, file is truncated (" +
               std::to_string(cur.size() - cur.pos()) + " present)");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const long v = cur.Byte(cur.pos() + i);
      if (v > maxval) cur.Fail("pixel values <= maxval");
      img.pixels[i] = scale(v);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      img.pixels[i] =
          scale(cur.Integer(0, maxval, "pixel " + std::to_string(i) + " in [0, maxval]"));
    }
  }
  return img;
}

std::string EncodePgm(const GrayImage& image) {
  std::string out =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
  return out;
}

void WritePgm(const GrayImage& image, const std::string& path) {
  WriteFileAtomically(path, EncodePgm(image));
}

}  // namespace dsloc
