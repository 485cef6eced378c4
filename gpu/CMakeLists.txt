# dismantle_gpu: CUDA implementations of the preprocessing backend interface declared in engine/.
enable_language(CUDA)
find_package(CUDAToolkit REQUIRED)
if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES OR CMAKE_CUDA_ARCHITECTURES STREQUAL "52")
  set(CMAKE_CUDA_ARCHITECTURES 90)
endif()
option(DISMANTLE_CUDA_RESOURCE_USAGE "Print registers/stack/spills of every kernel (ptxas -v)" OFF)
file(GLOB_RECURSE GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cu ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(GPU_SOURCES)
  add_library(dismantle_gpu STATIC ${GPU_SOURCES})
  # CMake 3.25 knows no C++20 flag for nvcc 13; the .cu files need only C++17 (the .cpp files get 20).
  set_target_properties(dismantle_gpu PROPERTIES CUDA_ARCHITECTURES 90 CUDA_SEPARABLE_COMPILATION OFF
    CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON)
  # --fmad=false: the exact predicates (engine/geometry/predicates_impl.h) and every rounded
  # value shared with the CPU reference must not be contracted into fused multiply-adds, or
  # results would differ from the CPU (SPEC §3: bit-identical backends). IEEE division and
  # square root are nvcc's defaults (no --use_fast_math).
  target_compile_options(dismantle_gpu PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --fmad=false -Werror all-warnings>
    $<$<AND:$<COMPILE_LANGUAGE:CUDA>,$<BOOL:${DISMANTLE_CUDA_RESOURCE_USAGE}>>:-Xptxas=-v>)
  target_link_libraries(dismantle_gpu PUBLIC dismantle_engine CUDA::cudart)
  target_compile_definitions(dismantle_gpu PUBLIC DISMANTLE_HAS_CUDA=1)
  dismantle_warnings(dismantle_gpu)
endif()
