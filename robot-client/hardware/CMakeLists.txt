# robot-client/hardware: what the robot's command loop drives, as interfaces (a drive, a
# range sensor) with two real implementations each (the NXT's, the simulator's), the filter
# over a burst of sonar pings that both share, and the wheels' degrees for a motion.
add_library(nxtmap_robot_hardware sonar_filter.cpp wheel_degrees.cpp)
target_link_libraries(nxtmap_robot_hardware PUBLIC nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME sonar_filter_test
    SOURCES sonar_filter_test.cpp
    LIBS nxtmap_robot_hardware)
  nxtmap_add_test(NAME wheel_degrees_test
    SOURCES wheel_degrees_test.cpp
    LIBS nxtmap_robot_hardware)
endif()
