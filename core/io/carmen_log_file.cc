// CARMEN log files: read whole, gzip detected by its magic bytes and inflated with zlib.
// Source: zlib manual (inflateInit2 with automatic gzip detection, concatenated members).
#include <zlib.h>

#include <fstream>
#include <sstream>

#include "core/io/carmen_log.h"
#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::string Inflate(const std::string& data, const std::string& path) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw InputError(path + ": zlib init failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  std::string out;
  char buf[1 << 16];
  int rc = Z_OK;
  while (true) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof(buf) - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      inflateReset(&zs);  // concatenated gzip members
      continue;
    }
    if (rc != Z_OK) break;
    if (zs.avail_in == 0 && zs.avail_out != 0) break;
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) {
    throw InputError(path + ": corrupt or truncated gzip data (zlib " + std::to_string(rc) +
                     ") after " + std::to_string(out.size()) + " bytes");
  }
  return out;
}

}  // namespace

CarmenLog ReadCarmenLog(const std::string& path, const CarmenReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string data = ss.str();
  if (data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f &&
      static_cast<unsigned char>(data[1]) == 0x8b) {
    data = Inflate(data, path);
  }
  return ParseCarmenLog(data, path, options);
}

}  // namespace dsloc
