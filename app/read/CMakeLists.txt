# dismantle-read (engine/io/child_reader.h): beside dismantle in the build tree, and wherever the
# two are installed together. The engine's child_reader.cpp also knows this path, for programs
# built here that live elsewhere (the test executables).
add_executable(dismantle-read main.cpp)
target_link_libraries(dismantle-read PRIVATE dismantle_engine)
dismantle_warnings(dismantle-read)
set_target_properties(dismantle-read PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
