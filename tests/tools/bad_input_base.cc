// The base files of the bad-input table's case folders.
// Source: dsloc scenario, world, robot, map_server and CARMEN schemas (scenarios/README.md).
#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {
namespace {

constexpr const char* kRoom =
    "name: room\n"
    "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n"
    "circles:\n"
    "  - {center: [5, 4], radius: 0.5}\n";

constexpr const char* kLaser =
    "  - {name: front, pose: [0.2, 0, 0], fov_deg: 180, resolution_deg: 2, range_max: 8,\n"
    "     rate_hz: 10}\n";

}  // namespace

std::string RobotWith(const std::string& footprint, const std::string& lasers) {
  return "name: bot\nmass: 30\nfootprint: " + footprint +
         "\nlimits: {max_linear: 1.0, max_angular: 2.0, max_linear_accel: 1.0, "
         "max_angular_accel: 3.0}\nwheels: {radius: 0.1, base: 0.4}\nlasers:\n" +
         lasers;
}

std::string WorldWith(const std::string& keys) {
  return "name: w\nboundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n" + keys;
}

std::string SimWith(const std::string& keys) {
  return "world: room.yaml\nrobot: bot.yaml\n" + keys;
}

std::string LoopWith(const std::string& keys) {
  return SimWith("start: [2, 2, 0]\nduration: 2\nlocalization: {initial_pose: known}\n" + keys);
}

const std::map<std::string, std::string>& BaseFiles() {
  static const std::map<std::string, std::string> files = [] {
    std::map<std::string, std::string> f;
    f["room.yaml"] = kRoom;
    f["bot.yaml"] = RobotWith("{radius: 0.3}", kLaser);
    f["sim.yaml"] = SimWith("start: [2, 2, 0]\nduration: 1\n");
    f["loop.yaml"] = LoopWith("expect: {published_error: {max_below: 0.5}}\n");
    std::string ranges;
    for (int i = 0; i < 181; ++i) ranges += " 3.0";
    f["log.log"] = "FLASER 181" + ranges + " 1 1 0 1 1 0 100.0 host 100.0\nFLASER 181" + ranges +
                   " 1.1 1 0 1.1 1 0 100.2 host 100.2\n";
    f["map.yaml"] =
        "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    f["map.pgm"] = std::string("P5\n4 4\n255\n") + std::string(16, static_cast<char>(254));
    return f;
  }();
  return files;
}

}  // namespace dsloc::bad_input
