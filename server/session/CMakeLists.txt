# server/session: the seed's session flow (algorithms.md "Session flow"; seed Figure 4.2)
# as a steppable state machine over the abstract Robot, its events and snapshots, and the
# YAML loading of every options struct. No threads, no I/O.
add_library(nxtmap_session
  session.cpp
)
target_link_libraries(nxtmap_session PUBLIC nxtmap_mapping nxtmap_explore nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME session_test
    SOURCES session_test.cpp scripted_robot.cpp
    LIBS nxtmap_session)
endif()
