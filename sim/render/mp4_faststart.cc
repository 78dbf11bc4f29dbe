// moov before mdat in an MP4 file, stco/co64 chunk offsets shifted by the size of moov.
// Source: ISO/IEC 14496-12 sections 4.2 (box), 8.7.5 (chunk offset box).
#include "sim/render/mp4_faststart.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/io/atomic_file.h"

namespace dsloc {
namespace {

struct Box {
  std::uint64_t offset = 0, size = 0;  // whole box, header included
  std::uint32_t header = 8;
  std::string type;
};

std::uint64_t ReadBig(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

void WriteBig(unsigned char* p, int bytes, std::uint64_t v) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) p[i] = static_cast<unsigned char>(v & 0xff);
}

// The box at `at` within [.., end): its header from `header` (8 or 16 bytes read from the file).
std::optional<Box> ParseHeader(const unsigned char* h, std::size_t available, std::uint64_t at,
                               std::uint64_t end) {
  if (available < 8 || end - at < 8) return std::nullopt;
  Box b;
  b.offset = at;
  b.size = ReadBig(h, 4);
  b.type.assign(reinterpret_cast<const char*>(h + 4), 4);
  if (b.size == 1) {
    if (available < 16 || end - at < 16) return std::nullopt;
    b.size = ReadBig(h + 8, 8);
    b.header = 16;
  } else if (b.size == 0) {
    b.size = end - at;
  }
  if (b.size < b.header || b.size > end - at) return std::nullopt;
  return b;
}

std::vector<Box> TopLevelBoxes(std::ifstream& in, std::uint64_t file_size) {
  std::vector<Box> out;
  std::uint64_t at = 0;
  while (at < file_size) {
    std::array<unsigned char, 16> h{};
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(h.data()),
            static_cast<std::streamsize>(std::min<std::uint64_t>(16, file_size - at)));
    const auto b = ParseHeader(h.data(), static_cast<std::size_t>(in.gcount()), at, file_size);
    if (!b) throw std::runtime_error("malformed MP4 box at byte " + std::to_string(at));
    out.push_back(*b);
    at += b->size;
  }
  return out;
}

// Adds `delta` to every chunk offset under the boxes of data[begin, end); false when one would
// overflow its stco entry.
bool ShiftOffsets(std::vector<unsigned char>& data, std::uint64_t begin, std::uint64_t end,
                  std::uint64_t delta) {
  std::uint64_t at = begin;
  while (at < end) {
    const auto b = ParseHeader(data.data() + at, static_cast<std::size_t>(end - at), at, end);
    if (!b) throw std::runtime_error("malformed box inside moov at byte " + std::to_string(at));
    const std::uint64_t body = at + b->header;
    if (b->type == "trak" || b->type == "mdia" || b->type == "minf" || b->type == "stbl") {
      if (!ShiftOffsets(data, body, at + b->size, delta)) return false;
    } else if (b->type == "stco" || b->type == "co64") {
      const int width = b->type == "stco" ? 4 : 8;
      if (b->size < b->header + 8u) throw std::runtime_error("short " + b->type + " box");
      const std::uint64_t count = ReadBig(data.data() + body + 4, 4);
      if (count > (b->size - b->header - 8) / width) {
        throw std::runtime_error(b->type + " box: more entries than it holds");
      }
      for (std::uint64_t k = 0; k < count; ++k) {
        unsigned char* p = data.data() + body + 8 + k * width;
        const std::uint64_t v = ReadBig(p, width) + delta;
        if (width == 4 && v > std::numeric_limits<std::uint32_t>::max()) return false;
        WriteBig(p, width, v);
      }
    }
    at += b->size;
  }
  return true;
}

void Copy(std::ifstream& in, std::ofstream& out, std::uint64_t from, std::uint64_t bytes) {
  std::vector<char> buffer(1 << 20);
  in.clear();
  in.seekg(static_cast<std::streamoff>(from));
  while (bytes > 0) {
    const auto n = static_cast<std::streamsize>(std::min<std::uint64_t>(buffer.size(), bytes));
    in.read(buffer.data(), n);
    if (in.gcount() != n) throw std::runtime_error("short read");
    out.write(buffer.data(), n);
    bytes -= static_cast<std::uint64_t>(n);
  }
}

}  // namespace

FastStartResult MoveMetadataToFront(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::uint64_t file_size = std::filesystem::file_size(path);
  const std::vector<Box> boxes = TopLevelBoxes(in, file_size);
  const Box* moov = nullptr;
  const Box* mdat = nullptr;
  for (const Box& b : boxes) {
    if (b.type == "moov" && !moov) moov = &b;
    if (b.type == "mdat" && !mdat) mdat = &b;
  }
  if (!moov || !mdat) return FastStartResult::kNotApplicable;
  if (moov->offset < mdat->offset) return FastStartResult::kAlreadyFirst;
  for (const Box& b : boxes) {
    // Media data after moov would not move with the rest: not this writer's layout.
    if (b.type == "mdat" && b.offset > moov->offset) return FastStartResult::kNotApplicable;
  }
  constexpr std::uint64_t kMaxMoov = 256u << 20;  // bytes held in memory; larger: left as is
  if (moov->size > kMaxMoov) return FastStartResult::kNotApplicable;
  std::vector<unsigned char> meta(moov->size);
  in.clear();
  in.seekg(static_cast<std::streamoff>(moov->offset));
  in.read(reinterpret_cast<char*>(meta.data()), static_cast<std::streamsize>(meta.size()));
  if (static_cast<std::uint64_t>(in.gcount()) != moov->size) throw std::runtime_error("short read");
  if (!ShiftOffsets(meta, moov->header, moov->size, moov->size)) {
    return FastStartResult::kNotApplicable;
  }
  const std::filesystem::path temp = TempPathBeside(path);
  try {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    for (const Box& b : boxes) {
      if (&b == moov) continue;
      if (&b == mdat) out.write(reinterpret_cast<const char*>(meta.data()), meta.size());
      Copy(in, out, b.offset, b.size);
    }
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temp.string());
    std::filesystem::rename(temp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw;
  }
  return FastStartResult::kMoved;
}

}  // namespace dsloc
