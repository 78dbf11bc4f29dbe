// Records one run as an MCAP file of Foxglove JSON channels: /map (foxglove.Grid, once), /scan
// (LaserScan), /pose/true, /pose/odometry, /pose/published (PoseInFrame), /samples
// (PosesInFrame), /tf (FrameTransform map->odom->base_link->laser), /pedestrians (SceneUpdate),
// /localizer/status (dsloc.LocalizerStatus) and /petri/firings (Log, one per firing).
// Source: MCAP specification (mcap.dev/spec); Foxglove schemas; scenarios/README.md (MCAP).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/filter/sample_set.h"
#include "core/io/mcap/writer.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/map/occupancy_grid.h"
#include "sim/crowd.h"
#include "sim/trace_format.h"

namespace dsloc {

// The largest `max_samples` accepted (poses per /samples message).
inline constexpr int kMcapMaxSamplesCap = 10000;

struct McapExportOptions {
  mcap::Compression compression = mcap::Compression::kZstd;
  // Poses per /samples message: every k-th sample (k = ceil(n / max_samples)) when there are
  // more; in [1, kMcapMaxSamplesCap].
  int max_samples = 200;
};

// Simulated (or log) time in nanoseconds: the MCAP log time; no clock is ever read.
std::uint64_t TickNs(std::int64_t tick, int physics_hz);
std::uint64_t SecondsNs(double seconds);

// Channels (and their schemas) are created at their first message, so the file holds only the
// topics a run has. The transforms use frames map, odom, base_link and laser; map->odom is the
// published pose times the inverse odometry pose (held while none is published, identity at
// first). A simulation's odometry starts at the start pose, so its odometry pose is in "map".
class McapRecorder {
 public:
  // Throws InputError naming `path` when it cannot be written, std::invalid_argument for
  // max_samples out of range. The file appears only at Close (temporary file + rename).
  McapRecorder(const std::string& path, const McapExportOptions& options);

  void Map(const OccupancyGrid& grid);  // at time 0
  void Scan(std::uint64_t ns, const LaserScan& scan);
  void Pose(std::uint64_t ns, const std::string& topic, const Pose2& pose,
            const std::string& frame = "map");
  // map->odom (held), odom->base_link (the odometry pose), base_link->laser (the mount).
  void Transforms(std::uint64_t ns, const Pose2& odometry, const Pose2& laser_in_base);
  void Pedestrians(std::uint64_t ns, const std::vector<PedestrianState>& people);
  // Everything of one localizer update: status, samples, the net's firings since the last call,
  // the published pose (and map->odom from it) when there is one.
  void Localizer(std::uint64_t ns, const LocalizerStep& step, const DiscreteStatusLocalizer& loc,
                 const Pose2& odometry);
  // Finishes the file and moves it into place; returns the messages per topic.
  std::map<std::string, std::uint64_t> Close();

 private:
  void Put(const std::string& topic, const std::string& schema, std::uint64_t ns, const Json& j);

  McapExportOptions options_;
  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> schemas_;
  std::map<std::string, std::uint16_t> channels_;
  std::map<std::string, std::uint64_t> counts_;
  std::size_t firings_seen_ = 0;
  Pose2 map_to_odom_;
};

}  // namespace dsloc
