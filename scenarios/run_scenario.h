// A closed-loop scenario: the simulation keys plus the localizer, the behaviours' goals, timed
// events (kidnapping) and the `expect:` block. Source: dsloc scenario schema (scenarios/README.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/localizer/localizer_params.h"
#include "scenarios/expectations.h"
#include "scenarios/fault_event.h"
#include "scenarios/sim_scenario.h"
#include "scenarios/yaml_patch.h"

namespace dsloc {

// `events: [{at, kidnap: [x, y, deg]}]`: at `at` the robot is carried to `to` (teleported in the
// simulator; the odometry does not notice). Times strictly increase and lie inside the run.
struct KidnapEvent {
  double at = 0.0;  // s
  Pose2 to;
  std::string where;  // file:line:col: events[i].kidnap, for the run-time free-space check
};

struct BehaviourSpec {
  std::vector<Vec2> goals;  // visited in order while the net says P12
  bool loop_goals = true;
  double speed = 0.5;          // m/s on planned paths
  double explore_speed = 0.4;  // m/s while exploring randomly (P13)
};

struct RunScenario {
  SimScenario sim;
  std::string name;  // file stem
  bool initial_pose_known = false;
  double map_resolution = 0.05;
  bool feature_map = false;  // extract a line feature map from the map (enables P1/P9)
  LocalizerParams localizer;
  BehaviourSpec behaviour;
  bool scripted_motion = false;  // `motion:` given: the script drives, not the behaviours
  std::vector<KidnapEvent> kidnaps;
  std::vector<FaultEvent> faults;  // `faults:`, applied between the simulator and the localizer
  Expectations expect;
  // Set when the `expect:` block checks nothing (`published_error: off` alone): `dsloc run`
  // refuses it (RequireExpectations); other tools (render) may still run it. Without an
  // `expect:` block the published-error check is on, so such a file has one check.
  std::string no_expectations;
};

// Throws InputError with s.no_expectations when it is set.
void RequireExpectations(const RunScenario& s);

RunScenario LoadRunScenario(const std::string& path);
// Values written into the scenario file and into its robot file before they are read (a sweep's
// scenario parameters): the loader's rules and messages apply to them as to the files' own.
struct ScenarioPatch {
  YamlPatch scenario;
  YamlPatch robot;
};
RunScenario LoadRunScenario(const std::string& path, const ScenarioPatch& patch);

// A file holding only a `localization:` block's keys (scenarios/README.md), e.g. for
// `dsloc replay --localization`: the localizer parameters over `defaults` for a robot with
// `drive`. initial_pose, map_resolution and feature_map are validated but belong to scenarios.
LocalizerParams LoadLocalizerParams(const std::string& path, const LocalizerParams& defaults,
                                    DriveType drive);

// The same file as `dsloc replay --localization` reads it: initial_pose (known = around the
// log's first reference pose) and feature_map are honoured; map_resolution (the map comes from
// --map) is refused with its file:line:col and what replay supports.
struct ReplayLocalization {
  LocalizerParams params;
  bool initial_pose_known = false;
  bool feature_map = false;
};
ReplayLocalization LoadReplayLocalization(const std::string& path, const LocalizerParams& defaults,
                                          DriveType drive);

}  // namespace dsloc
