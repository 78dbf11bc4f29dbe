// dsloc's data as Foxglove messages in their JSON encoding: Time, Pose, PoseInFrame,
// PosesInFrame, LaserScan, Grid, FrameTransform, SceneUpdate, Log.
// Source: Foxglove schemas (docs.foxglove.dev/docs/visualization/message-schemas), JSON encoding.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "sim/crowd.h"
#include "sim/trace_format.h"

namespace dsloc::foxglove {

// {"sec", "nsec"} of a time in nanoseconds.
Json Time(std::uint64_t ns);
// {"position": {x, y, z}, "orientation": {x, y, z, w}} of a planar pose (yaw about z).
Json Pose(const Pose2& p, double z = 0.0);

Json PoseInFrame(std::uint64_t ns, std::string_view frame, const Pose2& p);
Json PosesInFrame(std::uint64_t ns, std::string_view frame, const std::vector<Pose2>& poses);
// Beams from angle_min by angle_increment; no return (+inf) and invalid readings (NaN) become 0,
// below every range_min, which Foxglove draws as no point. No intensities.
Json LaserScanMessage(std::uint64_t ns, std::string_view frame, const LaserScan& scan);
// One INT8 field "occupancy" per cell (-1 unknown, 0 free, 100 occupied), rows from the grid's
// origin corner (cell (0,0)) upward, base64 encoded; the pose is the grid's origin.
Json GridMessage(std::uint64_t ns, std::string_view frame, const OccupancyGrid& grid);
// `child` in `parent`: translation and rotation of the planar pose.
Json FrameTransform(std::uint64_t ns, std::string_view parent, std::string_view child,
                    const Pose2& child_in_parent);
// One entity "pedestrians" (replacing the previous one): a cylinder (body) and a sphere (head)
// per pedestrian, standing on the floor.
Json PedestrianScene(std::uint64_t ns, std::string_view frame,
                     const std::vector<PedestrianState>& people);
// Level INFO (2).
Json LogMessage(std::uint64_t ns, std::string_view name, std::string_view message);

std::string Base64(std::string_view bytes);

}  // namespace dsloc::foxglove
