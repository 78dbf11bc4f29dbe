# Petri net engine and the localization net (core/petri). The net ships as data
# (localization_net.yaml) and is embedded into dsloc_petri so no file system access is needed.
set(_net_yaml ${CMAKE_CURRENT_SOURCE_DIR}/localization_net.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_net_yaml})
file(READ ${_net_yaml} DSLOC_LOCALIZATION_NET_YAML)
string(FIND "${DSLOC_LOCALIZATION_NET_YAML}" ")dsloc_net\"" _delim_at)
if(NOT _delim_at EQUAL -1)
  message(FATAL_ERROR "localization_net.yaml contains the raw-string delimiter )dsloc_net\"")
endif()
configure_file(localization_net_text.cc.in ${CMAKE_CURRENT_BINARY_DIR}/localization_net_text.cc
               @ONLY)

dsloc_library(dsloc_petri
  SOURCES
    firing.cc
    marking.cc
    net_state.cc
    petri_net.cc
    ${CMAKE_CURRENT_BINARY_DIR}/localization_net_text.cc)
