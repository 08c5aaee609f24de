configure_file(common/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)
# The built-in default campaign is campaigns/default.toml, compiled in so `eglider run` works
# from any directory.
file(READ ${CMAKE_SOURCE_DIR}/campaigns/default.toml EGLIDER_DEFAULT_CAMPAIGN)
configure_file(common/default_campaign.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_campaign.h
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/campaigns/default.toml)

file(GLOB EGLIDER_HOST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_SOURCE_DIR}/fields/*.cpp
     ${CMAKE_SOURCE_DIR}/fields/*/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/propagation/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_SOURCE_DIR}/analysis/*.cpp
     ${CMAKE_SOURCE_DIR}/analysis/report/*.cpp)
list(REMOVE_ITEM EGLIDER_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)

add_library(eglider_host STATIC ${EGLIDER_HOST_SOURCES})
target_include_directories(eglider_host PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(eglider_host PUBLIC eglider_core tomlplusplus::tomlplusplus CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen hdf5::hdf5
                      hdf5::hdf5_hl)
target_link_libraries(eglider_host PUBLIC eglider_plot)
target_link_libraries(eglider_host PRIVATE Boost::headers)
target_compile_options(eglider_host PRIVATE -Wall -Wextra -Wpedantic)
if(EGLIDER_WITH_CUDA)
  target_link_libraries(eglider_host PUBLIC eglider_gpu)
  target_compile_definitions(eglider_host PUBLIC EGLIDER_HAVE_CUDA)
endif()

add_executable(eglider cli/main.cpp)
target_link_libraries(eglider PRIVATE eglider_host)
set_target_properties(eglider PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
