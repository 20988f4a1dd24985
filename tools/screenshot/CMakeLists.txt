# tools/screenshot: nxtmap-gui-screenshot runs a whole simulated session in the GUI and
# saves a picture of the main window; the `screenshot` script runs it under Xvfb.
if(NXTMAP_BUILD_GUI)
  add_executable(nxtmap-gui-screenshot screenshot_main.cpp)
  target_link_libraries(nxtmap-gui-screenshot PRIVATE nxtmap_gui Qt5::Test CLI11::CLI11)
endif()
