# dismantle_engine: pure C++20 + Eigen; Coin3D / tinyobjloader / tinygltf / Open CASCADE only inside engine/io.
# Sources are globbed per folder so that new files in a folder need no edit here.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dismantle_engine STATIC ${ENGINE_SOURCES})
target_include_directories(dismantle_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dismantle_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE Coin::Coin tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
dismantle_warnings(dismantle_engine)
if(DISMANTLE_HAVE_OCCT)
  # SYSTEM: OCCT's own warnings do not fail -Werror (its imported targets carry no include path).
  target_include_directories(dismantle_engine SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(dismantle_engine PRIVATE ${DISMANTLE_OCCT_LIBRARIES})
  # OCC_CONVERT_SIGNALS: as Debian built OCCT (its config's compile definitions), so that
  # OCC_CATCH_SIGNALS turns a fault inside OCCT into an exception (step_reader.cpp).
  set_source_files_properties(io/step_reader.cpp PROPERTIES COMPILE_DEFINITIONS "DISMANTLE_WITH_OCCT=1;OCC_CONVERT_SIGNALS")
else()
  set_source_files_properties(io/step_reader.cpp PROPERTIES COMPILE_DEFINITIONS DISMANTLE_WITH_OCCT=0)
endif()
# Where app/read/ builds dismantle-read, for programs of this build that do not sit beside it.
set_property(SOURCE io/child_reader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DISMANTLE_READER_BUILT_AT="${PROJECT_BINARY_DIR}/dismantle-read")
if(DISMANTLE_RUNTIME_OPT)  # the sanitizer build's -O1 elsewhere (top-level CMakeLists.txt)
  target_compile_options(dismantle_engine PRIVATE ${DISMANTLE_RUNTIME_OPT})
endif()
