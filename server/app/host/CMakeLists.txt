# server/app/host: the Qt-free session host an interactive front end drives: the phase
# machine (session_host.h) over a live connection (live_connection.h) or a replay
# (replay_run.h, replay_gate.h), each step published as a ViewSnapshot (view_session_core.h),
# and saving a view's maps (map_files.h). The GUI (gui/) adapts its HostSink to Qt signals.
add_library(nxtmap_host
  host_phase.cpp
  host_state.cpp
  live_connection.cpp
  map_files.cpp
  replay_gate.cpp
  replay_pacer.cpp
  replay_run.cpp
  reporting_stream.cpp
  robot_check.cpp
  session_host.cpp
  sweep_stats.cpp
  view_session_core.cpp
)
target_link_libraries(nxtmap_host
  PUBLIC nxtmap_run nxtmap_formats nxtmap_session nxtmap_mapping nxtmap_protocol nxtmap_world nxtmap_common
         Threads::Threads)

if(BUILD_TESTING)
  nxtmap_add_test(NAME host_test
    SOURCES replay_pacer_test.cpp replay_gate_test.cpp session_host_test.cpp map_files_test.cpp sweep_stats_test.cpp
            session_host_continue_test.cpp
            stop_at_once_test.cpp robot_check_test.cpp
    LIBS nxtmap_host
    TIMEOUT 120)
endif()
