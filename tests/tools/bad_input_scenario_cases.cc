// Bad-input table, scenarios: seeds, poses and walkers against the world, and schedules
// (spawn/despawn, windows, expectations, motion). Source: scenarios/README.md.
#include <string>

#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {
namespace {

std::map<std::string, std::string> Sim(const std::string& keys) {
  return {{"s.yaml", SimWith(keys)}};
}
std::map<std::string, std::string> SimAt(const std::string& keys) {
  return Sim("start: [2, 2, 0]\nduration: 1\n" + keys);
}
std::map<std::string, std::string> Walker(const std::string& walker) {
  return SimAt("pedestrians:\n  walkers:\n    - " + walker + "\n");
}
std::map<std::string, std::string> Loop(const std::string& keys) {
  return {{"l.yaml", LoopWith(keys)}};
}

}  // namespace

std::vector<Case> ScenarioCases() {
  const std::string u64 = "expected an unsigned 64-bit integer";
  const std::string place = "expected a place at least 0.30 m from walls and obstacles";
  const std::string inside = "expected a point inside the world";
  const std::string coord = "expected a number in [-10000, 10000]";
  return {
      {"seed", "sim_minus_one", {}, "", "sim sim.yaml --seed -1", 2, u64},
      {"seed", "sim_two_to_the_64", {}, "", "sim sim.yaml --seed 18446744073709551616", 2, u64},
      {"seed", "sim_exponent", {}, "", "sim sim.yaml --seed 1e3", 2, u64},
      {"seed", "sim_plus_sign", {}, "", "sim sim.yaml --seed +5", 2, u64},
      {"seed", "sim_hex", {}, "", "sim sim.yaml --seed 0x10", 2, u64},
      {"seed", "sim_word", {}, "", "sim sim.yaml --seed abc", 2, u64},
      {"seed", "sim_leading_space", {}, "", "sim sim.yaml --seed ' 5'", 2, u64},
      {"seed", "sim_empty", {}, "", "sim sim.yaml --seed ''", 2, u64},
      {"seed", "run_minus_one", {}, "", "run loop.yaml --seed -1", 2, u64},
      {"seed", "run_two_to_the_64", {}, "", "run loop.yaml --seed 18446744073709551616", 2, u64},
      {"seed", "render_minus_one", {}, "", "render sim.yaml -o v.mp4 --seed -1", 2, u64},
      {"seed", "replay_minus_one", {}, "", "replay log.log --map map.yaml --seed -1", 2, u64},
      {"seed", "yaml_minus_one", SimAt("seed: -1\n"), "", "sim s.yaml", 2,
       "seed: expected an unsigned 64-bit integer seed, got '-1'"},
      {"seed", "yaml_two_to_the_64", SimAt("seed: 18446744073709551616\n"), "", "sim s.yaml", 2,
       "an unsigned 64-bit integer seed"},
      {"seed", "yaml_fraction", SimAt("seed: 1.5\n"), "", "sim s.yaml", 2,
       "an unsigned 64-bit integer seed"},
      {"seed", "yaml_plus_sign", SimAt("seed: +7\n"), "", "sim s.yaml", 2,
       "an unsigned 64-bit integer seed"},
      {"placement", "start_inside_pillar", Sim("start: [5, 4, 0]\n"), "", "sim s.yaml", 2,
       "s.yaml:3:8: start: " + place},
      {"placement", "start_touching_pillar", Sim("start: [5.6, 4, 0]\n"), "", "sim s.yaml", 2,
       place},
      {"placement", "start_in_boundary_wall", Sim("start: [0, 4, 0]\n"), "", "sim s.yaml", 2,
       place},
      {"placement", "start_outside_map", Sim("start: [20, 20, 0]\n"), "", "sim s.yaml", 2,
       "start: " + inside},
      {"placement", "start_1e308", Sim("start: [1e308, 0, 0]\n"), "", "sim s.yaml", 2,
       "start[0]: " + coord},
      {"placement",
       "start_outside_map_run",
       {{"l.yaml", SimWith("start: [-3, 2, 0]\nexpect: {}\n")}},
       "",
       "run l.yaml",
       2,
       inside},
      {"placement", "walker_in_pillar", Walker("{start: [5, 4]}"), "", "sim s.yaml", 2,
       "pedestrians.walkers[0].start: expected a place at least"},
      {"placement", "walker_outside_map", Walker("{start: [50, 4]}"), "", "sim s.yaml", 2,
       "walkers[0].start: " + inside},
      {"placement", "walker_start_1e308", Walker("{start: [1e308, 4]}"), "", "sim s.yaml", 2,
       coord},
      {"placement", "walker_route_outside_map", Walker("{start: [7, 6], route: [[8, 6], [30, 6]]}"),
       "", "sim s.yaml", 2, "walkers[0].route: expected a point inside the world"},
      {"placement", "walker_route_below_map", Walker("{start: [7, 6], route: [[7, -0.5]]}"), "",
       "sim s.yaml", 2, "route: expected a point inside the world"},
      {"placement", "walker_route_1e308", Walker("{start: [7, 6], route: [[1e308, 4]]}"), "",
       "sim s.yaml", 2, coord},
      {"placement", "spawner_in_pillar",
       SimAt("pedestrians:\n  spawners:\n    - {at: [5, 4], every: 2, count: 2, route: [[8, "
             "6]]}\n"),
       "", "sim s.yaml", 2, "spawners[0].at: expected a place"},
      {"placement", "spawner_route_outside",
       SimAt("pedestrians:\n  spawners:\n    - {at: [8, 6], every: 2, count: 2, route: [[8, "
             "-6]]}\n"),
       "", "sim s.yaml", 2, "spawners[0].route: " + inside},
      {"placement", "group_on_pillar",
       SimAt("pedestrians:\n  groups:\n    - {size: 3, start: [5, 4], spread: 0.3}\n"), "",
       "sim s.yaml", 2, "groups[0].start: expected a place"},
      {"placement", "gathering_outside",
       SimAt("pedestrians:\n  gatherings:\n    - {size: 2, start: [40, 4], gather: {target: "
             "robot}}\n"),
       "", "sim s.yaml", 2, "gatherings[0].start: " + inside},
      {"placement", "gather_point_1e308",
       Walker("{start: [7, 6], gather: {target: point, point: [1e308, 1]}}"), "", "sim s.yaml", 2,
       coord},
      {"placement", "kidnap_outside_map",
       Loop("events: [{at: 1, kidnap: [30, 2, 0]}]\nexpect: {}\n"), "", "run l.yaml", 2,
       "events[0].kidnap: (30.00, 2.00) is outside the map"},
      {"placement", "kidnap_1e308", Loop("events: [{at: 1, kidnap: [1e308, 2, 0]}]\nexpect: {}\n"),
       "", "run l.yaml", 2, "events[0].kidnap[0]: " + coord},
      {"placement", "goal_in_pillar", Loop("behaviour: {goals: [[5, 4]]}\nexpect: {}\n"), "",
       "run l.yaml", 2, "behaviour.goals[0]: (5.00, 4.00) is outside the map, inside an obstacle"},
      {"placement", "goal_1e308", Loop("behaviour: {goals: [[1e308, 4]]}\nexpect: {}\n"), "",
       "run l.yaml", 2, coord},
      {"schedule", "walker_spawns_after_despawn",
       Walker("{start: [7, 6], spawn_time: 10, despawn_time: 5}"), "", "sim s.yaml", 2,
       "walkers[0].despawn_time: expected a time after spawn_time (10.00 s)"},
      {"schedule", "walker_spawns_at_despawn",
       Walker("{start: [7, 6], spawn_time: 3, despawn_time: 3}"), "", "sim s.yaml", 2,
       "despawn_time: expected a time after spawn_time"},
      {"schedule", "pose_error_window_beyond_duration",
       Loop("expect: {pose_error: {max_below: 0.5, window: [0, 100]}}\n"), "", "run l.yaml", 2,
       "expect.pose_error.window: expected a window inside the run: until at most the duration "
       "(2.00 s)"},
      {"schedule", "marking_window_after_the_run",
       Loop("expect: {markings: [{places: [P16], window: [5, 10]}]}\n"), "", "run l.yaml", 2,
       "markings[0].window: expected a window inside the run"},
      {"schedule", "measure_window_beyond_duration",
       Loop("expect: {measures: [{measure: corruption_percent, max_below: 50, window: [1, "
            "3]}]}\n"),
       "", "run l.yaml", 2, "measures[0].window: expected a window inside the run"},
      {"schedule", "converge_before_after_the_run", Loop("expect: {converge_before: 100}\n"), "",
       "run l.yaml", 2, "expect.converge_before: expected a time within the run"},
      {"schedule", "window_until_before_from",
       Loop("expect: {pose_error: {max_below: 0.5, window: [1.5, 1]}}\n"), "", "run l.yaml", 2,
       "until > from"},
      {"schedule", "expect_nothing_but_false_flags",
       Loop("expect: {published_error: off, beats_always_update: false}\n"), "", "run l.yaml", 2,
       "expect: expected at least one check, got none"},
      {"schedule", "expect_published_error_off_only", Loop("expect: {published_error: off}\n"), "",
       "run l.yaml", 2, "expect: expected at least one check, got none"},
      {"schedule", "expect_off_with_seeds", Loop("expect: {published_error: off}\n"), "",
       "run l.yaml --seeds 1-2", 2, "expected at least one check"},
      {"schedule", "motion_without_segments", SimAt("motion: {loop: true}\n"), "", "sim s.yaml", 2,
       "motion.segments: expected a list of at least one segment"},
      {"schedule", "motion_empty_segments", SimAt("motion: {segments: []}\n"), "", "sim s.yaml", 2,
       "motion.segments: expected a list of at least one segment"},
      {"schedule", "motion_zero_duration_segment", SimAt("motion: {segments: [{duration: 0}]}\n"),
       "", "sim s.yaml", 2, "segments[0].duration"},
      {"schedule", "event_after_the_run",
       Loop("events: [{at: 5, kidnap: [2, 3, 0]}]\nexpect: {}\n"), "", "run l.yaml", 2,
       "a time before the end of the run"},
      {"schedule", "events_not_increasing",
       Loop("events: [{at: 1, kidnap: [2, 3, 0]}, {at: 0.5, kidnap: [2, 3, 0]}]\nexpect: {}\n"), "",
       "run l.yaml", 2, "a time after the previous event's"},
      {"schedule", "gather_until_before_from",
       Walker("{start: [7, 6], gather: {target: robot, from: 5, until: 2}}"), "", "sim s.yaml", 2,
       "until: expected a time > from"},
      {"schedule", "despawn_at_end_with_loop",
       Walker("{start: [7, 6], route: [[8, 6]], despawn_at_end: true}"), "", "sim s.yaml", 2,
       "loop: false with despawn_at_end"},
  };
}

}  // namespace dsloc::bad_input
