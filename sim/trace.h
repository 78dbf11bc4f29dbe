// The run trace: one record per scan (tick, true pose, odometry pose, scan stats, pedestrian
// count), a JSONL writer and the trace hash over the exact bits. Source: dsloc determinism rules.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "core/common/random.h"
#include "sim/simulation.h"

namespace dsloc {

// FNV-1a over every field of every scan event, including all ranges, in tick order.
class TraceHash {
 public:
  void Add(const ScanEvent& e, int pedestrians);
  std::uint64_t Digest() const { return h_.Digest(); }
  std::string Hex() const;

 private:
  Fnv1a h_;
};

// One JSON object per line; numbers by JsonFixed (sim/trace_format.h; the hash uses the bits).
std::string TraceLine(const ScanEvent& e, const std::string& laser_name, double time,
                      int pedestrians);
std::string HexDigest(std::uint64_t v);

}  // namespace dsloc
