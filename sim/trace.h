// The run trace: one record per scan (tick, true pose, odometry pose, scan stats, pedestrian
// count), a JSONL writer and the trace hash over the exact bits. Source: dsloc determinism rules.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "core/common/word_hash.h"
#include "sim/simulation.h"

namespace dsloc {

// The hash of everything in a run that can differ between two runs, in tick order: the run's
// seed, rate and length; after every tick the robot (true pose and velocity, odometry, command)
// and every active walker (id, position, velocity, heading, radius, gathering); every scan with
// all its ranges. Two runs with the same hash went through the same states.
class TraceHash {
 public:
  void AddRun(std::uint64_t seed, int physics_hz, std::int64_t total_ticks);
  void AddTick(const Simulation& sim);  // after Simulation::Step()
  void AddScan(const ScanEvent& e);
  WordHash& words() { return h_; }  // for what a caller adds on top (the localizer's outputs)
  std::uint64_t Digest() const { return h_.Digest(); }
  std::string Hex() const;

 private:
  WordHash h_;
};

void HashPose(WordHash& h, const Pose2& p);

// One JSON object per line; numbers by JsonFixed (sim/trace_format.h; the hash uses the bits).
std::string TraceLine(const ScanEvent& e, const std::string& laser_name, double time,
                      int pedestrians);
std::string HexDigest(std::uint64_t v);

}  // namespace dsloc
