# libFuzzer targets for the parser and codec (cmake --preset fuzz, clang only). Run e.g.
#   build/fuzz/protocol/fuzz/fuzz_frame_parser protocol/fuzz/corpus -max_total_time=30
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "NXTMAP_BUILD_FUZZERS needs clang (libFuzzer); protocol fuzzers skipped")
  return()
endif()
foreach(target fuzz_frame_parser fuzz_round_trip)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE nxtmap_protocol)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
