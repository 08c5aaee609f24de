# Writes the compiler's resource report (registers, stack frame, spills per kernel) of one CUDA
# source: the build runs it for the product kernels, and tests/gpu/resource_budget.cmake reads
# it, so the budget is guarded without a GPU.
#   cmake -DNVCC=... -DSOURCE=... -DREPORT=... -DARCH=90 -DINCLUDE_DIR=... -P cuda-resource-report.cmake
execute_process(
  COMMAND ${NVCC} -cubin -O3 -DNDEBUG -DEGLIDER_HAVE_CUDA -arch=sm_${ARCH} -std=c++17
          --expt-relaxed-constexpr -I${INCLUDE_DIR} -Xptxas -v ${SOURCE} -o ${REPORT}.cubin
  OUTPUT_FILE ${REPORT}.log
  ERROR_FILE ${REPORT}.log
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cuda-resource-report: nvcc failed on ${SOURCE} (see ${REPORT}.log)")
endif()
file(RENAME ${REPORT}.log ${REPORT})
file(REMOVE ${REPORT}.cubin)
