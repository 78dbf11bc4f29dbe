// The Summary and Summary Offset sections of an MCAP file, checked against its data section.
// Source: MCAP specification (mcap.dev/spec), "Summary Section", "Summary Offset Section", Footer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/mcap/reader.h"

namespace dsloc::mcap {

// Reads the summary of `bytes` (a file called `name`) whose data section ends at `data_end` and
// whose Footer (already in out.footer) starts at `footer_at`; `seen` are the chunks as the data
// section holds them. Fills out.chunk_indexes, statistics and summary_offsets; throws InputError
// "<name>: offset N: ..." when a record disagrees with the data, a CRC or an offset is wrong.
void ReadSummarySection(std::string_view bytes, const std::string& name, std::uint64_t data_end,
                        std::uint64_t footer_at, const std::vector<ChunkIndex>& seen,
                        McapContents& out);

}  // namespace dsloc::mcap
