# The device core (physics, integrators, dispersions, one sample, HD field samplers): header-only
# __host__ __device__ code shared by the CPU backend and the CUDA kernels.
add_library(eglider_core INTERFACE)
target_include_directories(eglider_core INTERFACE ${CMAKE_SOURCE_DIR})
target_compile_features(eglider_core INTERFACE cxx_std_17)

add_subdirectory(gpu)
