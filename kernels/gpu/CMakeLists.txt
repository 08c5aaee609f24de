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
