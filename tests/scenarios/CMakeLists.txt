dsloc_add_test(dsloc_scenarios_tests SANITIZE
  SOURCES
    behaviour_controller_test.cc
    checked_run_test.cc
    determinism_check_test.cc
    expectations_test.cc
    fault_event_test.cc
    junit_report_test.cc
    kidnap_event_test.cc
    localization_block_test.cc
    motion_script_test.cc
    published_error_test.cc
    run_metrics_test.cc
    seed_list_test.cc
    seed_runs_test.cc
    sensor_faults_test.cc
    sim_run_test.cc
    sim_scenario_test.cc
  LIBS dsloc_scenarios pugixml::pugixml)

# Every scenario under scenarios/ is a test on its default seed: closed-loop scenarios through
# `dsloc run` (exit 0 only when every expectation holds), simulation-only examples through
# `dsloc sim`.
file(GLOB dsloc_paper_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/paper/*.yaml)
foreach(scenario IN LISTS dsloc_paper_scenarios)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.paper.${name} COMMAND dsloc run ${scenario}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.paper.${name} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()
# A claim the bench does not reproduce, pinned as a known failure: on a moving robot status
# switching does not beat always-update (scenarios/README.md has the rates). The test passes while
# the run completes and that check fails; the day the claim holds on the default seed it turns
# red: then move the scenario to scenarios/paper/.
add_test(NAME scenario.claims.fig8_crowd_tracking
         COMMAND dsloc run scenarios/claims/fig8_crowd_tracking.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scenario.claims.fig8_crowd_tracking PROPERTIES LABELS scenario TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "FAIL max error below the always-update run")
file(GLOB dsloc_example_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/examples/*.yaml)
foreach(scenario IN LISTS dsloc_example_scenarios)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.examples.${name} COMMAND dsloc sim ${scenario}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.examples.${name} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()

# The seed rates of the paper suite, each scenario on seeds 1-100 with its bar (`dsloc run
# --seeds`: every expectation, the published pose error included, must hold on at least `bar`
# seeds). Minutes each, so labelled `long`: the test presets leave them out; `ctest --preset long`.
foreach(entry IN ITEMS fig6_global_to_local:98 kidnapped:98 fig8_crowd:98 polygonal_office:98
                       psr2_delivery:98)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 name)
  list(GET entry 1 bar)
  add_test(NAME scenario.seeds.${name}
           COMMAND dsloc run scenarios/paper/${name}.yaml --seeds 1-100 --jobs 2 --min-pass ${bar}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.seeds.${name} PROPERTIES LABELS long TIMEOUT 3600)
endforeach()

# Fault injection (scenarios/faults/): each scenario on its default seed, and on seeds 1-100 with
# the bar of 98 (labelled `long`).
file(GLOB dsloc_fault_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/faults/*.yaml)
foreach(scenario IN LISTS dsloc_fault_scenarios)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.faults.${name} COMMAND dsloc run ${scenario}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.faults.${name} PROPERTIES LABELS scenario TIMEOUT 600)
  add_test(NAME scenario.fault_seeds.${name}
           COMMAND dsloc run ${scenario} --seeds 1-100 --jobs 2 --min-pass 98
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.fault_seeds.${name} PROPERTIES LABELS long TIMEOUT 3600)
endforeach()

# Seeds that failed before two of the localizer's rules (core/LOCALIZER.md): with Augmented MCL's
# random samples drawn while tracking, beam dropout's seed 22 left P16 for a global search on a
# correct estimate; without the read-through rule, kidnapped's seed 102 published its recovery
# 0.51 m off while a third of the beams read through walls. And two of making way
# (scenarios/README.md): without the step aside, psr2_delivery's seed 87 stood before the people
# in the corridor from 22 s to the end; stepping out of the planner's free space, its seed 88
# scraped a wall, turned unseen by the odometry and was lost. And one of the blind scans' rules
# (core/LOCALIZER.md): without them laser_blackout's seed 94 counted the scans after the blackout
# as dynamic at its drifted pose, skipped their updates and was lost.
foreach(entry IN ITEMS faults/beam_dropout:22 paper/kidnapped:102 paper/psr2_delivery:87
                       paper/psr2_delivery:88 faults/laser_blackout:94)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 file)
  list(GET entry 1 seed)
  string(REPLACE "/" "." name ${file})
  add_test(NAME scenario.regression.${name}.seed${seed}
           COMMAND dsloc run scenarios/${file}.yaml --seed ${seed}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.regression.${name}.seed${seed} PROPERTIES LABELS scenario
                       TIMEOUT 600)
endforeach()

# The sweep library (scenarios/sweep/).
dsloc_add_test(dsloc_sweep_tests SANITIZE SOURCES sweep_refine_test.cc sweep_spec_test.cc LIBS dsloc_sweep)

add_subdirectory(render)
add_subdirectory(artifacts)

# Multi-seed rates of the paper scenarios on 10-20 seeds each (a few minutes in all): labelled
# `rates`, part of the default test run.
dsloc_add_test(dsloc_paper_rates_tests SOURCES paper_rates_test.cc LIBS dsloc_scenarios
               LABELS rates)

# MCAP export of runs (scenarios/mcap/).
dsloc_add_test(dsloc_scenario_mcap_tests SOURCES mcap/run_mcap_test.cc LIBS dsloc_scenario_mcap)
