// The Summary and Summary Offset sections, checked against the data section.
// Source: MCAP specification (mcap.dev/spec), "Summary Section", "Summary Offset Section".
#include "core/io/mcap/internal/summary_reader.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/io/input_error.h"
#include "core/io/mcap/crc32.h"
#include "core/io/mcap/record_codec.h"

namespace dsloc::mcap {
namespace {

struct Group {
  std::uint64_t start = 0;
  std::uint64_t end = 0;
};

bool SameChunkIndex(const ChunkIndex& a, const ChunkIndex& b) {
  return a.message_start_time == b.message_start_time && a.message_end_time == b.message_end_time &&
         a.chunk_start_offset == b.chunk_start_offset && a.chunk_length == b.chunk_length &&
         a.message_index_offsets == b.message_index_offsets &&
         a.message_index_length == b.message_index_length && a.compression == b.compression &&
         a.compressed_size == b.compressed_size && a.uncompressed_size == b.uncompressed_size;
}

Statistics CountData(const McapContents& c) {
  Statistics s;
  s.message_count = c.messages.size();
  s.schema_count = static_cast<std::uint16_t>(c.schemas.size());
  s.channel_count = static_cast<std::uint32_t>(c.channels.size());
  s.chunk_count = static_cast<std::uint32_t>(c.chunks);
  for (std::size_t i = 0; i < c.messages.size(); ++i) {
    const std::uint64_t t = c.messages[i].log_time;
    s.message_start_time = i == 0 ? t : std::min(s.message_start_time, t);
    s.message_end_time = i == 0 ? t : std::max(s.message_end_time, t);
    ++s.channel_message_counts[c.messages[i].channel_id];
  }
  return s;
}

}  // namespace

void ReadSummarySection(std::string_view bytes, const std::string& name, std::uint64_t data_end,
                        std::uint64_t footer_at, const std::vector<ChunkIndex>& seen,
                        McapContents& out) {
  const auto fail = [&name](std::uint64_t at, const std::string& what) {
    throw InputError(name + ": offset " + std::to_string(at) + ": " + what);
  };
  const Footer& footer = out.footer;
  if (footer.summary_start == 0) {
    if (data_end != footer_at) fail(data_end, "records after DataEnd but no summary_start");
    return;
  }
  if (footer.summary_start != data_end) {
    fail(footer_at, "Footer summary_start " + std::to_string(footer.summary_start) +
                        " is not the end of the data section (" + std::to_string(data_end) + ")");
  }
  const std::uint64_t summary_end =
      footer.summary_offset_start != 0 ? footer.summary_offset_start : footer_at;
  if (summary_end < data_end || summary_end > footer_at) {
    fail(footer_at, "Footer summary_offset_start outside the file's summary");
  }
  if (footer.summary_crc != 0 &&
      footer.summary_crc !=
          ComputeCrc32(bytes.substr(data_end, footer_at + 1 + 8 + 16 - data_end))) {
    fail(footer_at, "Footer summary_crc mismatch");
  }
  std::map<std::uint8_t, Group> groups;
  std::uint8_t last_op = 0;
  const auto walk = [&](std::uint64_t from, std::uint64_t to, auto on_record) {
    std::uint64_t pos = from;
    while (pos < to) {
      if (to - pos < 9) fail(pos, "a record header runs past its section's end");
      FieldReader h(bytes.substr(pos, 9), "record header");
      const std::uint8_t op = h.U8("opcode");
      const std::uint64_t len = h.U64("length");
      if (len > to - pos - 9) fail(pos, "a record runs past its section's end");
      try {
        on_record(op, pos, bytes.substr(pos + 9, len), pos + 9 + len);
      } catch (const InputError&) {
        throw;
      } catch (const std::runtime_error& e) {
        fail(pos, e.what());
      }
      pos += 9 + len;
    }
  };
  walk(data_end, summary_end,
       [&](std::uint8_t op, std::uint64_t at, std::string_view content, std::uint64_t end) {
         auto [it, fresh] = groups.emplace(op, Group{at, end});
         if (!fresh) {
           if (last_op != op)
             fail(at, "summary records of opcode " + std::to_string(op) +
                          " are not one contiguous group");
           it->second.end = end;
         }
         last_op = op;
         switch (static_cast<Opcode>(op)) {
           case Opcode::kSchema: {
             const Schema s = DecodeSchema(content);
             const auto d = out.schemas.find(s.id);
             if (d == out.schemas.end() || d->second.name != s.name || d->second.data != s.data ||
                 d->second.encoding != s.encoding) {
               fail(at,
                    "summary Schema " + std::to_string(s.id) + " differs from the data section's");
             }
             break;
           }
           case Opcode::kChannel: {
             const Channel c = DecodeChannel(content);
             const auto d = out.channels.find(c.id);
             if (d == out.channels.end() || d->second.topic != c.topic ||
                 d->second.schema_id != c.schema_id ||
                 d->second.message_encoding != c.message_encoding) {
               fail(at,
                    "summary Channel " + std::to_string(c.id) + " differs from the data section's");
             }
             break;
           }
           case Opcode::kStatistics:
             if (out.statistics) fail(at, "a second Statistics record");
             out.statistics = DecodeStatistics(content);
             break;
           case Opcode::kChunkIndex:
             out.chunk_indexes.push_back(DecodeChunkIndex(content));
             break;
           default:
             fail(at, "unexpected record of opcode " + std::to_string(op) + " in the summary");
         }
       });
  if (footer.summary_offset_start != 0) {
    walk(footer.summary_offset_start, footer_at,
         [&](std::uint8_t op, std::uint64_t at, std::string_view content, std::uint64_t) {
           if (op != static_cast<std::uint8_t>(Opcode::kSummaryOffset)) {
             fail(at, "a record other than Summary Offset in the summary offset section");
           }
           const SummaryOffset s = DecodeSummaryOffset(content);
           const auto g = groups.find(s.group_opcode);
           if (g == groups.end() || g->second.start != s.group_start ||
               g->second.end - g->second.start != s.group_length) {
             fail(at, "Summary Offset for opcode " + std::to_string(s.group_opcode) +
                          " does not match the summary's group");
           }
           out.summary_offsets.push_back(s);
         });
  }
  if (out.chunk_indexes.size() != seen.size()) {
    fail(data_end, std::to_string(out.chunk_indexes.size()) + " Chunk Index records for " +
                       std::to_string(seen.size()) + " chunks");
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!SameChunkIndex(out.chunk_indexes[i], seen[i])) {
      fail(seen[i].chunk_start_offset, "its Chunk Index disagrees with the chunk");
    }
  }
  if (out.statistics) {
    const Statistics want = CountData(out);
    const Statistics& s = *out.statistics;
    if (s.message_count != want.message_count || s.schema_count != want.schema_count ||
        s.channel_count != want.channel_count || s.chunk_count != want.chunk_count ||
        s.message_start_time != want.message_start_time ||
        s.message_end_time != want.message_end_time ||
        s.channel_message_counts != want.channel_message_counts) {
      fail(data_end, "Statistics disagree with the data section");
    }
  }
}

}  // namespace dsloc::mcap
