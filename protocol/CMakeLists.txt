# protocol: messages, codec, framing, connection (no Asio, no Qt). Transports live in
# protocol/transport/, their own target, the only code that includes Boost.Asio.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/transport/CMakeLists.txt)
  add_subdirectory(transport)
endif()
