# Coverage-guided fuzz targets for every reader (issue 15), built on their own:
#   CXX=clang++ CC=clang cmake -S . -B build-fuzz -DDISMANTLE_FUZZ=ON && cmake --build build-fuzz
# (tests/fuzz/README.md). Only what the readers need is compiled (CI builds and runs this in about
# a minute): the loaders, the assembly builder, mesh basics, the static-information store, the
# workspace decoder with the partition tree it checks against, and the workbench's settings.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DISMANTLE_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()

# Instrumented for coverage (fuzzer-no-link) and checked (ASan + UBSan) everywhere, the libraries
# of the readers included; only the targets link libFuzzer's main.
set(DISMANTLE_FUZZ_OPT "-O1" CACHE STRING "Optimisation of the fuzz build (CI: -O0, a third less compile time)")
add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer ${DISMANTLE_FUZZ_OPT} -g1)
add_link_options(-fsanitize=address,undefined)

set(src ${PROJECT_SOURCE_DIR}/engine)
file(GLOB reader_sources CONFIGURE_DEPENDS ${src}/io/*.cpp ${src}/assembly/*.cpp)
list(FILTER reader_sources EXCLUDE REGEX "_writer\\.cpp$|/save\\.cpp$")  # readers only
list(APPEND reader_sources ${src}/store/atomic_file.cpp ${src}/store/content_hash.cpp ${src}/store/static_info_codec.cpp
     ${src}/store/static_info_file.cpp)
add_library(dismantle_readers STATIC ${reader_sources} ${src}/core/task.cpp ${src}/preprocess/params.cpp ${src}/preprocess/memory_limit.cpp ${src}/geometry/mesh.cpp
            ${src}/geometry/mesh_topology.cpp)
target_include_directories(dismantle_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dismantle_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb
                      PRIVATE Coin::Coin TinyGLTF::TinyGLTF)
dismantle_warnings(dismantle_readers)
if(DISMANTLE_HAVE_OCCT)
  target_include_directories(dismantle_readers SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(dismantle_readers PRIVATE ${DISMANTLE_OCCT_LIBRARIES})
  set_source_files_properties(${src}/io/step_reader.cpp PROPERTIES COMPILE_DEFINITIONS "DISMANTLE_WITH_OCCT=1;OCC_CONVERT_SIGNALS")
else()
  set_source_files_properties(${src}/io/step_reader.cpp PROPERTIES COMPILE_DEFINITIONS DISMANTLE_WITH_OCCT=0)
endif()

function(dismantle_fuzz_target name)
  add_executable(fuzz_${name} ${ARGN} fuzz_input.cpp)
  target_link_libraries(fuzz_${name} PRIVATE dismantle_readers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  dismantle_warnings(fuzz_${name})
endfunction()

# The model readers: one source, compiled per file extension.
foreach(reader obj:.obj inventor:.iv gltf:.gltf step:.stp)
  string(REPLACE ":" ";" pair ${reader})
  list(GET pair 0 name)
  list(GET pair 1 extension)
  dismantle_fuzz_target(${name} fuzz_model.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE FUZZ_MODEL_EXTENSION="${extension}")
endforeach()
dismantle_fuzz_target(static_info fuzz_static_info.cpp)
dismantle_fuzz_target(reader_result fuzz_reader_result.cpp)
# The settings reader lives in the workbench but needs no GL: its file and the layout it parses.
dismantle_fuzz_target(settings fuzz_settings.cpp ${PROJECT_SOURCE_DIR}/ui/workbench/settings.cpp
                      ${PROJECT_SOURCE_DIR}/ui/layout/dock_layout.cpp)
target_link_libraries(fuzz_settings PRIVATE PkgConfig::IMGUI)
