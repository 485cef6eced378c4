# One doctest executable per test folder (tests/engine/<area>/, tests/cli/, tests/ui/ ...),
# so a broken area does not stop the others from building. Files end in _test.cpp.
find_package(doctest REQUIRED CONFIG)
include(doctest)

add_library(dismantle_test_main OBJECT doctest_main.cpp)
target_link_libraries(dismantle_test_main PUBLIC doctest::doctest)

set(DISMANTLE_TEST_ENV
  "DISMANTLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "DISMANTLE_BINARY=$<TARGET_FILE:dismantle>")

function(dismantle_test_folder dir name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp ${dir}/*_oracle.cpp ${dir}/*_util.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs} $<TARGET_OBJECTS:dismantle_test_main>)
  target_link_libraries(${name} PRIVATE dismantle_engine doctest::doctest)
  if(TARGET dismantle_samples)
    target_link_libraries(${name} PRIVATE dismantle_samples)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DISMANTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DISMANTLE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    DISMANTLE_BINARY="$<TARGET_FILE:dismantle>")
  add_dependencies(${name} dismantle)
  dismantle_warnings(${name})
  set(DISMANTLE_LAST_TEST_TARGET ${name} PARENT_SCOPE)
  doctest_discover_tests(${name} PROPERTIES ENVIRONMENT "${DISMANTLE_TEST_ENV}")
endfunction()

file(GLOB engine_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/engine/*)
foreach(area ${engine_areas})
  if(IS_DIRECTORY ${area})
    get_filename_component(n ${area} NAME)
    dismantle_test_folder(${area} test_engine_${n})
  endif()
endforeach()
foreach(n cli ui gpu samples)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${n})
    dismantle_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/${n} test_${n})
    if(n STREQUAL "ui" AND TARGET test_ui)
      target_link_libraries(test_ui PRIVATE dismantle_ui)
    endif()
    if(n STREQUAL "cli" AND TARGET test_cli AND TARGET dismantle_gpu)
      # The executable under test has the cuda backend: its refusal reads differently.
      target_compile_definitions(test_cli PRIVATE DISMANTLE_EXE_HAS_CUDA=1)
    endif()
    if(n STREQUAL "gpu" AND TARGET test_gpu AND TARGET dismantle_gpu)
      target_link_libraries(test_gpu PRIVATE dismantle_gpu)
    endif()
  endif()
endforeach()

# The cancel storm with LeakSanitizer on (issue 15: no leak when preprocessing is cancelled at any
# moment). CI's sanitizer pass runs with detect_leaks=0 for the libraries' own leaks (Coin, Mesa);
# preprocessing an OBJ touches none of them.
if(DISMANTLE_SANITIZE AND TARGET test_engine_pipeline)
  add_test(NAME cancel_storm_no_leaks COMMAND test_engine_pipeline "-tc=*cancelled at random moments*")
  set_tests_properties(cancel_storm_no_leaks PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
endif()

# The STEP/IGES tests write an IGES file through OCCT (tests/engine/io/step_reader_test.cpp).
if(TARGET test_engine_io AND DISMANTLE_HAVE_OCCT)
  target_include_directories(test_engine_io SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(test_engine_io PRIVATE TKPrim ${DISMANTLE_OCCT_LIBRARIES})
  target_compile_definitions(test_engine_io PRIVATE DISMANTLE_WITH_OCCT=1 OCC_CONVERT_SIGNALS)  # as OCCT was built
endif()

# ctest splits a test's name at ';' (a CMake list separator), so a doctest case named with one
# runs no case at all and passes: this test fails while any *_test.cpp names a case so.
add_test(NAME test_case_names_have_no_semicolon
  COMMAND sh -c "! grep -rn --include=*_test.cpp 'TEST_CASE(\"[^\"]*;' ${CMAKE_CURRENT_SOURCE_DIR}")

# The engine's layering (ARCHITECTURE.md): no include from ui/, gpu/, app/, GL, ImGui, GLFW or CUDA
# under engine/; the self-test proves the check catches each kind.
add_test(NAME engine_includes_no_ui_gpu_app
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/layering/engine_includes.sh ${PROJECT_SOURCE_DIR}/engine)
add_test(NAME engine_includes_check_catches_each_kind
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/layering/engine_includes.sh --self-test)

# Real X key events under Xvfb (xdotool): an executable of its own, run whole by one ctest test,
# whose main exits 77 when xdotool is missing, which ctest reports as skipped.
if(TARGET test_ui)
  add_executable(test_ui_keys ${CMAKE_CURRENT_SOURCE_DIR}/ui_keys/real_keys_main.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ui_keys/real_keys_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_util.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ui/ui_test_util.cpp)
  target_link_libraries(test_ui_keys PRIVATE dismantle_ui doctest::doctest)
  target_include_directories(test_ui_keys PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/ui)
  target_compile_definitions(test_ui_keys PRIVATE
    DISMANTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DISMANTLE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    DISMANTLE_BINARY="$<TARGET_FILE:dismantle>")
  add_dependencies(test_ui_keys dismantle)
  dismantle_warnings(test_ui_keys)
  add_test(NAME ui_real_key_presses COMMAND test_ui_keys)
  set_tests_properties(ui_real_key_presses PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${DISMANTLE_TEST_ENV}")
endif()

# Benchmarks print tables (tests/bench/RESULTS.md); they are built, never run as timed tests.
# DISMANTLE_BENCHMARKS=OFF (the sanitizer pass of .ci/run) skips building them.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
if(NOT DISMANTLE_BENCHMARKS)
  set(bench_srcs "")
endif()
foreach(src ${bench_srcs})
  get_filename_component(n ${src} NAME_WE)
  if(n MATCHES "^gpu_" AND NOT TARGET dismantle_gpu)
    continue()  # CUDA benchmarks need the gpu backend (DISMANTLE_WITH_CUDA)
  endif()
  add_executable(${n} ${src})
  target_link_libraries(${n} PRIVATE dismantle_engine)
  if(TARGET dismantle_samples)
    target_link_libraries(${n} PRIVATE dismantle_samples)
  endif()
  if(TARGET dismantle_gpu)
    target_link_libraries(${n} PRIVATE dismantle_gpu)
  endif()
  target_include_directories(${n} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${n} PRIVATE DISMANTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dismantle_warnings(${n})
endforeach()

# The OBJ reader's test uses tinyobjloader (its double-precision build) as its oracle.
if(TARGET test_engine_io)
  target_link_libraries(test_engine_io PRIVATE tinyobjloader::tinyobjloader_double)
endif()
