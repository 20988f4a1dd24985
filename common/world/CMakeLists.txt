# common/world: the world model below the simulator, the scorer and the GUI: shapes and
# materials (world.h), ray casting and the robot's disc against surfaces (geometry.h), the
# world file format (world_file.h) and the built-in arenas (arenas.h), whose YAML files
# are embedded into the library at build time. See common/world/README.md.
set(NXTMAP_WORLD_ARENAS default two-boxes cluttered smooth-walls)
set(arena_files "")
foreach(arena IN LISTS NXTMAP_WORLD_ARENAS)
  list(APPEND arena_files ${CMAKE_CURRENT_SOURCE_DIR}/arenas/${arena}.yaml)
endforeach()
string(REPLACE ";" "," arena_names "${NXTMAP_WORLD_ARENAS}")
set(arenas_cpp ${CMAKE_CURRENT_BINARY_DIR}/arenas_embedded.cpp)
add_custom_command(
  OUTPUT ${arenas_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${arenas_cpp} -DARENAS=${arena_names}
          -DARENA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/arenas
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_arenas.cmake
  DEPENDS ${arena_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_arenas.cmake
  COMMENT "Embedding the built-in arenas"
  VERBATIM)

add_library(nxtmap_world
  arenas.cpp
  geometry.cpp
  world.cpp
  world_file.cpp
  ${arenas_cpp}
)
target_link_libraries(nxtmap_world PUBLIC nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME world_test
    SOURCES world_file_test.cpp arenas_test.cpp geometry_test.cpp
    LIBS nxtmap_world)
  target_compile_definitions(world_test PRIVATE
    NXTMAP_WORLD_ARENA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/arenas")
endif()
