# core/: the localization library, one static library per folder (no Box2D, GL, file formats or
# clock outside io/). Links, innermost first:
#   common <- map <- features <- raycast <- sensor_model <- filter
#   features <- status;  filter, status, petri <- localizer;  sensor_model <- mapping
#   map <- matching <- localizer;  map <- planning;  common <- pose_graph <- mapping;  features, petri <- io;  petri stands alone
add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(features)
add_subdirectory(raycast)
add_subdirectory(sensor_model)
add_subdirectory(filter)
add_subdirectory(status)
add_subdirectory(petri)
add_subdirectory(matching)
add_subdirectory(localizer)
add_subdirectory(pose_graph)
add_subdirectory(mapping)
add_subdirectory(planning)
add_subdirectory(io)

# dsloc_core: every algorithm library of core/ (not io), for consumers that want all of them.
add_library(dsloc_core INTERFACE)
target_link_libraries(dsloc_core INTERFACE dsloc_common dsloc_map dsloc_features dsloc_raycast
                      dsloc_sensor_model dsloc_filter dsloc_status dsloc_petri dsloc_matching dsloc_localizer
                      dsloc_pose_graph dsloc_mapping dsloc_planning)
add_library(dsloc::core ALIAS dsloc_core)
set_target_properties(dsloc_core PROPERTIES EXPORT_NAME core)
