add_library(eglider_gpu STATIC gpu_propagate.cu texture_field.cu gpu_engine.cu gpu_dispersion.cu)
target_link_libraries(eglider_gpu PUBLIC eglider_core CUDA::cudart_static)
target_compile_options(eglider_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr
 -lineinfo>)
set_target_properties(eglider_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                      POSITION_INDEPENDENT_CODE ON)
