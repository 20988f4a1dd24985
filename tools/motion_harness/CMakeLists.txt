# tools/motion_harness: nxtmap-motion-harness samples the motion model (seed Algorithm 2)
# for the seed's two test movements and plots the end positions like the seed's Figure 3.4.
# The numbers are Qt-free (motion_clouds); the picture uses Qt's QImage/QPainter.
add_library(nxtmap_motion_clouds STATIC motion_clouds.cpp)
target_link_libraries(nxtmap_motion_clouds PUBLIC nxtmap_mapping nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME motion_clouds_test
    SOURCES motion_clouds_test.cpp
    LIBS nxtmap_motion_clouds)
endif()

if(NXTMAP_BUILD_GUI)
  add_executable(nxtmap-motion-harness main.cpp draw_clouds.cpp)
  target_link_libraries(nxtmap-motion-harness PRIVATE nxtmap_motion_clouds Qt5::Gui CLI11::CLI11)
  install(TARGETS nxtmap-motion-harness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(BUILD_TESTING)
    add_test(NAME motion_harness_writes_png
      COMMAND ${CMAKE_COMMAND} -DHARNESS=$<TARGET_FILE:nxtmap-motion-harness>
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/motion_harness_test.png
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_harness.cmake)
    set_tests_properties(motion_harness_writes_png PROPERTIES
      TIMEOUT 60 ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  endif()
endif()
