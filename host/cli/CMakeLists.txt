# The eglider command: each subcommand parses its options, calls one library function, prints.
file(GLOB EGLIDER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM EGLIDER_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
eglider_add_layer(eglider_cli SOURCES ${EGLIDER_CLI_SOURCES} PUBLIC eglider_report eglider_campaign CLI11::CLI11)

add_executable(eglider main.cpp)
target_link_libraries(eglider PRIVATE eglider_cli)
set_target_properties(eglider PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
