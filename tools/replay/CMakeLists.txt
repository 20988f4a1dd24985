# nxtmap-replay: rebuilds a recorded session's maps from its session.log (server/app/run/replay.h).
add_executable(nxtmap-replay replay_main.cpp)
target_link_libraries(nxtmap-replay PRIVATE nxtmap_run CLI11::CLI11)
install(TARGETS nxtmap-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
