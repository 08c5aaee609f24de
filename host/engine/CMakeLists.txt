# The Monte Carlo engine: the CPU backend, the GPU backend's host side, the campaign runner,
# outcome statistics, nominal propagation and the CPU-GPU comparison.
file(GLOB EGLIDER_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_engine SOURCES ${EGLIDER_ENGINE_SOURCES}
                  PUBLIC eglider_model eglider_gpu)
