# bench_protocol: encode and parse throughput of the link protocol (Google Benchmark).
if(NXTMAP_BUILD_BENCHMARKS)
  add_executable(bench_protocol bench_protocol.cpp)
  target_link_libraries(bench_protocol PRIVATE nxtmap_protocol benchmark::benchmark)
endif()
