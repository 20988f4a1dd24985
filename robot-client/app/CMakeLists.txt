# robot-client/app: the command loop (nxtmap_robot), the robot drivers wiring, the
# conformance suite (nxtmap_conformance) and the programs nxtmap-robot and
# nxtmap-conformance.
add_library(nxtmap_robot
  command_loop.cpp
  link_sources.cpp
  move_executor.cpp
  robot_host.cpp
  sonar_reader.cpp
  sweep_executor.cpp
)
target_link_libraries(nxtmap_robot
  PUBLIC nxtmap_protocol nxtmap_transport nxtmap_robot_hardware nxtmap_common)

# The simulated robot as a driver, alone (the server's in-process simulator uses it too).
add_library(nxtmap_sim_driver sim_driver.cpp)
target_link_libraries(nxtmap_sim_driver PUBLIC nxtmap_robot nxtmap_sim)

# The robots nxtmap-robot can drive (simulated, NXT), for the program and the tests.
add_library(nxtmap_robot_drivers robot_config.cpp robot_drivers.cpp)
target_link_libraries(nxtmap_robot_drivers PUBLIC nxtmap_sim_driver nxtmap_robot nxtmap_nxt)

# The conformance suite as a library, so tests can run it in process.
add_library(nxtmap_conformance
  conformance.cpp
  conformance_bench_checks.cpp
  conformance_motion_checks.cpp
  conformance_probe.cpp
  raw_link.cpp
)
target_link_libraries(nxtmap_conformance PUBLIC nxtmap_protocol nxtmap_common)

add_executable(nxtmap-conformance conformance_main.cpp)
target_link_libraries(nxtmap-conformance PRIVATE nxtmap_conformance nxtmap_transport CLI11::CLI11)

add_executable(nxtmap-robot robot_main.cpp)
target_link_libraries(nxtmap-robot PRIVATE nxtmap_robot_drivers CLI11::CLI11)
install(TARGETS nxtmap-robot nxtmap-conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  nxtmap_add_test(NAME robot_app_test
    SOURCES command_loop_test.cpp move_executor_test.cpp sweep_executor_test.cpp
    LIBS nxtmap_robot)
  nxtmap_add_test(NAME robot_driver_test
    SOURCES sim_driver_test.cpp robot_config_test.cpp
    LIBS nxtmap_robot_drivers)
endif()
