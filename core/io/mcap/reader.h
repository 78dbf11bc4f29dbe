// A strict reader of whole MCAP files, for round-trip tests and checks: every record parsed, the
// data, summary and chunk CRCs, message indexes, chunk indexes, statistics and summary offsets
// checked against what the data section really holds.
// Source: MCAP specification (mcap.dev/spec), "File Structure", "Records", "Summary Section".
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/mcap/records.h"

namespace dsloc::mcap {

// Files larger than this are refused (the reader holds the whole file in memory).
inline constexpr std::uint64_t kMaxReadBytes = std::uint64_t{1} << 30;

struct McapContents {
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;  // in data-section order
  std::vector<ChunkIndex> chunk_indexes;
  std::optional<Statistics> statistics;
  std::vector<SummaryOffset> summary_offsets;
  Footer footer;
  std::size_t chunks = 0;
  std::size_t message_indexes = 0;
  std::vector<std::string> chunk_compressions;  // per chunk, in file order
};

// Parses `bytes` (a whole file called `name` in messages); throws InputError
// "<name>: offset N: <what is wrong>" at the first violation of the specification or mismatch
// between the index/summary records and the data they describe.
McapContents ParseMcap(std::string_view bytes, const std::string& name);
// Reads the file at `path` (at most kMaxReadBytes) and parses it.
McapContents ReadMcapFile(const std::string& path);

}  // namespace dsloc::mcap
