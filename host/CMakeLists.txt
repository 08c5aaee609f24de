configure_file(common/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)

file(GLOB EGLIDER_HOST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_SOURCE_DIR}/fields/*.cpp
     ${CMAKE_SOURCE_DIR}/fields/*/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/propagation/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM EGLIDER_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)

add_library(eglider_host STATIC ${EGLIDER_HOST_SOURCES})
target_include_directories(eglider_host PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(eglider_host PUBLIC eglider_core tomlplusplus::tomlplusplus CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen hdf5::hdf5
                      hdf5::hdf5_hl)
target_compile_options(eglider_host PRIVATE -Wall -Wextra -Wpedantic)

add_executable(eglider cli/main.cpp)
target_link_libraries(eglider PRIVATE eglider_host)
set_target_properties(eglider PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
