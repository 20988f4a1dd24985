# nxtmap_nxt: the LEGO NXT direct-command codec and driver, and the virtual brick backed
# by the simulated world (robot-client/nxt/, /work/shared/design/nxt.md).
add_library(nxtmap_nxt
  bluetooth_frame.cpp
  direct_command.cpp
  nxt_brick.cpp
  nxt_drive.cpp
  nxt_ultrasonic.cpp
  replies.cpp
  requests.cpp
  virtual_brick.cpp
  virtual_brick_server.cpp
  virtual_input_port.cpp
  virtual_motor.cpp
  virtual_ultrasonic.cpp
)
target_link_libraries(nxtmap_nxt PUBLIC nxtmap_common nxtmap_robot_hardware nxtmap_sim)

# The virtual brick on a pseudo-terminal (the only part that needs the transports).
add_library(nxtmap_nxt_pty pseudo_terminal.cpp)
target_link_libraries(nxtmap_nxt_pty PUBLIC nxtmap_common PRIVATE nxtmap_transport util)

add_executable(nxtmap-virtual-nxt virtual_nxt_main.cpp)
target_link_libraries(nxtmap-virtual-nxt PRIVATE nxtmap_nxt nxtmap_nxt_pty nxtmap_transport
  CLI11::CLI11)
install(TARGETS nxtmap-virtual-nxt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  nxtmap_add_test(NAME nxt_test
    SOURCES direct_command_test.cpp nxt_brick_test.cpp nxt_drive_test.cpp nxt_ultrasonic_test.cpp
            virtual_motor_test.cpp virtual_ultrasonic_test.cpp virtual_nxt_program_test.cpp
            nxt_brick_stream_test.cpp
    LIBS nxtmap_nxt nxtmap_nxt_pty nxtmap_transport)
  target_compile_definitions(nxt_test PRIVATE
    NXTMAP_VIRTUAL_NXT_PATH="$<TARGET_FILE:nxtmap-virtual-nxt>")
  add_dependencies(nxt_test nxtmap-virtual-nxt)
  add_test(NAME nxtmap_virtual_nxt_help COMMAND nxtmap-virtual-nxt --help)
  set_tests_properties(nxtmap_virtual_nxt_help PROPERTIES
    PASS_REGULAR_EXPRESSION "--world.*--seed.*--tcp.*--clock.*--telegram-ms.*--sonar-port")
  add_test(NAME nxtmap_virtual_nxt_bad_flag COMMAND nxtmap-virtual-nxt --clock slow)
  set_tests_properties(nxtmap_virtual_nxt_bad_flag PROPERTIES WILL_FAIL TRUE)
endif()
