# The study's deterministic analyses over the physics core: stability, equilibria, zero-velocity
# maps, hover curves and sweeps, basin classification.
file(GLOB EGLIDER_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_analysis SOURCES ${EGLIDER_ANALYSIS_SOURCES} PUBLIC eglider_engine)
