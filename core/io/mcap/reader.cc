// The strict MCAP reader.
// Source: MCAP specification (mcap.dev/spec): File Structure, Records, Summary Section, CRCs.
#include "core/io/mcap/reader.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "core/io/input_error.h"
#include "core/io/mcap/compression.h"
#include "core/io/mcap/crc32.h"
#include "core/io/mcap/internal/summary_reader.h"
#include "core/io/mcap/record_codec.h"

namespace dsloc::mcap {
namespace {

constexpr std::uint64_t kFooterRecordBytes = 1 + 8 + 20;

struct RawRecord {
  std::uint8_t op = 0;
  std::uint64_t offset = 0;
  std::string_view content;
  std::uint64_t end = 0;
};

// What a Chunk and the Message Index records after it really hold, to check its Chunk Index.
struct ChunkFacts {
  ChunkIndex seen;  // offsets, lengths and sizes as found in the data section
  std::map<std::uint64_t, std::pair<std::uint16_t, std::uint64_t>> messages;  // offset -> ch, t
  std::map<std::uint16_t, std::size_t> per_channel;
};

class Parser {
 public:
  Parser(std::string_view bytes, std::string name) : b_(bytes), name_(std::move(name)) {}
  McapContents Run();

 private:
  [[noreturn]] void Fail(std::uint64_t offset, const std::string& what) const {
    throw InputError(name_ + ": offset " + std::to_string(offset) + ": " + what);
  }
  RawRecord Read(std::uint64_t pos, std::uint64_t limit) const;
  template <typename F>
  auto Decode(const RawRecord& r, F f) const {
    try {
      return f(r.content);
    } catch (const std::runtime_error& e) {
      Fail(r.offset, e.what());
    }
  }
  void ReadChunk(const RawRecord& r);
  void ReadMessageIndex(const RawRecord& r);
  void AddSchema(const Schema& s, std::uint64_t at);
  void AddChannel(const Channel& c, std::uint64_t at);
  void AddMessage(Message m, std::uint64_t at);

