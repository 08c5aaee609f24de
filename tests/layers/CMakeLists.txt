# The layering of docs/architecture.md: the source tree includes only downward, and the check
# does refuse an upward include (a fixture tree whose physics core includes the command line).
add_test(NAME layers:source_tree
         COMMAND ${CMAKE_COMMAND} -DEGLIDER_SOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_SOURCE_DIR}/scripts/check-layers.cmake)
set_tests_properties(layers:source_tree PROPERTIES
                     PASS_REGULAR_EXPRESSION "files include only downward")
add_test(NAME layers:upward_include_refused
         COMMAND ${CMAKE_COMMAND} -DEGLIDER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/upward_tree
                 -P ${CMAKE_SOURCE_DIR}/scripts/check-layers.cmake)
set_tests_properties(layers:upward_include_refused PROPERTIES
                     PASS_REGULAR_EXPRESSION "upward.h: #include \"host/cli/cli.h\" points up"
                     FAIL_REGULAR_EXPRESSION "include only downward")
