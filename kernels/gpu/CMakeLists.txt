add_library(eglider_gpu STATIC gpu_propagate.cu texture_field.cu gpu_engine.cu gpu_dispersion.cu
            potential_map.cu)
target_link_libraries(eglider_gpu PUBLIC eglider_core CUDA::cudart_static)
target_compile_options(eglider_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr
 -lineinfo>)
set_target_properties(eglider_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                      POSITION_INDEPENDENT_CODE ON)
# The zero-velocity map must match the CPU map to a few ulp: no fused multiply-adds in it.
set_source_files_properties(potential_map.cu PROPERTIES COMPILE_OPTIONS --fmad=false)
