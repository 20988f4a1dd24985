# robot-client/sim: the simulated robot (world file, geometry, body, drive, sonar, truth
# log) and the built-in arenas, embedded at build time from arenas/*.yaml.
set(NXTMAP_SIM_ARENAS default two-boxes cluttered smooth-walls)
set(arena_files "")
foreach(arena IN LISTS NXTMAP_SIM_ARENAS)
  list(APPEND arena_files ${CMAKE_CURRENT_SOURCE_DIR}/arenas/${arena}.yaml)
endforeach()
string(REPLACE ";" "," arena_names "${NXTMAP_SIM_ARENAS}")
set(arenas_cpp ${CMAKE_CURRENT_BINARY_DIR}/arenas_embedded.cpp)
add_custom_command(
  OUTPUT ${arenas_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${arenas_cpp} -DARENAS=${arena_names}
          -DARENA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/arenas
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_arenas.cmake
  DEPENDS ${arena_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_arenas.cmake
  COMMENT "Embedding the built-in arenas"
  VERBATIM)

add_library(nxtmap_sim
  arenas.cpp
  geometry.cpp
  motion_noise.cpp
  sim_drive.cpp
  sim_options_yaml.cpp
  sim_robot.cpp
  sim_sonar.cpp
  truth_log.cpp
  world_file.cpp
  ${arenas_cpp}
)
target_link_libraries(nxtmap_sim PUBLIC nxtmap_common nxtmap_robot_hardware)

if(BUILD_TESTING)
  nxtmap_add_test(NAME sim_test
    SOURCES world_file_test.cpp arenas_test.cpp geometry_test.cpp motion_noise_test.cpp
            sim_robot_test.cpp sim_drive_test.cpp sim_sonar_test.cpp truth_log_test.cpp
            sim_options_yaml_test.cpp
    LIBS nxtmap_sim)
  target_compile_definitions(sim_test PRIVATE
    NXTMAP_SIM_ARENA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/arenas")
  # The sonar filter lives in robot-client/hardware; its test is registered here so that
  # robot-client/CMakeLists.txt stays the lead's.
  nxtmap_add_test(NAME sonar_filter_test
    SOURCES ${PROJECT_SOURCE_DIR}/robot-client/hardware/sonar_filter_test.cpp
    LIBS nxtmap_robot_hardware)
endif()
