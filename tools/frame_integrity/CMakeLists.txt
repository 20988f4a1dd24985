# frame_integrity: nxtmap-frame-integrity, the measured false accepts of the frame checks
# (protocol/README.md section 2), and a ctest on a million frames of each.
add_library(nxtmap_frame_integrity frame_integrity.cpp random_message.cpp)
target_link_libraries(nxtmap_frame_integrity PUBLIC nxtmap_protocol nxtmap_common Threads::Threads)

add_executable(nxtmap-frame-integrity frame_integrity_main.cpp)
target_link_libraries(nxtmap-frame-integrity PRIVATE nxtmap_frame_integrity CLI11::CLI11)

if(BUILD_TESTING)
  nxtmap_add_test(NAME frame_integrity_test
    SOURCES frame_integrity_test.cpp
    LIBS nxtmap_frame_integrity)
endif()
