# robot-client/virtual_nxt: a virtual NXT brick that answers direct commands as the stock
# firmware does (docs/nxt.md), its motors and ultrasonic sensor moving and pinging in a
# simulated world (robot-client/sim); the nxtmap-virtual-nxt program serves it on a pty
# or TCP, so the real driver (robot-client/nxt) can be run without hardware.
add_library(nxtmap_virtual_nxt
  loopback_brick_stream.cpp
  virtual_brick.cpp
  virtual_brick_server.cpp
  virtual_input_port.cpp
  virtual_motor.cpp
  virtual_ultrasonic.cpp
)
target_link_libraries(nxtmap_virtual_nxt PUBLIC nxtmap_nxt nxtmap_sim nxtmap_world nxtmap_common)

add_library(nxtmap_nxt_pty pseudo_terminal.cpp)
target_link_libraries(nxtmap_nxt_pty PUBLIC nxtmap_common PRIVATE nxtmap_transport util)

add_executable(nxtmap-virtual-nxt virtual_nxt_main.cpp)
target_link_libraries(nxtmap-virtual-nxt PRIVATE nxtmap_virtual_nxt nxtmap_nxt_pty nxtmap_transport
  CLI11::CLI11)
install(TARGETS nxtmap-virtual-nxt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  nxtmap_add_test(NAME virtual_nxt_test
    SOURCES virtual_motor_test.cpp virtual_ultrasonic_test.cpp virtual_nxt_program_test.cpp
            virtual_brick_test.cpp filtered_sonar_faults_test.cpp
    LIBS nxtmap_virtual_nxt nxtmap_nxt_pty nxtmap_transport)
  target_compile_definitions(virtual_nxt_test PRIVATE
    NXTMAP_VIRTUAL_NXT_PATH="$<TARGET_FILE:nxtmap-virtual-nxt>")
  add_dependencies(virtual_nxt_test nxtmap-virtual-nxt)
  add_test(NAME nxtmap_virtual_nxt_help COMMAND nxtmap-virtual-nxt --help)
  set_tests_properties(nxtmap_virtual_nxt_help PROPERTIES
    PASS_REGULAR_EXPRESSION "--world.*--seed.*--tcp.*--clock.*--telegram-ms.*--sonar-port")
  add_test(NAME nxtmap_virtual_nxt_bad_flag COMMAND nxtmap-virtual-nxt --clock slow)
  set_tests_properties(nxtmap_virtual_nxt_bad_flag PROPERTIES WILL_FAIL TRUE)
endif()
