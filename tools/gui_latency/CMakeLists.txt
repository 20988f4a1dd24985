# tools/gui_latency: nxtmap-gui-latency measures the longest time the GUI thread is
# blocked while a session (1,000 maps by default) runs in the window, and how long the
# emergency stop takes with a dialog open (estop_latency.h).
if(NXTMAP_BUILD_GUI)
  add_executable(nxtmap-gui-latency gui_latency_main.cpp estop_latency.cpp)
  target_link_libraries(nxtmap-gui-latency PRIVATE nxtmap_gui Qt5::Test CLI11::CLI11)
endif()
