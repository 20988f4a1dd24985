# nxtmap_nxt: the LEGO NXT direct-command codec and driver (robot-client/nxt/, nxt.md).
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
    SOURCES direct_command_test.cpp
    LIBS nxtmap_nxt)
endif()
