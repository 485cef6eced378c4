# Every shaders/*.glsl is embedded into the binary as a string (generated header shaders.h).
file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/dismantle_shaders/shaders.h)
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SHADER_HEADER} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding shaders")
add_custom_target(dismantle_shaders_gen DEPENDS ${SHADER_HEADER})
add_library(dismantle_shaders INTERFACE)
add_dependencies(dismantle_shaders dismantle_shaders_gen)
target_include_directories(dismantle_shaders INTERFACE ${CMAKE_CURRENT_BINARY_DIR})
