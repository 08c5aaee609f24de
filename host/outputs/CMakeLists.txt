# One module per output file format: its format id and version, its writer and its reader.
file(GLOB EGLIDER_OUTPUTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_outputs SOURCES ${EGLIDER_OUTPUTS_SOURCES} PUBLIC eglider_analysis)
