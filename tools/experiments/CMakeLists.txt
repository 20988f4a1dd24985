# nxtmap-experiments: simulated sessions over arenas x seeds, tabulated (see tools/experiments/run).
add_executable(nxtmap-experiments experiments_main.cpp)
target_link_libraries(nxtmap-experiments PRIVATE nxtmap_run CLI11::CLI11)
