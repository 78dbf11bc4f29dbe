// Encoding and decoding of MCAP records.
// Source: MCAP specification (mcap.dev/spec, "Serialization" and "Records").
#include "core/io/mcap/record_codec.h"

#include <stdexcept>

namespace dsloc::mcap {
namespace {

template <typename T>
void PutLittleEndian(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>(static_cast<std::uint8_t>(v >> (8 * i))));
  }
}

template <typename T>
T GetLittleEndian(std::string_view bytes) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    v |= static_cast<T>(static_cast<T>(static_cast<std::uint8_t>(bytes[i])) << (8 * i));
  }
  return v;
}

void PutU16Map(std::string& out, const std::map<std::uint16_t, std::uint64_t>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    PutU16(body, k);
    PutU64(body, v);
  }
  PutString(out, body);
}

std::map<std::uint16_t, std::uint64_t> GetU16Map(FieldReader& r, const char* field,
                                                 const std::string& what) {
  FieldReader body(r.Prefixed32(field), what + " " + field);
  std::map<std::uint16_t, std::uint64_t> out;
  while (!body.AtEnd()) {
    const std::uint16_t k = body.U16("key");
    out[k] = body.U64("value");
  }
  return out;
}

}  // namespace

void PutU8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }
void PutU16(std::string& out, std::uint16_t v) { PutLittleEndian(out, v); }
void PutU32(std::string& out, std::uint32_t v) { PutLittleEndian(out, v); }
void PutU64(std::string& out, std::uint64_t v) { PutLittleEndian(out, v); }
void PutString(std::string& out, std::string_view s) {
  PutU32(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

std::string Record(Opcode op, std::string_view content) {
  std::string out;
  out.reserve(9 + content.size());
  PutU8(out, static_cast<std::uint8_t>(op));
  PutU64(out, content.size());
  out.append(content);
  return out;
}

std::string EncodeHeader(const Header& h) {
  std::string c;
  PutString(c, h.profile);
  PutString(c, h.library);
  return Record(Opcode::kHeader, c);
}

std::string EncodeSchema(const Schema& s) {
  std::string c;
  PutU16(c, s.id);
  PutString(c, s.name);
  PutString(c, s.encoding);
  PutString(c, s.data);
  return Record(Opcode::kSchema, c);
}

std::string EncodeChannel(const Channel& ch) {
  std::string c;
  PutU16(c, ch.id);
  PutU16(c, ch.schema_id);
  PutString(c, ch.topic);
  PutString(c, ch.message_encoding);
  std::string meta;
  for (const auto& [k, v] : ch.metadata) {
    PutString(meta, k);
    PutString(meta, v);
  }
  PutString(c, meta);
  return Record(Opcode::kChannel, c);
}

std::string EncodeMessage(const Message& m) {
  std::string c;
  c.reserve(22 + m.data.size());
  PutU16(c, m.channel_id);
  PutU32(c, m.sequence);
  PutU64(c, m.log_time);
  PutU64(c, m.publish_time);
  c.append(m.data);
  return Record(Opcode::kMessage, c);
}

std::string EncodeChunkIndex(const ChunkIndex& x) {
  std::string c;
  PutU64(c, x.message_start_time);
  PutU64(c, x.message_end_time);
  PutU64(c, x.chunk_start_offset);
  PutU64(c, x.chunk_length);
  PutU16Map(c, x.message_index_offsets);
  PutU64(c, x.message_index_length);
  PutString(c, x.compression);
  PutU64(c, x.compressed_size);
  PutU64(c, x.uncompressed_size);
  return Record(Opcode::kChunkIndex, c);
}

std::string EncodeStatistics(const Statistics& s) {
  std::string c;
  PutU64(c, s.message_count);
  PutU16(c, s.schema_count);
  PutU32(c, s.channel_count);
  PutU32(c, s.attachment_count);
  PutU32(c, s.metadata_count);
  PutU32(c, s.chunk_count);
  PutU64(c, s.message_start_time);
  PutU64(c, s.message_end_time);
  PutU16Map(c, s.channel_message_counts);
  return Record(Opcode::kStatistics, c);
}

std::string EncodeSummaryOffset(const SummaryOffset& s) {
  std::string c;
  PutU8(c, s.group_opcode);
  PutU64(c, s.group_start);
  PutU64(c, s.group_length);
  return Record(Opcode::kSummaryOffset, c);
}

std::string EncodeDataEnd(std::uint32_t data_section_crc) {
  std::string c;
  PutU32(c, data_section_crc);
  return Record(Opcode::kDataEnd, c);
}

std::string_view FieldReader::Take(std::size_t n, const char* field) {
  if (in_.size() - pos_ < n) {
    throw std::runtime_error(what_ + ": record ends inside field '" + field + "' (needs " +
                             std::to_string(n) + " bytes, " + std::to_string(in_.size() - pos_) +
                             " left)");
  }
  const std::string_view out = in_.substr(pos_, n);
  pos_ += n;
  return out;
}

std::uint8_t FieldReader::U8(const char* f) { return GetLittleEndian<std::uint8_t>(Take(1, f)); }
std::uint16_t FieldReader::U16(const char* f) { return GetLittleEndian<std::uint16_t>(Take(2, f)); }
std::uint32_t FieldReader::U32(const char* f) { return GetLittleEndian<std::uint32_t>(Take(4, f)); }
std::uint64_t FieldReader::U64(const char* f) { return GetLittleEndian<std::uint64_t>(Take(8, f)); }
std::string FieldReader::String(const char* f) { return std::string(Prefixed32(f)); }
std::string_view FieldReader::Prefixed32(const char* f) { return Take(U32(f), f); }
std::string_view FieldReader::Prefixed64(const char* f) {
  const std::uint64_t n = U64(f);
  if (n > in_.size() - pos_) {
    throw std::runtime_error(what_ + ": field '" + f + "' claims " + std::to_string(n) +
                             " bytes, " + std::to_string(in_.size() - pos_) + " left");
  }
  return Take(static_cast<std::size_t>(n), f);
}

Header DecodeHeader(std::string_view content) {
  FieldReader r(content, "Header");
  Header h;
  h.profile = r.String("profile");
  h.library = r.String("library");
  return h;
}

Schema DecodeSchema(std::string_view content) {
  FieldReader r(content, "Schema");
  Schema s;
  s.id = r.U16("id");
  s.name = r.String("name");
  s.encoding = r.String("encoding");
  s.data = r.String("data");
  return s;
}

Channel DecodeChannel(std::string_view content) {
  FieldReader r(content, "Channel");
  Channel c;
  c.id = r.U16("id");
  c.schema_id = r.U16("schema_id");
  c.topic = r.String("topic");
  c.message_encoding = r.String("message_encoding");
  FieldReader meta(r.Prefixed32("metadata"), "Channel metadata");
  while (!meta.AtEnd()) {
    std::string k = meta.String("key");
    c.metadata[std::move(k)] = meta.String("value");
  }
  return c;
}

Message DecodeMessage(std::string_view content) {
  FieldReader r(content, "Message");
  Message m;
  m.channel_id = r.U16("channel_id");
  m.sequence = r.U32("sequence");
  m.log_time = r.U64("log_time");
  m.publish_time = r.U64("publish_time");
  m.data = std::string(r.Rest());
  return m;
}

ChunkIndex DecodeChunkIndex(std::string_view content) {
  FieldReader r(content, "ChunkIndex");
  ChunkIndex x;
  x.message_start_time = r.U64("message_start_time");
  x.message_end_time = r.U64("message_end_time");
  x.chunk_start_offset = r.U64("chunk_start_offset");
  x.chunk_length = r.U64("chunk_length");
  x.message_index_offsets = GetU16Map(r, "message_index_offsets", "ChunkIndex");
  x.message_index_length = r.U64("message_index_length");
  x.compression = r.String("compression");
  x.compressed_size = r.U64("compressed_size");
  x.uncompressed_size = r.U64("uncompressed_size");
  return x;
}

Statistics DecodeStatistics(std::string_view content) {
  FieldReader r(content, "Statistics");
  Statistics s;
  s.message_count = r.U64("message_count");
  s.schema_count = r.U16("schema_count");
  s.channel_count = r.U32("channel_count");
  s.attachment_count = r.U32("attachment_count");
  s.metadata_count = r.U32("metadata_count");
  s.chunk_count = r.U32("chunk_count");
  s.message_start_time = r.U64("message_start_time");
  s.message_end_time = r.U64("message_end_time");
  s.channel_message_counts = GetU16Map(r, "channel_message_counts", "Statistics");
  return s;
}

SummaryOffset DecodeSummaryOffset(std::string_view content) {
  FieldReader r(content, "SummaryOffset");
  SummaryOffset s;
  s.group_opcode = r.U8("group_opcode");
  s.group_start = r.U64("group_start");
  s.group_length = r.U64("group_length");
  return s;
}

Footer DecodeFooter(std::string_view content) {
  FieldReader r(content, "Footer");
  Footer f;
  f.summary_start = r.U64("summary_start");
  f.summary_offset_start = r.U64("summary_offset_start");
  f.summary_crc = r.U32("summary_crc");
  return f;
}

}  // namespace dsloc::mcap
