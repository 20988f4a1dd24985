# server/: the mapping core (mapping/, explore/, session/: common only, no Qt, no Asio,
# no I/O) and app/ (wiring the core to the protocol, transports and the simulator).
foreach(part mapping explore session app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
