// "Fast start" for an MP4 file: its metadata box (moov) moved before the media data (mdat), so a
// browser can start playing before the whole file has arrived; the chunk offsets are shifted.
// Source: ISO/IEC 14496-12 (ISO base media file format: box header, moov/trak/mdia/minf/stbl,
// stco and co64 chunk offset boxes).
#pragma once

#include <string>

namespace dsloc {

enum class FastStartResult {
  kMoved,          // moov now precedes mdat
  kAlreadyFirst,   // nothing to do
  kNotApplicable,  // no moov or no mdat at the top level, or an offset would not fit in stco
};

// Rewrites `path` in place (through a temporary beside it and a rename). Throws
// std::runtime_error when the file cannot be read or written, or its boxes are malformed.
FastStartResult MoveMetadataToFront(const std::string& path);

}  // namespace dsloc
