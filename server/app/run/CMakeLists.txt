# server/app/run: one whole run, from options to saved outputs: the config file, opening
# the robot, the session core shared by live runs and replay, the outputs, progress.
add_library(nxtmap_run
  app_config.cpp
  continuation.cpp
  live_robot.cpp
  logged_config.cpp
  output_folder.cpp
  progress_printer.cpp
  replay.cpp
  robot_sensor.cpp
  session_core.cpp
  session_outputs.cpp
  session_runner.cpp
)
target_link_libraries(nxtmap_run
  PUBLIC nxtmap_app_robot nxtmap_eval nxtmap_formats nxtmap_session nxtmap_protocol nxtmap_sim
         nxtmap_world nxtmap_common nlohmann_json::nlohmann_json
  PRIVATE nxtmap_transport)

if(BUILD_TESTING)
  nxtmap_add_test(NAME run_test
    SOURCES app_config_test.cpp output_folder_test.cpp session_runner_test.cpp
            robot_sensor_test.cpp continuation_test.cpp session_runner_continue_test.cpp
    LIBS nxtmap_run)
endif()
