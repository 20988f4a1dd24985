# protocol: messages, codec, framing, reliability, Connection (nxtmap_protocol: no Asio, no
# Qt; the spec is protocol/README.md). The transports, the only code that includes
# Boost.Asio, are protocol/transport/; the conformance suite is protocol/conformance/.
add_library(nxtmap_protocol
  crc16.cpp
  crc32c.cpp
  cobs.cpp
  frame.cpp
  frame_parser.cpp
  messages.cpp
  codec.cpp
  hello_proof.cpp
  sequence_tracker.cpp
  duplicate_filter.cpp
  reliable_sender.cpp
  link_monitor.cpp
  connection.cpp
  request.cpp
  handshake.cpp
  token_file.cpp
)
target_include_directories(nxtmap_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_protocol PUBLIC nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME protocol_test
    SOURCES crc16_test.cpp crc32c_test.cpp cobs_test.cpp codec_test.cpp codec_growth_test.cpp
            frame_parser_test.cpp hello_proof_test.cpp schema_test.cpp
            sequence_tracker_test.cpp duplicate_filter_test.cpp reliable_sender_test.cpp
            link_monitor_test.cpp connection_test.cpp request_test.cpp handshake_test.cpp
            spec_vectors_test.cpp tacho_report_test.cpp
    LIBS nxtmap_protocol
    LABELS asan)
  nxtmap_add_test(NAME protocol_stress_test
    SOURCES frame_parser_stress_test.cpp
    LIBS nxtmap_protocol
    LABELS asan)
  # Where spec_vectors_test finds protocol/README.md when run outside ctest.
  target_compile_definitions(protocol_test PRIVATE
    NXTMAP_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
endif()

add_subdirectory(transport)
add_subdirectory(conformance)

if(NXTMAP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
