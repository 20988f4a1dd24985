# nxtmap-nxt-timing: the NXT driver's robot time for a sweep at Bluetooth latencies, on the
# virtual brick in-process (one fake clock for brick and driver).
add_executable(nxtmap-nxt-timing nxt_timing_main.cpp)
target_link_libraries(nxtmap-nxt-timing PRIVATE nxtmap_robot nxtmap_virtual_nxt CLI11::CLI11)

if(BUILD_TESTING)
  add_test(NAME nxtmap_nxt_timing_runs
    COMMAND nxtmap-nxt-timing --telegram-ms 60 --readings 4)
  set_tests_properties(nxtmap_nxt_timing_runs PROPERTIES
    PASS_REGULAR_EXPRESSION "60 ms a telegram \\(\\+30 ms a reply\\): sweep of 4 readings: [0-9.]+ s")
  add_test(NAME nxtmap_nxt_timing_bad_flag COMMAND nxtmap-nxt-timing --telegram-ms -5)
  set_tests_properties(nxtmap_nxt_timing_bad_flag PROPERTIES WILL_FAIL TRUE)
endif()
