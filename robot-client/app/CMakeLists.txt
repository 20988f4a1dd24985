# robot-client/app: the command loop (nxtmap_robot), the robot drivers wiring and the
# program nxtmap-robot.
add_library(nxtmap_robot
  command_loop.cpp
  link_sources.cpp
  move_executor.cpp
  robot_host.cpp
  serving_clock.cpp
  serving_stream.cpp
  sonar_reader.cpp
  status_report.cpp
  sweep_executor.cpp
  tacho_reporter.cpp
)
target_link_libraries(nxtmap_robot
  PUBLIC nxtmap_protocol nxtmap_transport nxtmap_robot_hardware nxtmap_common)

# The simulated robot as a driver, alone (the server's in-process simulator uses it too).
add_library(nxtmap_sim_driver sim_driver.cpp)
target_link_libraries(nxtmap_sim_driver PUBLIC nxtmap_robot nxtmap_sim)

# The robots nxtmap-robot can drive (simulated, NXT), for the program and the tests.
add_library(nxtmap_robot_drivers robot_config.cpp robot_drivers.cpp)
target_link_libraries(nxtmap_robot_drivers PUBLIC nxtmap_sim_driver nxtmap_robot nxtmap_nxt)

add_executable(nxtmap-robot robot_main.cpp)
target_link_libraries(nxtmap-robot PRIVATE nxtmap_robot_drivers CLI11::CLI11)
install(TARGETS nxtmap-robot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  nxtmap_add_test(NAME robot_app_test
    SOURCES command_loop_test.cpp command_loop_tacho_test.cpp move_executor_test.cpp
            sweep_executor_test.cpp status_report_test.cpp
            serving_stream_test.cpp serving_clock_test.cpp
    LIBS nxtmap_robot)
  nxtmap_add_test(NAME move_latency_test
    SOURCES move_executor_latency_test.cpp
    LIBS nxtmap_robot nxtmap_nxt nxtmap_virtual_nxt)
  nxtmap_add_test(NAME robot_driver_test
    SOURCES sim_driver_test.cpp robot_config_test.cpp
    LIBS nxtmap_robot_drivers)
endif()
