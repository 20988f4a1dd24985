# server/app/formats: the files of a session (server/app/README.md, "Outputs").
find_package(PNG REQUIRED)

add_library(nxtmap_formats
  atomic_file.cpp
  map_picture.cpp
  png_writer.cpp
  rgb_image.cpp
  ros_map.cpp
  session_log.cpp
  session_log_reader.cpp
  trajectory_csv.cpp
)
target_link_libraries(nxtmap_formats
  PUBLIC nxtmap_session nxtmap_protocol nxtmap_world nxtmap_common nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG)

if(BUILD_TESTING)
  nxtmap_add_test(NAME formats_test
    SOURCES png_writer_test.cpp rgb_image_test.cpp ros_map_test.cpp session_log_test.cpp
            session_log_continue_test.cpp
            trajectory_csv_test.cpp
    LIBS nxtmap_formats PNG::PNG)
endif()
