# server/app: wiring the mapping core to the protocol, the transports and the simulator;
# session outputs (maps, pictures, logs, metrics), replay and scoring; the headless
# program nxtmap-server. See server/app/README.md.
find_package(PNG REQUIRED)

add_library(nxtmap_app
  atomic_file.cpp
  png_writer.cpp
  rgb_image.cpp
  ros_map.cpp
  session_log.cpp
  trajectory_csv.cpp
)
target_include_directories(nxtmap_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_app PUBLIC nxtmap_common nlohmann_json::nlohmann_json PRIVATE PNG::PNG)

if(BUILD_TESTING)
  nxtmap_add_test(NAME app_test
    SOURCES png_writer_test.cpp ros_map_test.cpp session_log_test.cpp trajectory_csv_test.cpp
    LIBS nxtmap_app PNG::PNG)
endif()
