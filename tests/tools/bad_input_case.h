// One row of the bad-input regression table: the files of the case (written inline into a
// fresh folder beside base files), the command line, the expected exit code and message.
// Source: dsloc input rules (exit 2, file + key path + what was expected; outputs never damaged).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace dsloc::bad_input {

struct Case {
  std::string cls;                           // the class of bad input, e.g. "output", "cap", "seed"
  std::string name;                          // unique within the table; the test's name
  std::map<std::string, std::string> files;  // name -> content, beside the base files
  std::string setup;                         // sh commands run in the folder first ("" none)
  std::string args;                          // dsloc arguments, run in the folder
  int exit_code = 2;
  std::string message;                 // a fragment stderr must hold
  std::vector<std::string> unchanged;  // files whose bytes the command must not change
  std::vector<std::string> absent;     // files that must not exist afterwards
};

// The base files every case folder holds: world `room.yaml` (10 x 8 m, a pillar of radius 0.5
// at (5, 4)), robot `bot.yaml` (radius 0.3, one laser), `sim.yaml` (sim-only, 1 s), `loop.yaml`
// (closed loop, 2 s, with an expect block), `log.log` (a two-scan CARMEN log) and `map.yaml` +
// `map.pgm` (a 4 x 4 map_server map).
const std::map<std::string, std::string>& BaseFiles();

// `sim.yaml`'s world and robot lines followed by `keys` (a scenario without start/duration
// unless `keys` gives them).
std::string SimWith(const std::string& keys);
// `loop.yaml` with `keys` in place of its expect block.
std::string LoopWith(const std::string& keys);
// `bot.yaml` with `lasers` (YAML list text) and `footprint` (mapping text) replaced.
std::string RobotWith(const std::string& footprint, const std::string& lasers);
// A world named w with the room's boundary followed by `keys`.
std::string WorldWith(const std::string& keys);

// The table, in parts by class.
std::vector<Case> OutputCases();
std::vector<Case> RenderCases();
std::vector<Case> CapCases();
std::vector<Case> SizeCases();
std::vector<Case> ScenarioCases();
std::vector<Case> FileCases();
std::vector<Case> CarmenCases();

}  // namespace dsloc::bad_input
