# The host floor: errors and exit codes, the HDF5 layer and the probe that reads a user's HDF5
# file in a child process first, atomic files, output headers, choice tables, did-you-mean,
# shell quoting. Knows nothing of campaigns, fields or physics.
set(EGLIDER_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h)
set(EGLIDER_BUILD_INFO_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/build_info.h.in -DOUTPUT=${EGLIDER_BUILD_INFO}
    -DVERSION=${PROJECT_VERSION})
# Once now, so the header exists, and again at every build: the commit is the build's.
execute_process(COMMAND ${CMAKE_COMMAND} ${EGLIDER_BUILD_INFO_ARGS}
                -P ${CMAKE_SOURCE_DIR}/scripts/write-build-info.cmake)
add_custom_target(eglider_build_info
                  COMMAND ${CMAKE_COMMAND} ${EGLIDER_BUILD_INFO_ARGS}
                          -P ${CMAKE_SOURCE_DIR}/scripts/write-build-info.cmake
                  BYPRODUCTS ${EGLIDER_BUILD_INFO}
                  COMMENT "Writing the commit into build_info.h" VERBATIM)
file(GLOB EGLIDER_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_base SOURCES ${EGLIDER_BASE_SOURCES}
                  PUBLIC hdf5::hdf5 hdf5::hdf5_hl fmt::fmt nlohmann_json::nlohmann_json
                  PRIVATE ZLIB::ZLIB Threads::Threads)
target_include_directories(eglider_base PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(eglider_base PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(eglider_base PUBLIC cxx_std_17)
add_dependencies(eglider_base eglider_build_info)
