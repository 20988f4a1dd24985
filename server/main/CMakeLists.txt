# server/main: nxtmap-server's main, the composition root on top of everything: the headless
# run (server/app/run) and, when built with Qt, the desktop GUI (gui/).
add_executable(nxtmap-server main.cpp)
target_link_libraries(nxtmap-server PRIVATE nxtmap_run CLI11::CLI11)
if(TARGET nxtmap_gui)
  target_link_libraries(nxtmap-server PRIVATE nxtmap_gui)
  target_compile_definitions(nxtmap-server PRIVATE NXTMAP_WITH_GUI=1)
endif()
install(TARGETS nxtmap-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
