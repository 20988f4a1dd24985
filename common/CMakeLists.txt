# common: the bottom layer. Value types, angles, units, Rng, Clock, Result, config helpers,
# the ByteStream interface.
add_library(nxtmap_common
  clock.cpp
  config.cpp
  config_values.cpp
  memory_stream.cpp
  result.cpp
)
target_include_directories(nxtmap_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_common PUBLIC yaml-cpp Threads::Threads)

if(BUILD_TESTING)
  nxtmap_add_test(NAME common_test
    SOURCES angle_test.cpp pose2_test.cpp rng_test.cpp config_test.cpp result_test.cpp
            memory_stream_test.cpp fake_clock_test.cpp
    LIBS nxtmap_common)
endif()
add_subdirectory(world)
