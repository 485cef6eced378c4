cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo (the default) with line tables only: backtraces, sanitizer reports and profilers
# keep file and line, and a clean build compiles in about two thirds of the time of full -g (CI's
# two cores build twice). A debugger session that needs locals: -DCMAKE_BUILD_TYPE=Debug.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C++ flags of RelWithDebInfo builds")
project(dismantle VERSION 0.1 LANGUAGES C CXX)

# Options (ARCHITECTURE.md): CUDA is additive, the CPU reference is always built.
include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  set(_cuda_default ON)
else()
  set(_cuda_default OFF)
endif()
option(DISMANTLE_WITH_CUDA "Build the CUDA preprocessing backend (gpu/)" ${_cuda_default})
option(DISMANTLE_BUILD_TESTS "Build the doctest suites under tests/" ON)
option(DISMANTLE_BENCHMARKS "Build the benchmark programs under tests/bench/" ON)
option(DISMANTLE_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(DISMANTLE_FUZZ "Build only the readers and their libFuzzer targets (tests/fuzz; needs clang)" OFF)
option(DISMANTLE_WITH_OCCT "STEP and IGES import through Open CASCADE, when it is found (engine/io/step_reader.h)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(DISMANTLE_SANITIZE)
  # Every UndefinedBehaviorSanitizer check but two: `null` (a null dereference faults, and ASan
  # reports the fault with its stack) and `alignment` (x86 loads tolerate it, and the readers copy
  # bytes with memcpy, never through a cast pointer). Those two instrument every memory access and
  # cost 60 % of the instrumented build's compile time (engine/plan/planner.cpp: 76 s → 31 s).
  # `vptr` (dynamic type of every member access through a polymorphic class) goes too: the few
  # polymorphic classes here are backends and panels owned by unique_ptr, and it costs a further
  # 15-20 % of compile time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null,vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # -O1 for the workbench, the CLI and the tests (a fifth less compile time per file); the engine
  # and the sample builder, where the tests spend their time, keep the build type's -O2
  # (engine/CMakeLists.txt, samples/CMakeLists.txt: DISMANTLE_RUNTIME_OPT).
  add_compile_options(-O1)
  set(DISMANTLE_RUNTIME_OPT -O2)
  # Line tables only (-g1 after the build type's -g): reports still name file and line, and the
  # instrumented build compiles in about half the time, which CI's 2 cores need.
  add_compile_options(-g1)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false -Wrestrict/-Wstringop-overflow in libstdc++'s std::string under ASan at
  # -O2 (GCC bug 105329 and relatives); they stay warnings there, never errors.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-error=restrict> $<$<COMPILE_LANGUAGE:CXX>:-Wno-error=stringop-overflow>)
endif()

# Warnings are errors for our own targets only (third-party headers are SYSTEM includes).
function(dismantle_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers>)
endfunction()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Coin REQUIRED CONFIG)
find_package(tinyobjloader REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(glfw3 3.3 REQUIRED CONFIG)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Open CASCADE (Debian 12: libocct-*-dev 7.6.3, installed by setup.sh) is optional: without it STEP
# and IGES files are refused with "not built in". Its config accepts only an exact version request
# (so none is given) and insists on every component whose targets the data-exchange libraries
# reference, though only the TK* libraries below are linked.
set(DISMANTLE_HAVE_OCCT OFF)
if(DISMANTLE_WITH_OCCT)
  # Its config also appends its own build's definitions (HAVE_TBB, OCC_CONVERT_SIGNALS, ...) to
  # this directory, i.e. to every target: undone here; step_reader.cpp gets the one it needs.
  get_property(_dismantle_defs DIRECTORY PROPERTY COMPILE_DEFINITIONS)
  find_package(OpenCASCADE CONFIG QUIET COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
               Visualization ApplicationFramework DataExchange)
  set_property(DIRECTORY PROPERTY COMPILE_DEFINITIONS "${_dismantle_defs}")
  if(OpenCASCADE_FOUND)
    set(DISMANTLE_HAVE_OCCT ON)
    set(DISMANTLE_OCCT_LIBRARIES TKXDESTEP TKXDEIGES TKSTEP TKSTEPBase TKIGES TKXSBase TKXCAF TKCAF TKLCAF TKCDF
        TKMesh TKTopAlgo TKBRep TKG3d TKMath TKernel)
    message(STATUS "Open CASCADE ${OpenCASCADE_VERSION}: STEP and IGES import built in")
  else()
    message(STATUS "Open CASCADE not found: STEP and IGES import not built in (setup.sh installs libocct-*-dev)")
  endif()
endif()

if(DISMANTLE_FUZZ)
  add_subdirectory(tests/fuzz)  # the readers and their fuzz targets, nothing else (tests/fuzz/README.md)
  return()
endif()

add_subdirectory(third_party)
add_subdirectory(engine)
if(DISMANTLE_WITH_CUDA)
  add_subdirectory(gpu)
endif()
add_subdirectory(shaders)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(samples)

if(DISMANTLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
