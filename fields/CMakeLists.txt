# Field data on the host: the grid in memory, its file formats and the synthetic sheath models.
file(GLOB EGLIDER_FIELDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/formats/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/synthetic/*.cpp)
eglider_add_layer(eglider_fields SOURCES ${EGLIDER_FIELDS_SOURCES}
                  PUBLIC eglider_core eglider_base)
