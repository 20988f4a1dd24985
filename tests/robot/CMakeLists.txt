# tests/robot: the robot client end to end: the command loop over TCP on
# loopback with the simulated robot, the conformance suite against nxtmap-robot (simulated
# and NXT driver on the virtual brick) and against broken clients, and the programs.
if(BUILD_TESTING AND TARGET nxtmap-robot AND TARGET nxtmap-virtual-nxt)
  set(robot_bins
    NXTMAP_ROBOT_BIN="$<TARGET_FILE:nxtmap-robot>"
    NXTMAP_CONFORMANCE_BIN="$<TARGET_FILE:nxtmap-conformance>"
    NXTMAP_VIRTUAL_NXT_BIN="$<TARGET_FILE:nxtmap-virtual-nxt>")

  nxtmap_add_test(NAME robot_tcp_test
    SOURCES robot_loop_tcp_test.cpp
    LIBS nxtmap_robot_drivers nxtmap_conformance
    TIMEOUT 60)

  nxtmap_add_test(NAME robot_conformance_test
    SOURCES conformance_test.cpp
    LIBS nxtmap_conformance nxtmap_transport
    TIMEOUT 90)
  target_compile_definitions(robot_conformance_test PRIVATE ${robot_bins})
  add_dependencies(robot_conformance_test nxtmap-robot nxtmap-conformance nxtmap-virtual-nxt)

  # Real time at Bluetooth latencies (a few minutes at 150 ms a telegram): labelled slow.
  nxtmap_add_test(NAME nxt_conformance_latency_test
    SOURCES nxt_conformance_latency_test.cpp
    LIBS nxtmap_conformance nxtmap_transport
    LABELS slow
    TIMEOUT 400)
  target_compile_definitions(nxt_conformance_latency_test PRIVATE ${robot_bins})
  add_dependencies(nxt_conformance_latency_test nxtmap-robot nxtmap-conformance
                   nxtmap-virtual-nxt)

  nxtmap_add_test(NAME robot_program_test
    SOURCES robot_program_test.cpp
    LIBS nxtmap_protocol nxtmap_transport
    TIMEOUT 60)
  target_compile_definitions(robot_program_test PRIVATE ${robot_bins})
  add_dependencies(robot_program_test nxtmap-robot)
endif()

if(BUILD_TESTING AND TARGET nxtmap-robot AND TARGET nxtmap-virtual-nxt AND TARGET nxtmap-server)
  # Real-time sessions at Bluetooth speed (about a minute each): labelled slow.
  nxtmap_add_test(NAME nxt_session_test
    SOURCES nxt_session_test.cpp
    LIBS nxtmap_common nlohmann_json::nlohmann_json
    LABELS slow
    TIMEOUT 300)
  target_compile_definitions(nxt_session_test PRIVATE
    NXTMAP_ROBOT_BIN="$<TARGET_FILE:nxtmap-robot>"
    NXTMAP_VIRTUAL_NXT_BIN="$<TARGET_FILE:nxtmap-virtual-nxt>"
    NXTMAP_SERVER_BIN="$<TARGET_FILE:nxtmap-server>"
    NXTMAP_ROBOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(nxt_session_test nxtmap-robot nxtmap-virtual-nxt nxtmap-server)
endif()
