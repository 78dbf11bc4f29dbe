# The layering rules (README.md, Architecture) checked over the source tree's includes.
add_test(NAME layering_include_rules
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_include_rules PROPERTIES TIMEOUT 60 LABELS layering)