  std::string_view b_;
  std::string name_;
  McapContents out_;
  std::vector<ChunkFacts> chunks_;
  bool in_index_group_ = false;  // the records since the last Chunk are all Message Indexes
};

RawRecord Parser::Read(std::uint64_t pos, std::uint64_t limit) const {
  if (limit < pos || limit - pos < 9) Fail(pos, "a record header runs past its section's end");
  FieldReader h(b_.substr(pos, 9), "record header");
  RawRecord r;
  r.op = h.U8("opcode");
  const std::uint64_t len = h.U64("length");
  if (len > limit - pos - 9) {
    Fail(pos, "record (opcode " + std::to_string(r.op) + ") of " + std::to_string(len) +
                  " bytes runs past its section's end");
  }
  r.offset = pos;
  r.content = b_.substr(pos + 9, len);
  r.end = pos + 9 + len;
  return r;
}

void Parser::AddSchema(const Schema& s, std::uint64_t at) {
  if (s.id == 0) Fail(at, "Schema id 0 is reserved");
  const auto [it, fresh] = out_.schemas.emplace(s.id, s);
  if (!fresh && (it->second.name != s.name || it->second.data != s.data ||
                 it->second.encoding != s.encoding)) {
    Fail(at, "Schema " + std::to_string(s.id) + " redefined differently");
  }
}

void Parser::AddChannel(const Channel& c, std::uint64_t at) {
  if (c.schema_id != 0 && out_.schemas.count(c.schema_id) == 0) {
    Fail(at, "Channel '" + c.topic + "' names unknown schema " + std::to_string(c.schema_id));
  }
  const auto [it, fresh] = out_.channels.emplace(c.id, c);
  if (!fresh &&
      (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
       it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata)) {
    Fail(at, "Channel " + std::to_string(c.id) + " redefined differently");
  }
}

void Parser::AddMessage(Message m, std::uint64_t at) {
  if (out_.channels.count(m.channel_id) == 0) {
    Fail(at, "Message on channel " + std::to_string(m.channel_id) + " before its Channel record");
  }
  out_.messages.push_back(std::move(m));
}

void Parser::ReadChunk(const RawRecord& r) {
  FieldReader f(r.content, "Chunk");
  ChunkFacts facts;
  ChunkIndex& c = facts.seen;
  std::uint32_t crc = 0;
  std::string_view records;
  try {
    c.message_start_time = f.U64("message_start_time");
    c.message_end_time = f.U64("message_end_time");
    c.uncompressed_size = f.U64("uncompressed_size");
    crc = f.U32("uncompressed_crc");
    c.compression = f.String("compression");
    records = f.Prefixed64("records");
  } catch (const std::runtime_error& e) {
    Fail(r.offset, e.what());
  }
  if (!f.AtEnd()) Fail(r.offset, "Chunk has bytes after its records");
  if (c.uncompressed_size > kMaxReadBytes) Fail(r.offset, "Chunk too large to read");
  c.chunk_start_offset = r.offset;
  c.chunk_length = r.end - r.offset;
  c.compressed_size = records.size();
  std::string data;
  try {
    data = Decompress(c.compression, records, c.uncompressed_size);
  } catch (const std::runtime_error& e) {
    Fail(r.offset, std::string("Chunk: ") + e.what());
  }
  if (crc != 0 && ComputeCrc32(data) != crc) Fail(r.offset, "Chunk uncompressed_crc mismatch");
  std::uint64_t pos = 0;
  Parser inner(data, name_ + " (chunk at offset " + std::to_string(r.offset) + ")");
  while (pos < data.size()) {
    const RawRecord rec = inner.Read(pos, data.size());
    const auto op = static_cast<Opcode>(rec.op);
    if (op == Opcode::kSchema) {
      AddSchema(Decode(rec, DecodeSchema), r.offset);
    } else if (op == Opcode::kChannel) {
      AddChannel(Decode(rec, DecodeChannel), r.offset);
    } else if (op == Opcode::kMessage) {
      Message m = Decode(rec, DecodeMessage);
      if (m.log_time < c.message_start_time || m.log_time > c.message_end_time) {
        Fail(r.offset, "a message's log_time lies outside its Chunk's time range");
      }
      facts.messages[rec.offset] = {m.channel_id, m.log_time};
      ++facts.per_channel[m.channel_id];
      AddMessage(std::move(m), r.offset);
    } else {
      Fail(r.offset, "Chunk holds a record of opcode " + std::to_string(rec.op));
    }
    pos = rec.end;
  }
  out_.chunk_compressions.push_back(c.compression);
  chunks_.push_back(std::move(facts));
  ++out_.chunks;
  in_index_group_ = true;
}

void Parser::ReadMessageIndex(const RawRecord& r) {
  if (!in_index_group_) Fail(r.offset, "Message Index not right after a Chunk");
  ChunkFacts& facts = chunks_.back();
  const std::uint64_t group_start = facts.seen.chunk_start_offset + facts.seen.chunk_length;
  FieldReader f(r.content, "MessageIndex");
  std::uint16_t channel = 0;
  std::size_t n = 0;
  try {
    channel = f.U16("channel_id");
    FieldReader entries(f.Prefixed32("records"), "MessageIndex records");
    while (!entries.AtEnd()) {
      const std::uint64_t t = entries.U64("timestamp");
      const std::uint64_t off = entries.U64("offset");
      const auto it = facts.messages.find(off);
      if (it == facts.messages.end() || it->second.first != channel || it->second.second != t) {
        Fail(r.offset, "Message Index entry (" + std::to_string(t) + ", " + std::to_string(off) +
                           ") matches no message of channel " + std::to_string(channel));
      }
      ++n;
    }
  } catch (const std::runtime_error& e) {
    Fail(r.offset, e.what());
  }
  if (n != facts.per_channel[channel]) {
    Fail(r.offset, "Message Index of channel " + std::to_string(channel) + " lists " +
                       std::to_string(n) + " of its " + std::to_string(facts.per_channel[channel]) +
                       " messages");
  }
  if (facts.seen.message_index_offsets.count(channel)) {
    Fail(r.offset, "a second Message Index for channel " + std::to_string(channel));
  }
  facts.seen.message_index_offsets[channel] = r.offset;
  facts.seen.message_index_length = r.end - group_start;
  ++out_.message_indexes;
}

McapContents Parser::Run() {
  const std::uint64_t size = b_.size();
  if (size < 2 * kMagic.size() + kFooterRecordBytes) Fail(0, "too short for an MCAP file");
  if (b_.substr(0, kMagic.size()) != kMagic) Fail(0, "no MCAP magic at the start");
  if (b_.substr(size - kMagic.size()) != kMagic) Fail(size - 8, "no MCAP magic at the end");
  const std::uint64_t footer_at = size - kMagic.size() - kFooterRecordBytes;
  const RawRecord footer = Read(footer_at, size - kMagic.size());
  if (footer.op != static_cast<std::uint8_t>(Opcode::kFooter)) {
    Fail(footer_at, "no Footer record before the closing magic");
  }
  out_.footer = Decode(footer, DecodeFooter);

  std::uint64_t pos = kMagic.size();
  const RawRecord header = Read(pos, footer_at);
  if (header.op != static_cast<std::uint8_t>(Opcode::kHeader)) Fail(pos, "no Header first");
  out_.header = Decode(header, DecodeHeader);
  pos = header.end;
  std::uint64_t data_end = 0;
  while (data_end == 0) {
    const RawRecord r = Read(pos, footer_at);
    const auto op = static_cast<Opcode>(r.op);
    if (op != Opcode::kMessageIndex) in_index_group_ = false;
    switch (op) {
      case Opcode::kSchema:
        AddSchema(Decode(r, DecodeSchema), r.offset);
        break;
      case Opcode::kChannel:
        AddChannel(Decode(r, DecodeChannel), r.offset);
        break;
      case Opcode::kMessage:
        AddMessage(Decode(r, DecodeMessage), r.offset);
        break;
      case Opcode::kChunk:
        ReadChunk(r);
        break;
      case Opcode::kMessageIndex:
        ReadMessageIndex(r);
        break;
      case Opcode::kDataEnd: {
        const std::uint32_t crc = Decode(r, [](std::string_view c) {
          return FieldReader(c, "DataEnd").U32("data_section_crc");
        });
        if (crc != 0 && crc != ComputeCrc32(b_.substr(0, r.offset))) {
          Fail(r.offset, "DataEnd data_section_crc mismatch");
        }
        data_end = r.end;
        break;
      }
      case Opcode::kHeader:
      case Opcode::kFooter:
      case Opcode::kChunkIndex:
      case Opcode::kStatistics:
      case Opcode::kSummaryOffset:
      case Opcode::kAttachmentIndex:
      case Opcode::kMetadataIndex:
        Fail(r.offset, "record of opcode " + std::to_string(r.op) + " in the data section");
      default:
        break;  // attachments, metadata, unknown opcodes: skipped as the spec allows
    }
    pos = r.end;
  }
  std::vector<ChunkIndex> seen;
  for (const ChunkFacts& c : chunks_) seen.push_back(c.seen);
  ReadSummarySection(b_, name_, data_end, footer_at, seen, out_);
  return std::move(out_);
}

}  // namespace

McapContents ParseMcap(std::string_view bytes, const std::string& name) {
  return Parser(bytes, name).Run();
}

McapContents ReadMcapFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uint64_t>(size) > kMaxReadBytes) {
    throw InputError(path + ": larger than " + std::to_string(kMaxReadBytes) + " bytes");
  }
  in.seekg(0);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), size);
  if (!in) throw InputError(path + ": read failed");
  return ParseMcap(bytes, path);
}

}  // namespace dsloc::mcap
