# eglider_bench: the benchmark suite of issue 7 (docs/performance.md). Benchmarks, not tests: no
# ctest entries. Run everything with bench/run-all.sh BUILD_DIR OUT_DIR on a CUDA machine.
set(EGLIDER_BENCH_SOURCES bench_main.cpp gpu_workloads.cu cpu_workloads.cpp bench_fields.cpp)

# The Boost.Odeint + Thrust peer (bench/peers/) is built when Boost's headers are present
# (libboost-dev); otherwise eglider_bench reports it as skipped.
find_path(EGLIDER_BOOST_ODEINT_INCLUDE_DIR boost/numeric/odeint.hpp)
if(EGLIDER_BOOST_ODEINT_INCLUDE_DIR)
  list(APPEND EGLIDER_BENCH_SOURCES peers/odeint_thrust.cu)
else()
  list(APPEND EGLIDER_BENCH_SOURCES peers/odeint_missing.cpp)
  message(STATUS "eglider bench: Boost.Odeint not found, the odeint+Thrust peer is skipped")
endif()

add_executable(eglider_bench ${EGLIDER_BENCH_SOURCES})
target_link_libraries(eglider_bench PRIVATE eglider_outputs)
target_include_directories(eglider_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(EGLIDER_BOOST_ODEINT_INCLUDE_DIR)
  target_include_directories(eglider_bench SYSTEM PRIVATE ${EGLIDER_BOOST_ODEINT_INCLUDE_DIR})
  target_compile_definitions(eglider_bench PRIVATE EGLIDER_BENCH_HAVE_ODEINT=1)
endif()
# The build type is printed in every JSON line, with the commit of build_info.h.
target_compile_definitions(eglider_bench PRIVATE EGLIDER_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# Same CUDA options as the product library (kernels/gpu/CMakeLists.txt); Boost.Fusion's
# defaulted __host__ __device__ members warn under nvcc 13 (#20012), harmlessly.
target_compile_options(eglider_bench PRIVATE
                       $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo
                       -diag-suppress=20012>)
set_target_properties(eglider_bench PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
