# server/app/robot: the session's Robot (server/session/robot.h) over the link, the link that
# reconnects, the simulated robot in process, the replayed robot, the continued session's
# replay-then-live robot, and the odometry recorder; how they wrap each other: docs/architecture.md, "Robot decorators".
add_library(nxtmap_app_robot
  log_end_pose.cpp
  odometry_recorder.cpp
  protocol_robot.cpp
  replay_robot.cpp
  replay_then_live_robot.cpp
  robot_link.cpp
  sim_host.cpp
)
target_link_libraries(nxtmap_app_robot
  PUBLIC nxtmap_formats nxtmap_session nxtmap_protocol nxtmap_sim nxtmap_common
  PRIVATE nxtmap_transport nxtmap_robot nxtmap_sim_driver)

if(BUILD_TESTING)
  nxtmap_add_test(NAME app_robot_test
    SOURCES protocol_robot_test.cpp replay_robot_test.cpp robot_link_test.cpp
            sim_host_test.cpp odometry_recorder_test.cpp replay_robot_continue_test.cpp
            replay_then_live_robot_test.cpp log_end_pose_test.cpp
    LIBS nxtmap_app_robot)
endif()
