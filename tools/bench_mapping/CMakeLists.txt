# Google Benchmark programs for the mapping core (run by hand from a Release build; not
# ctests): one sweep of the map set, fast versus the literal seed loops.
if(NXTMAP_BUILD_BENCHMARKS)
  add_executable(bench_mapping bench_mapping.cpp)
  target_link_libraries(bench_mapping PRIVATE nxtmap_mapping benchmark::benchmark)
endif()
