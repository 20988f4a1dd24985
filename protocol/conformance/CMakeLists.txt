# protocol/conformance: the protocol conformance suite, for anyone writing a robot client:
# it needs only the protocol (and a transport to reach the robot), so it stands here, beside
# the spec it checks (protocol/README.md). nxtmap-conformance runs it against an endpoint.
add_library(nxtmap_conformance
  conformance.cpp
  conformance_bench_checks.cpp
  conformance_connection_checks.cpp
  conformance_handshake_checks.cpp
  conformance_link_checks.cpp
  conformance_motion_checks.cpp
  conformance_stop_checks.cpp
  conformance_probe.cpp
  raw_link.cpp
)
target_link_libraries(nxtmap_conformance PUBLIC nxtmap_protocol nxtmap_common)

add_executable(nxtmap-conformance conformance_main.cpp)
target_link_libraries(nxtmap-conformance PRIVATE nxtmap_conformance nxtmap_transport CLI11::CLI11)
install(TARGETS nxtmap-conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
