// Bad-input rows of the CARMEN reader's decisions: PARAMs that contradict the beams they
// describe, out-of-range PARAMs, reader flags out of their caps or given for a sim scenario,
// and replay localization keys replay does not use.
// Source: core/io/carmen_report.h; tools/cli_carmen.h; scenarios/run_scenario.h.
#include <string>

#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {
namespace {

// A CARMEN log of `params` lines and two FLASER scans of `beams` beams.
std::map<std::string, std::string> LogWith(const std::string& params, int beams) {
  std::string ranges;
  for (int i = 0; i < beams; ++i) ranges += " 3.0";
  const std::string n = "FLASER " + std::to_string(beams);
  return {{"b.log", params + n + ranges + " 1 1 0 1 1 0 100.0 host 100.0\n" + n + ranges +
                        " 1.1 1 0 1.1 1 0 100.2 host 100.2\n"}};
}

}  // namespace

std::vector<Case> CarmenCases() {
  const std::string build = "map build b.log -o m.yaml";
  const std::string res = "PARAM laser_front_laser_resolution 0.5 nohost 0\n";
  return {
      {"carmen",
       "fov_disagrees_with_beams_and_resolution",
       LogWith(res + "PARAM laser_front_laser_fov 90 nohost 0\n", 361),
       "",
       build,
       2,
       "b.log:2: PARAM laser_front_laser_fov 90 disagrees with 361 beams at PARAM "
       "laser_front_laser_resolution 0.5 (line 1), which span 180 deg",
       {},
       {"m.yaml", "m.pgm"}},
      {"carmen", "fov_radians_disagree_too",
       LogWith(res + "PARAM laser_front_laser_fov 1.5 nohost 0\n", 361), "", build, 2,
       "(read as 1.5 deg or 85.9437 deg from radians); give --fov DEG"},
      {"carmen", "replay_fov_disagrees",
       LogWith(res + "PARAM laser_front_laser_fov 270 nohost 0\n", 361), "",
       "replay b.log --map map.yaml", 2, "b.log:2: PARAM laser_front_laser_fov 270 disagrees"},
      {"carmen", "fov_beyond_a_turn", LogWith("PARAM laser_front_laser_fov 400 nohost 0\n", 181),
       "", build, 2, "b.log:1: PARAM laser_front_laser_fov: expected a field of view in (0, 360]"},
      {"carmen", "fov_zero", LogWith("PARAM laser_front_laser_fov 0 nohost 0\n", 181), "", build, 2,
       "b.log:1: PARAM laser_front_laser_fov: expected a field of view"},
      {"carmen", "fov_word", LogWith("PARAM laser_front_laser_fov wide nohost 0\n", 181), "", build,
       2, "b.log:1: PARAM laser_front_laser_fov is not a number: 'wide'"},
      {"carmen", "resolution_beyond_a_turn",
       LogWith("PARAM laser_front_laser_resolution 2 nohost 0\n", 361), "", build, 2,
       "b.log:1: PARAM laser_front_laser_resolution 2: 361 beams at 2 deg span 720 deg"},
      {"carmen", "resolution_negative",
       LogWith("PARAM laser_front_laser_resolution -1 nohost 0\n", 181), "", build, 2,
       "b.log:1: PARAM laser_front_laser_resolution: expected an angle > 0 deg"},
      {"carmen", "range_param_zero", LogWith("PARAM robot_front_laser_max 0 nohost 0\n", 181), "",
       build, 2, "b.log:1: PARAM robot_front_laser_max: expected a range > 0 m, got '0'"},
      {"carmen", "offset_param_word",
       LogWith("PARAM robot_frontlaser_offset ahead nohost 0\n", 181), "", build, 2,
       "b.log:1: PARAM robot_frontlaser_offset is not a number: 'ahead'"},
      {"cap",
       "fov_flag_beyond_a_turn",
       {},
       "",
       "map build log.log -o m.yaml --fov 400",
       2,
       "expected a number in [0.001, 360] deg, got '400'"},
      {"cap",
       "max_range_flag_huge",
       {},
       "",
       "map build log.log -o m.yaml --max-range 1e6",
       2,
       "expected a number in [0.001, 1000] m"},
      {"cap",
       "laser_offset_flag_far",
       {},
       "",
       "replay log.log --map map.yaml --laser-offset 11",
       2,
       "expected a number in [-10, 10] m"},
      {"file",
       "fov_flag_for_a_sim_scenario",
       {},
       "",
       "map build sim.yaml -o m.yaml --fov 180",
       2,
       "sim.yaml: --fov, --max-range, --laser-offset and --clip-to-max-range apply to CARMEN "
       "logs only"},
      {"yaml",
       "replay_localization_map_resolution",
       {{"l.yaml", "thresholds: {corruption_percent: 80}\nmap_resolution: 0.05\n"}},
       "",
       "replay log.log --map map.yaml --localization l.yaml",
       2,
       "l.yaml:2:17: map_resolution: not used by replay (its map comes from --map); replay "
       "supports initial_pose"},
  };
}

}  // namespace dsloc::bad_input
