// A chunked MCAP writer: Header, Schema and Channel records, Messages in Chunks (zstd or none)
// each followed by its Message Index records, DataEnd with the data CRC, a Summary section
// (Schemas, Channels, Statistics, Chunk Indexes), Summary Offsets, Footer with the summary CRC.
// Source: MCAP specification (mcap.dev/spec), "File Structure" and "Records".
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/mcap/compression.h"
#include "core/io/mcap/crc32.h"
#include "core/io/mcap/records.h"

namespace dsloc::mcap {

struct WriterOptions {
  Compression compression = Compression::kZstd;
  // A chunk is closed once its uncompressed records reach this many bytes; in [1 KiB, 64 MiB].
  std::size_t chunk_size = std::size_t{1} << 20;
  std::string profile;  // the Header's profile ("" for no well-known profile)
  std::string library = "dsloc";
};

// The largest message payload Write accepts (bytes).
inline constexpr std::size_t kMaxMessageBytes = std::size_t{64} << 20;

// Writes to a temporary file beside the target and renames it into place in Close, so the target
// is never half-written: a Writer destroyed without Close (an exception) removes its temporary.
// Nothing depends on a clock: the same calls give the same bytes.
class Writer {
 public:
  // Throws InputError naming `path` when it is a device, FIFO or folder (symlinks are followed)
  // or the temporary cannot be created, std::invalid_argument for a chunk_size outside its range.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids count up from 1 in call order. Throws std::length_error past 65535.
  std::uint16_t AddSchema(std::string name, std::string encoding, std::string data);
  std::uint16_t AddChannel(std::uint16_t schema_id, std::string topic, std::string message_encoding,
                           std::map<std::string, std::string> metadata = {});
  // One message on `channel` (publish time = log time, sequence counts up per channel). Throws
  // std::invalid_argument for an unknown channel, std::length_error past kMaxMessageBytes.
  void Write(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  // Closes the last chunk, writes DataEnd, the summary and the footer, renames into place.
  // Throws InputError naming the path when a write or the rename fails.
  void Close();

  std::uint64_t bytes_written() const { return offset_; }

 private:
  void Emit(std::string_view bytes);
  void FlushChunk();

  std::string path_;              // as given, for messages
  std::filesystem::path target_;  // the file renamed onto (symlinks resolved)
  std::filesystem::path tmp_;
  WriterOptions options_;
  std::ofstream out_;
  bool closed_ = false;
  std::uint64_t offset_ = 0;
  Crc32 data_crc_;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::uint32_t> sequences_;  // per channel (index id - 1)
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk: its records, time range and per-channel (log time, offset) entries.
  std::string chunk_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
};

}  // namespace dsloc::mcap
