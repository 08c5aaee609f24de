# The host floor: errors and exit codes, the HDF5 layer, atomic files, output headers, choice
# tables, did-you-mean, shell quoting. Knows nothing of campaigns, fields or physics.
configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)
file(GLOB EGLIDER_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_base SOURCES ${EGLIDER_BASE_SOURCES}
                  PUBLIC hdf5::hdf5 hdf5::hdf5_hl fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(eglider_base PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(eglider_base PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(eglider_base PUBLIC cxx_std_17)
