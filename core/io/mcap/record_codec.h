// Encoding and decoding of MCAP records: little-endian integers, uint32-prefixed strings, byte
// arrays and maps, and each record as <opcode><uint64 length><content>.
// Source: MCAP specification (mcap.dev/spec, "Serialization" and "Records").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/mcap/records.h"

namespace dsloc::mcap {

// Appends to `out`: fixed-width little-endian integers and the spec's prefixed types.
void PutU8(std::string& out, std::uint8_t v);
void PutU16(std::string& out, std::uint16_t v);
void PutU32(std::string& out, std::uint32_t v);
void PutU64(std::string& out, std::uint64_t v);
void PutString(std::string& out, std::string_view s);  // uint32 length + bytes

// A whole record: opcode, uint64 content length, content.
std::string Record(Opcode op, std::string_view content);

std::string EncodeHeader(const Header& h);
std::string EncodeSchema(const Schema& s);
std::string EncodeChannel(const Channel& c);
std::string EncodeMessage(const Message& m);
std::string EncodeChunkIndex(const ChunkIndex& c);
std::string EncodeStatistics(const Statistics& s);
std::string EncodeSummaryOffset(const SummaryOffset& s);
std::string EncodeDataEnd(std::uint32_t data_section_crc);

// Reads fields in order from a record's content; throws std::runtime_error naming `what` and the
// field when the content ends early.
class FieldReader {
 public:
  FieldReader(std::string_view content, std::string what) : in_(content), what_(std::move(what)) {}
  std::uint8_t U8(const char* field);
  std::uint16_t U16(const char* field);
  std::uint32_t U32(const char* field);
  std::uint64_t U64(const char* field);
  std::string String(const char* field);
  // uint32 byte length, then that many bytes (Schema data, Map and Array bodies).
  std::string_view Prefixed32(const char* field);
  // uint64 byte length, then that many bytes (Chunk records).
  std::string_view Prefixed64(const char* field);
  std::string_view Rest() { return in_.substr(pos_); }
  bool AtEnd() const { return pos_ == in_.size(); }

 private:
  std::string_view Take(std::size_t n, const char* field);
  std::string_view in_;
  std::size_t pos_ = 0;
  std::string what_;
};

Header DecodeHeader(std::string_view content);
Schema DecodeSchema(std::string_view content);
Channel DecodeChannel(std::string_view content);
Message DecodeMessage(std::string_view content);
ChunkIndex DecodeChunkIndex(std::string_view content);
Statistics DecodeStatistics(std::string_view content);
SummaryOffset DecodeSummaryOffset(std::string_view content);
Footer DecodeFooter(std::string_view content);

}  // namespace dsloc::mcap
