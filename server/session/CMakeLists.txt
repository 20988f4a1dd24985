# server/session: the seed's session flow (docs/algorithms.md "Session flow"; seed Figure 4.2)
# as a steppable state machine over the abstract Robot, its events and snapshots, and the
# YAML loading of every options struct. No threads, no I/O.
add_library(nxtmap_session
  occupied_near.cpp
  exploration_memory.cpp
  exploration_plan.cpp
  informative_sweep.cpp
  memory_estimate.cpp
  options_yaml.cpp
  presets.cpp
  robot_time.cpp
  session.cpp
  session_snapshot.cpp
  unexplored_counts.cpp
)
target_link_libraries(nxtmap_session PUBLIC nxtmap_mapping nxtmap_explore nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME session_test
    SOURCES session_flow_test.cpp session_sweep_test.cpp session_failure_test.cpp
            session_determinism_test.cpp scripted_robot.cpp
    LIBS nxtmap_session)
  nxtmap_add_test(NAME exploration_test
    SOURCES informative_sweep_test.cpp exploration_memory_test.cpp exploration_plan_test.cpp robot_time_test.cpp
            occupied_near_test.cpp
            session_exploration_test.cpp scripted_robot.cpp
    LIBS nxtmap_session)
  nxtmap_add_test(NAME options_yaml_test
    SOURCES options_yaml_test.cpp
    LIBS nxtmap_session)
  nxtmap_add_test(NAME memory_estimate_test
    SOURCES memory_estimate_test.cpp
    LIBS nxtmap_session)
  # Where default_config.yaml is (the test checks that loading it gives the defaults).
  target_compile_definitions(options_yaml_test
    PRIVATE NXTMAP_SESSION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
