#pragma once
// One spelling for functions that both g++ (CPU backend) and nvcc (CUDA kernels) compile.
#if defined(__CUDACC__)
#define EGLIDER_HD __host__ __device__ __forceinline__
#else
#define EGLIDER_HD inline
#endif
