# The CUDA kernels and their host interface. Without CUDA the layer holds only the probe that
# says there is no GPU, so the layers above link it the same way in every build.
if(NOT EGLIDER_WITH_CUDA)
  eglider_add_layer(eglider_gpu SOURCES gpu_probe_none.cpp PUBLIC eglider_core)
  return()
endif()

eglider_add_layer(eglider_gpu
                  SOURCES gpu_probe.cu gpu_propagate.cu texture_field.cu gpu_engine.cu
                          gpu_dispersion.cu potential_map.cu
                  PUBLIC eglider_core CUDA::cudart_static)
target_compile_definitions(eglider_gpu PUBLIC EGLIDER_HAVE_CUDA)
target_compile_options(eglider_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr
 -lineinfo>)
set_target_properties(eglider_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                      POSITION_INDEPENDENT_CODE ON)
# The zero-velocity map must match the CPU map to a few ulp: no fused multiply-adds in it.
set_source_files_properties(potential_map.cu PROPERTIES COMPILE_OPTIONS --fmad=false)

# The compiler's resource report of the Monte Carlo kernels, guarded by the ctest
# gpu:resource_budget (tests/gpu/resource_budget.cmake) on machines without a GPU too.
list(GET CMAKE_CUDA_ARCHITECTURES 0 eglider_report_arch)
string(REGEX REPLACE "[^0-9].*$" "" eglider_report_arch "${eglider_report_arch}")
set(EGLIDER_GPU_RESOURCE_REPORT ${CMAKE_CURRENT_BINARY_DIR}/gpu_engine.resource-usage.txt
    CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${EGLIDER_GPU_RESOURCE_REPORT}
  COMMAND ${CMAKE_COMMAND} -DNVCC=${CMAKE_CUDA_COMPILER} -DARCH=${eglider_report_arch}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/gpu_engine.cu -DINCLUDE_DIR=${CMAKE_SOURCE_DIR}
          -DREPORT=${EGLIDER_GPU_RESOURCE_REPORT}
          -P ${CMAKE_SOURCE_DIR}/scripts/cuda-resource-report.cmake
  DEPENDS gpu_engine.cu ${CMAKE_SOURCE_DIR}/scripts/cuda-resource-report.cmake
  IMPLICIT_DEPENDS CXX ${CMAKE_CURRENT_SOURCE_DIR}/gpu_engine.cu
  COMMENT "Resource report of the Monte Carlo kernels (registers, stack, spills)"
  VERBATIM)
add_custom_target(eglider_gpu_resource_report ALL DEPENDS ${EGLIDER_GPU_RESOURCE_REPORT})
