// dsloc's data as Foxglove JSON messages.
// Source: Foxglove schemas (docs.foxglove.dev/docs/visualization/message-schemas); RFC 4648.
#include "scenarios/mcap/foxglove_messages.h"

#include <cmath>

namespace dsloc::foxglove {
namespace {

constexpr int kPoseDigits = 4;        // 0.1 mm
constexpr int kQuaternionDigits = 6;  // ~1e-4 deg
constexpr int kRangeDigits = 3;       // 1 mm

constexpr double kPersonHeight = 1.7;  // m, body cylinder
constexpr double kHeadSize = 0.25;     // m, head sphere diameter

Json Vector3(double x, double y, double z, int digits) {
  Json v;
  v["x"] = JsonFixed(x, digits);
  v["y"] = JsonFixed(y, digits);
  v["z"] = JsonFixed(z, digits);
  return v;
}

Json Quaternion(double yaw) {
  Json q;
  q["x"] = 0.0;
  q["y"] = 0.0;
  q["z"] = JsonFixed(std::sin(yaw / 2.0), kQuaternionDigits);
  q["w"] = JsonFixed(std::cos(yaw / 2.0), kQuaternionDigits);
  return q;
}

Json Color(double r, double g, double b, double a) {
  Json c;
  c["r"] = r;
  c["g"] = g;
  c["b"] = b;
  c["a"] = a;
  return c;
}

}  // namespace

Json Time(std::uint64_t ns) {
  Json t;
  t["sec"] = ns / 1'000'000'000u;
  t["nsec"] = ns % 1'000'000'000u;
  return t;
}

Json Pose(const Pose2& p, double z) {
  Json j;
  j["position"] = Vector3(p.x, p.y, z, kPoseDigits);
  j["orientation"] = Quaternion(p.theta);
  return j;
}

Json PoseInFrame(std::uint64_t ns, std::string_view frame, const Pose2& p) {
  Json j;
  j["timestamp"] = Time(ns);
  j["frame_id"] = frame;
  j["pose"] = Pose(p);
  return j;
}

Json PosesInFrame(std::uint64_t ns, std::string_view frame, const std::vector<Pose2>& poses) {
  Json j;
  j["timestamp"] = Time(ns);
  j["frame_id"] = frame;
  Json list = Json::array();
  for (const Pose2& p : poses) list.push_back(Pose(p));
  j["poses"] = std::move(list);
  return j;
}

Json LaserScanMessage(std::uint64_t ns, std::string_view frame, const LaserScan& scan) {
  Json j;
  j["timestamp"] = Time(ns);
  j["frame_id"] = frame;
  j["pose"] = Pose(Pose2{});
  const std::size_t n = scan.ranges.size();
  j["start_angle"] = JsonFixed(scan.angle_min, kQuaternionDigits);
  j["end_angle"] = JsonFixed(n > 0 ? scan.BeamAngle(n - 1) : scan.angle_min, kQuaternionDigits);
  Json ranges = Json::array();
  for (std::size_t i = 0; i < n; ++i) {
    ranges.push_back(std::isfinite(scan.ranges[i]) ? JsonFixed(scan.ranges[i], kRangeDigits)
                                                   : Json(0.0));
  }
  j["ranges"] = std::move(ranges);
  j["intensities"] = Json::array();
  return j;
}

Json GridMessage(std::uint64_t ns, std::string_view frame, const OccupancyGrid& grid) {
  Json j;
  j["timestamp"] = Time(ns);
  j["frame_id"] = frame;
  j["pose"] = Pose(grid.origin());
  j["column_count"] = grid.width();
  Json cell;
  cell["x"] = grid.resolution();
  cell["y"] = grid.resolution();
  j["cell_size"] = std::move(cell);
  j["row_stride"] = grid.width();
  j["cell_stride"] = 1;
  Json field;
  field["name"] = "occupancy";
  field["offset"] = 0;
  field["type"] = 2;  // INT8
  j["fields"] = Json::array({field});
  std::string bytes;
  bytes.reserve(grid.cells().size());
  for (const Cell c : grid.cells()) bytes.push_back(static_cast<char>(static_cast<std::int8_t>(c)));
  j["data"] = Base64(bytes);
  return j;
}

Json FrameTransform(std::uint64_t ns, std::string_view parent, std::string_view child,
                    const Pose2& child_in_parent) {
  Json j;
  j["timestamp"] = Time(ns);
  j["parent_frame_id"] = parent;
  j["child_frame_id"] = child;
  j["translation"] = Vector3(child_in_parent.x, child_in_parent.y, 0.0, kPoseDigits);
  j["rotation"] = Quaternion(child_in_parent.theta);
  return j;
}

Json PedestrianScene(std::uint64_t ns, std::string_view frame,
                     const std::vector<PedestrianState>& people) {
  Json cylinders = Json::array(), spheres = Json::array();
  for (const PedestrianState& p : people) {
    const Pose2 at{p.position.x, p.position.y, p.heading};
    Json body;
    body["pose"] = Pose(at, kPersonHeight / 2.0);
    body["size"] = Vector3(2.0 * p.radius, 2.0 * p.radius, kPersonHeight, kPoseDigits);
    body["bottom_scale"] = 1.0;
    body["top_scale"] = 1.0;
    body["color"] = p.gathering ? Color(0.9, 0.5, 0.1, 0.9) : Color(0.2, 0.5, 0.9, 0.9);
    cylinders.push_back(std::move(body));
    Json head;
    head["pose"] = Pose(at, kPersonHeight + kHeadSize / 2.0);
    head["size"] = Vector3(kHeadSize, kHeadSize, kHeadSize, kPoseDigits);
    head["color"] = Color(0.95, 0.8, 0.7, 1.0);
    spheres.push_back(std::move(head));
  }
  Json e;
  e["timestamp"] = Time(ns);
  e["frame_id"] = frame;
  e["id"] = "pedestrians";
  e["lifetime"] = Time(0);
  e["frame_locked"] = false;
  for (const char* empty : {"metadata", "arrows", "cubes"}) e[empty] = Json::array();
  e["spheres"] = std::move(spheres);
  e["cylinders"] = std::move(cylinders);
  for (const char* empty : {"lines", "triangles", "texts", "models"}) e[empty] = Json::array();
  Json j;
  j["deletions"] = Json::array();
  j["entities"] = Json::array({e});
  return j;
}

Json LogMessage(std::uint64_t ns, std::string_view name, std::string_view message) {
  Json j;
  j["timestamp"] = Time(ns);
  j["level"] = 2;  // INFO
  j["message"] = message;
  j["name"] = name;
  j["file"] = "";
  j["line"] = 0;
  return j;
}

std::string Base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i])) << 16 |
                            static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1]))
                                << 8 |
                            static_cast<std::uint8_t>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(kAlphabet[(v >> (6 * k)) & 0x3F]);
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1])) << 8;
    out.push_back(kAlphabet[(v >> 18) & 0x3F]);
    out.push_back(kAlphabet[(v >> 12) & 0x3F]);
    out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 0x3F] : '=');
    out.push_back('=');
  }
  return out;
}

}  // namespace dsloc::foxglove
