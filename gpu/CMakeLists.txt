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
  # The .cu files include engine headers, which are C++20 (defaulted comparisons) like the rest
  # of the project; CMake 3.25 does not know nvcc 13's C++20 flag, so it is told.
  if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  endif()
  set_target_properties(dismantle_gpu PROPERTIES CUDA_ARCHITECTURES 90 CUDA_SEPARABLE_COMPILATION OFF
    CUDA_STANDARD 20 CUDA_STANDARD_REQUIRED ON)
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
