#pragma once
// Functions shared by the CPU reference and the CUDA backend are written once and marked
// DISMANTLE_HD (ARCHITECTURE.md practice 1): __host__ __device__ under nvcc, nothing otherwise.
#if defined(__CUDACC__)
#define DISMANTLE_HD __host__ __device__
#else
#define DISMANTLE_HD
#endif
