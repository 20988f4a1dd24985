# tests/fault_proxy: a seeded, bounded fault-injecting TCP proxy for tests (nxtmap_fault_proxy,
# FaultProxy) and the nxtmap-fault-proxy program; README.md says how to use them.
add_library(nxtmap_fault_proxy
  chunk_splitter.cpp
  cut_schedule.cpp
  fault_plan.cpp
  fault_proxy.cpp
  fault_proxy_options.cpp
  fault_proxy_stats.cpp
  proxied_connection.cpp
)
target_link_libraries(nxtmap_fault_proxy
  PUBLIC nxtmap_common
  PRIVATE Boost::system Threads::Threads)

add_executable(nxtmap-fault-proxy fault_proxy_main.cpp)
target_link_libraries(nxtmap-fault-proxy PRIVATE nxtmap_fault_proxy CLI11::CLI11)

if(BUILD_TESTING)
  nxtmap_add_test(NAME fault_proxy_test
    SOURCES chunk_splitter_test.cpp cut_schedule_test.cpp fault_plan_test.cpp
            fault_proxy_options_test.cpp fault_proxy_test.cpp fault_proxy_limits_test.cpp
            fault_proxy_program_test.cpp
    LIBS nxtmap_fault_proxy nxtmap_protocol Boost::system Threads::Threads
    LABELS proxy
    TIMEOUT 60)
  target_compile_definitions(fault_proxy_test PRIVATE
    NXTMAP_FAULT_PROXY_BIN="$<TARGET_FILE:nxtmap-fault-proxy>")
  add_dependencies(fault_proxy_test nxtmap-fault-proxy)
endif()
