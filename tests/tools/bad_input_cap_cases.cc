// Bad-input table, caps on time: durations, walkers, list lengths, samples, rates and seeds are
// refused above their stated caps, naming the cap. Source: dsloc input rules (scenarios/README.md).
#include <string>

#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {
namespace {

// `n` walkers `{start: [x, 2]}` spread along the room.
std::string Walkers(int n) {
  std::string s = "pedestrians:\n  walkers:\n";
  for (int i = 0; i < n; ++i) {
    s += "    - {start: [" + std::to_string(1 + (i % 80) * 0.1) + ", 6.5]}\n";
  }
  return s;
}

// A list of `n` points [1, 1] under `key:` (flow style).
std::string PointList(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += std::string(i ? ", " : "") + "[1, 1]";
  return s + "]";
}

const char* kStart = "start: [2, 2, 0]\n";

}  // namespace

std::vector<Case> CapCases() {
  const std::string cap = "(the duration cap)";
  return {
      {"cap",
       "duration_key_1e9",
       {{"s.yaml", SimWith(std::string(kStart) + "duration: 1e9\n")}},
       "",
       "sim s.yaml",
       2,
       "duration: expected at most 3600 s " + cap},
      {"cap",
       "duration_key_3601",
       {{"s.yaml", SimWith(std::string(kStart) + "duration: 3601\n")}},
       "",
       "sim s.yaml",
       2,
       "at most 3600 s"},
      {"cap",
       "duration_flag_sim_1e9",
       {},
       "",
       "sim sim.yaml --duration 1e9",
       2,
       "--duration: expected at most 3600 s " + cap},
      {"cap",
       "duration_flag_render_1e9",
       {},
       "",
       "render sim.yaml -o v.mp4 --duration 1e9",
       2,
       "--duration: expected at most 3600 s",
       {},
       {"v.mp4"}},
      {"cap",
       "duration_run_key_1e9",
       {{"l.yaml", SimWith("start: [2, 2, 0]\nduration: 1e9\nexpect: {}\n")}},
       "",
       "run l.yaml",
       2,
       "at most 3600 s"},
      {"cap",
       "duration_flag_1e_300",
       {},
       "",
       "sim sim.yaml --duration 1e-300",
       2,
       "--duration: expected at least one physics tick"},
      {"cap",
       "duration_key_1e_300",
       {{"s.yaml", SimWith(std::string(kStart) + "duration: 1e-300\n")}},
       "",
       "sim s.yaml",
       2,
       "duration: expected at least one physics tick"},
      {"cap",
       "duration_flag_render_1e_300",
       {},
       "",
       "render sim.yaml -o v.mp4 --duration 1e-300",
       2,
       "at least one physics tick"},
      {"cap", "duration_flag_nan", {}, "", "sim sim.yaml --duration nan", 2, "--duration"},
      {"cap",
       "duration_flag_zero",
       {},
       "",
       "sim sim.yaml --duration 0",
       2,
       "--duration: expected a finite number of seconds > 0"},
      {"cap",
       "walkers_list_501",
       {{"s.yaml", SimWith(kStart + Walkers(501))}},
       "",
       "sim s.yaml",
       2,
       "at most 500 walkers in a scenario"},
      {"cap",
       "walkers_spawner_10000",
       {{"s.yaml", SimWith(std::string(kStart) +
                           "pedestrians:\n  spawners:\n    - {at: [8, 6], every: 0.1, count: "
                           "10000, route: [[8, 2]]}\n")}},
       "",
       "sim s.yaml",
       2,
       "count: expected at most 500 walkers"},
      {"cap",
       "walkers_groups_over_cap",
       {{"s.yaml", SimWith(std::string(kStart) + "pedestrians:\n  groups:\n" +
                           [] {
                             std::string g;
                             for (int i = 0; i < 11; ++i)
                               g += "    - {size: 50, start: [7, 6], spread: 0.7}\n";
                             return g;
                           }())}},
       "",
       "sim s.yaml",
       2,
       "at most 500 walkers"},
      {"cap",
       "walkers_list_10001",
       {{"s.yaml", SimWith(kStart + Walkers(10001))}},
       "",
       "sim s.yaml",
       2,
       "at most 10000 entries (the list cap)"},
      {"cap",
       "boundary_10001_points",
       {{"w.yaml", "name: w\nboundary: " + PointList(10001) + "\n"},
        {"s.yaml", "world: w.yaml\nrobot: bot.yaml\n" + std::string(kStart)}},
       "",
       "sim s.yaml",
       2,
       "at most 10000 points (the list cap)"},
      {"cap",
       "route_10001_points",
       {{"s.yaml", SimWith(std::string(kStart) +
                           "pedestrians:\n  walkers:\n    - {start: [7, 6], "
                           "route: " +
                           PointList(10001) + "}\n")}},
       "",
       "sim s.yaml",
       2,
       "at most 10000 points"},
      {"cap",
       "samples_global_1e6",
       {{"l.yaml", SimWith("start: [2, 2, 0]\nduration: 1\nlocalization: {samples: {global: "
                           "1000000}}\nexpect: {}\n")}},
       "",
       "run l.yaml",
       2,
       "samples.global"},
      {"cap",
       "physics_hz_100000",
       {{"s.yaml", SimWith(std::string(kStart) + "physics_hz: 100000\n")}},
       "",
       "sim s.yaml",
       2,
       "physics_hz"},
      {"cap", "seeds_above_cap", {}, "", "run loop.yaml --seeds 1-200000", 2, "100000"},
  };
}

}  // namespace dsloc::bad_input
