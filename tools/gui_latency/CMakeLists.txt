# tools/gui_latency: nxtmap-gui-latency measures the longest time the GUI thread is
# blocked while a session (1,000 maps by default) runs in the window.
if(NXTMAP_BUILD_GUI)
  add_executable(nxtmap-gui-latency gui_latency_main.cpp)
  target_link_libraries(nxtmap-gui-latency PRIVATE nxtmap_gui Qt5::Test CLI11::CLI11)
endif()
