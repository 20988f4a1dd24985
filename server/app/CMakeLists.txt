# server/app: wiring the mapping core to the protocol, the transports and the simulator;
# session outputs (maps, pictures, logs, metrics), replay and scoring; the headless
# program nxtmap-server. See server/app/README.md.
find_package(PNG REQUIRED)

add_library(nxtmap_app
  app_config.cpp
  atomic_file.cpp
  live_robot.cpp
  map_picture.cpp
  map_scores.cpp
  odometry_recorder.cpp
  png_writer.cpp
  progress_printer.cpp
  protocol_robot.cpp
  replay.cpp
  replay_robot.cpp
  rgb_image.cpp
  robot_link.cpp
  ros_map.cpp
  session_core.cpp
  session_log.cpp
  session_outputs.cpp
  session_runner.cpp
  sim_host.cpp
  trajectory_csv.cpp
)
target_include_directories(nxtmap_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_app
  PUBLIC nxtmap_session nxtmap_protocol nxtmap_transport nxtmap_robot nxtmap_sim_driver nxtmap_sim
         nxtmap_common
         nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG)

add_executable(nxtmap-server main.cpp)
target_link_libraries(nxtmap-server PRIVATE nxtmap_app CLI11::CLI11)
install(TARGETS nxtmap-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  nxtmap_add_test(NAME app_test
    SOURCES app_config_test.cpp map_scores_test.cpp odometry_recorder_test.cpp png_writer_test.cpp
            protocol_robot_test.cpp ros_map_test.cpp session_log_test.cpp sim_host_test.cpp
            trajectory_csv_test.cpp
    LIBS nxtmap_app PNG::PNG)
endif()
