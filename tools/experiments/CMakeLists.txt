# nxtmap-experiments: simulated sessions over arenas x seeds, tabulated (see tools/experiments/run).
add_executable(nxtmap-experiments experiments_main.cpp reachable_nodes.cpp)
target_link_libraries(nxtmap-experiments PRIVATE nxtmap_run CLI11::CLI11)
if(BUILD_TESTING)
  nxtmap_add_test(NAME reachable_nodes_test
    SOURCES reachable_nodes_test.cpp reachable_nodes.cpp
    LIBS nxtmap_world)
endif()
