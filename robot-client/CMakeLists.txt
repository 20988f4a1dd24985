# robot-client/: hardware interfaces, the simulated robot (sim/), the NXT direct-command
# driver and virtual brick (nxt/), and the command loop with its programs (app/).
add_library(nxtmap_robot_hardware hardware/sonar_filter.cpp)
target_link_libraries(nxtmap_robot_hardware PUBLIC nxtmap_common)
foreach(part sim nxt app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
