// The chunked MCAP writer.
// Source: MCAP specification (mcap.dev/spec): Chunk, Message Index, Summary, Footer, DataEnd.
#include "core/io/mcap/writer.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/mcap/record_codec.h"

namespace dsloc::mcap {

Writer::Writer(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  // Symlinks are followed (the resolved file is replaced); a device or FIFO is refused: the
  // file is built beside its target and renamed into place, which would replace the node.
  const OutputTarget out = ResolveOutput(path);
  if (out.direct) {
    throw InputError("cannot write " + path +
                     ": an MCAP file goes to a regular file, not a device or FIFO");
  }
  target_ = out.path;
  tmp_ = TempPathBeside(target_);
  if (options_.chunk_size < 1024 || options_.chunk_size > (std::size_t{64} << 20)) {
    throw std::invalid_argument("MCAP chunk_size: expected 1 KiB to 64 MiB, got " +
                                std::to_string(options_.chunk_size));
  }
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path + ": cannot write (folder missing or not writable)");
  Emit(kMagic);
  Emit(EncodeHeader({options_.profile, options_.library}));
}

Writer::~Writer() {
  if (!closed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void Writer::Emit(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_.Update(bytes);
  offset_ += bytes.size();
}

std::uint16_t Writer::AddSchema(std::string name, std::string encoding, std::string data) {
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::length_error("MCAP: more than 65535 schemas");
  }
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), std::move(name), std::move(encoding),
           std::move(data)};
  Emit(EncodeSchema(s));
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t Writer::AddChannel(std::uint16_t schema_id, std::string topic,
                                 std::string message_encoding,
                                 std::map<std::string, std::string> metadata) {
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::length_error("MCAP: more than 65535 channels");
  }
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("MCAP channel '" + topic + "': unknown schema " +
                                std::to_string(schema_id));
  }
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, std::move(topic),
            std::move(message_encoding), std::move(metadata)};
  Emit(EncodeChannel(c));
  channels_.push_back(std::move(c));
  sequences_.push_back(0);
  return channels_.back().id;
}

void Writer::Write(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data) {
  if (channel == 0 || channel > channels_.size()) {
    throw std::invalid_argument("MCAP: message on unknown channel " + std::to_string(channel));
  }
  if (data.size() > kMaxMessageBytes) {
    throw std::length_error("MCAP: a message of " + std::to_string(data.size()) + " bytes on '" +
                            channels_[channel - 1].topic + "' (at most " +
                            std::to_string(kMaxMessageBytes) + ")");
  }
  Message m{channel, sequences_[channel - 1]++, log_time_ns, log_time_ns, std::string(data)};
  if (chunk_.empty()) {
    chunk_start_time_ = log_time_ns;
    chunk_end_time_ = log_time_ns;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  chunk_index_[channel].emplace_back(log_time_ns, chunk_.size());
  chunk_ += EncodeMessage(m);
  if (stats_.message_count == 0) {
    stats_.message_start_time = log_time_ns;
    stats_.message_end_time = log_time_ns;
  }
  ++stats_.message_count;
  stats_.message_start_time = std::min(stats_.message_start_time, log_time_ns);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time_ns);
  ++stats_.channel_message_counts[channel];
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void Writer::FlushChunk() {
  if (chunk_.empty()) return;
  ChunkIndex index;
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.compression = CompressionName(options_.compression);
  index.uncompressed_size = chunk_.size();
  const std::string compressed = Compress(options_.compression, chunk_);
  index.compressed_size = compressed.size();
  std::string content;
  PutU64(content, chunk_start_time_);
  PutU64(content, chunk_end_time_);
  PutU64(content, chunk_.size());
  PutU32(content, ComputeCrc32(chunk_));
  PutString(content, index.compression);
  PutU64(content, compressed.size());
  content += compressed;
  index.chunk_start_offset = offset_;
  Emit(Record(Opcode::kChunk, content));
  index.chunk_length = offset_ - index.chunk_start_offset;
  const std::uint64_t indexes_start = offset_;
  for (auto& [channel, entries] : chunk_index_) {
    std::stable_sort(entries.begin(), entries.end());
    std::string body;
    for (const auto& [time, offset] : entries) {
      PutU64(body, time);
      PutU64(body, offset);
    }
    std::string record;
    PutU16(record, channel);
    PutString(record, body);
    index.message_index_offsets[channel] = offset_;
    Emit(Record(Opcode::kMessageIndex, record));
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::Close() {
  if (closed_) return;
  FlushChunk();
  Emit(EncodeDataEnd(data_crc_.Value()));
  // The summary CRC runs from the first summary byte through the footer's summary_offset_start.
  Crc32 summary_crc;
  const std::uint64_t summary_start = offset_;
  std::vector<SummaryOffset> groups;
  const auto group = [&](Opcode op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    SummaryOffset g{static_cast<std::uint8_t>(op), offset_, 0};
    for (const std::string& r : records) {
      Emit(r);
      summary_crc.Update(r);
    }
    g.group_length = offset_ - g.group_start;
    groups.push_back(g);
  };
  std::vector<std::string> records;
  for (const Schema& s : schemas_) records.push_back(EncodeSchema(s));
  group(Opcode::kSchema, records);
  records.clear();
  for (const Channel& c : channels_) records.push_back(EncodeChannel(c));
  group(Opcode::kChannel, records);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(Opcode::kStatistics, {EncodeStatistics(stats_)});
  records.clear();
  for (const ChunkIndex& c : chunk_indexes_) records.push_back(EncodeChunkIndex(c));
  group(Opcode::kChunkIndex, records);
  const std::uint64_t summary_offset_start = offset_;
  for (const SummaryOffset& g : groups) {
    const std::string r = EncodeSummaryOffset(g);
    Emit(r);
    summary_crc.Update(r);
  }
  std::string footer;
  PutU8(footer, static_cast<std::uint8_t>(Opcode::kFooter));
  PutU64(footer, 8 + 8 + 4);
  PutU64(footer, summary_start);
  PutU64(footer, summary_offset_start);
  summary_crc.Update(footer);
  PutU32(footer, summary_crc.Value());
  Emit(footer);
  Emit(kMagic);
  out_.flush();
  out_.close();
  if (!out_) throw InputError(path_ + ": write failed");
  std::error_code ec;
  std::filesystem::rename(tmp_, target_, ec);
  if (ec) throw InputError(path_ + ": cannot replace file: " + ec.message());
  closed_ = true;
}

}  // namespace dsloc::mcap
