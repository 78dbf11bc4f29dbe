# dsloc_library(NAME SOURCES ... [PUBLIC ...] [PRIVATE ...]): one static library of one folder,
# its headers found as "core/<folder>/x.h" from the source tree (or the installed include/),
# warnings from dsloc_warnings, and the alias dsloc::<short name> used by every consumer.
function(dsloc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include/dsloc>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC}
                        PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:dsloc_warnings>)
  string(REGEX REPLACE "^dsloc_" "" short ${name})
  add_library(dsloc::${short} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
endfunction()
