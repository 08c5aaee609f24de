# eglider's SVG plotting module: no dependency on the rest of eglider, so it builds and tests
# alone. zlib deflates the PNG images that carry heat maps.
find_package(ZLIB REQUIRED)
# Global, so that tests/ can link it too: its PNG test inflates what the module deflates.
set_target_properties(ZLIB::ZLIB PROPERTIES IMPORTED_GLOBAL TRUE)

file(GLOB EGLIDER_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_plot SOURCES ${EGLIDER_PLOT_SOURCES} PRIVATE ZLIB::ZLIB)
target_include_directories(eglider_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(eglider_plot PUBLIC cxx_std_17)
