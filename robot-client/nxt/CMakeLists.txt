# nxtmap_nxt: the LEGO NXT direct-command codec and the driver of a real brick (the facts it
# relies on: docs/nxt.md). It links no simulator; its tests drive it against the virtual
# brick (robot-client/virtual_nxt).
add_library(nxtmap_nxt
  bluetooth_frame.cpp
  direct_command.cpp
  nxt_brick.cpp
  nxt_drive.cpp
  nxt_ultrasonic.cpp
  replies.cpp
  requests.cpp
)
target_link_libraries(nxtmap_nxt PUBLIC nxtmap_common nxtmap_robot_hardware)

if(BUILD_TESTING)
  nxtmap_add_test(NAME nxt_test
    SOURCES direct_command_test.cpp nxt_brick_test.cpp nxt_drive_test.cpp nxt_ultrasonic_test.cpp
            nxt_ultrasonic_single_shot_test.cpp
            nxt_brick_stream_test.cpp nxt_drive_landing_test.cpp nxt_drive_timing_test.cpp
            tacho_limit_moves_test.cpp nxt_drive_rest_test.cpp nxt_drive_queue_test.cpp
            nxt_drive_counts_test.cpp
    LIBS nxtmap_nxt nxtmap_virtual_nxt nxtmap_nxt_pty nxtmap_transport)
endif()
