# Seed corpora of the fuzz targets, written at configure time into the build tree from the shipped
# files (robots/, sim/worlds/, scenarios/, core/petri/) and the small inputs in tests/fuzz/seeds/.
# A multi-file input is its files joined by the separator line "#%%" (tests/fuzz/fuzz_files.h).

set(dsloc_fuzz_separator "\n#%%\n")

# Copies `files` into the seed folder `dir`.
function(dsloc_fuzz_copy_seeds dir)
  file(MAKE_DIRECTORY ${dir})
  foreach(f IN LISTS ARGN)
    file(COPY ${f} DESTINATION ${dir})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
  endforeach()
endfunction()

# The text of the scenario file `path` with its world and robot keys renamed to world.yaml and
# robot.yaml, followed by those two files: the scenario target's input (and a sweep's tail).
# Empty when the file names no world (log replays).
function(dsloc_fuzz_scenario_input path out_var)
  file(READ ${path} text)
  set(text "\n${text}")
  string(REGEX MATCH "\nworld: ([^ \n]+)" has_world "${text}")
  if(NOT has_world)
    set(${out_var} "" PARENT_SCOPE)
    return()
  endif()
  get_filename_component(dir ${path} DIRECTORY)
  get_filename_component(world ${dir}/${CMAKE_MATCH_1} ABSOLUTE)
  string(REGEX MATCH "\nrobot: ([^ \n]+)" has_robot "${text}")
  get_filename_component(robot ${dir}/${CMAKE_MATCH_1} ABSOLUTE)
  string(REGEX REPLACE "\nworld: [^ \n]+" "\nworld: world.yaml" text "${text}")
  string(REGEX REPLACE "\nrobot: [^ \n]+" "\nrobot: robot.yaml" text "${text}")
  string(SUBSTRING "${text}" 1 -1 text)
  file(READ ${world} world_text)
  file(READ ${robot} robot_text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path} ${world} ${robot})
  set(${out_var}
      "${text}${dsloc_fuzz_separator}${world_text}${dsloc_fuzz_separator}${robot_text}"
      PARENT_SCOPE)
endfunction()

# Scenario seeds: every shipped scenario with its world and robot.
function(dsloc_fuzz_scenario_seeds dir)
  file(MAKE_DIRECTORY ${dir})
  foreach(path IN LISTS ARGN)
    dsloc_fuzz_scenario_input(${path} input)
    if(input)
      get_filename_component(name ${path} NAME_WE)
      file(WRITE ${dir}/${name} "${input}")
    endif()
  endforeach()
endfunction()

# Sweep seeds: every shipped spec, its scenario list cut to scenario.yaml (its first scenario,
# with that scenario's world and robot).
function(dsloc_fuzz_sweep_seeds dir)
  file(MAKE_DIRECTORY ${dir})
  foreach(path IN LISTS ARGN)
    file(READ ${path} text)
    string(REGEX MATCH "scenarios:\n  - ([^ \n]+)" first "${text}")
    get_filename_component(spec_dir ${path} DIRECTORY)
    get_filename_component(scenario ${spec_dir}/${CMAKE_MATCH_1} ABSOLUTE)
    string(REGEX REPLACE "scenarios:\n(  - [^\n]*\n)+" "scenarios:\n  - scenario.yaml\n" text
           "${text}")
    dsloc_fuzz_scenario_input(${scenario} input)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    get_filename_component(name ${path} NAME_WE)
    file(WRITE ${dir}/${name} "${text}${dsloc_fuzz_separator}${input}")
  endforeach()
endfunction()

# A gzip copy of `file` in `dir` (the CARMEN reader inflates gzip logs).
function(dsloc_fuzz_gzip_seed dir file)
  get_filename_component(name ${file} NAME)
  file(ARCHIVE_CREATE OUTPUT ${dir}/${name}.gz PATHS ${file} FORMAT raw COMPRESSION GZip)
endfunction()
