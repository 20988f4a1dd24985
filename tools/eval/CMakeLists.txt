# nxtmap-eval: scores a ROS map_server map against a simulated world (server/app/eval/map_scores.h).
add_executable(nxtmap-eval eval_main.cpp)
target_link_libraries(nxtmap-eval PRIVATE nxtmap_run CLI11::CLI11)
install(TARGETS nxtmap-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
