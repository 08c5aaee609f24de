# eglider's SVG plotting module: no dependency on the rest of eglider, so it builds and tests
# alone. libpng writes the PNG images that carry heat maps.
find_package(PNG REQUIRED)

file(GLOB EGLIDER_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_plot SOURCES ${EGLIDER_PLOT_SOURCES} PRIVATE PNG::PNG)
target_include_directories(eglider_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(eglider_plot PUBLIC cxx_std_17)
