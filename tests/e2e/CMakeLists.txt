# tests/e2e: the headless programs end to end, run as subprocesses (nxtmap-server on a
# small simulated arena, nxtmap-replay, nxtmap-eval, bad input).
if(BUILD_TESTING)
  nxtmap_add_test(NAME e2e_test
    SOURCES e2e_small_session_test.cpp e2e_session_test.cpp e2e_bad_input_test.cpp
            e2e_outputs_test.cpp
    LIBS nxtmap_sim nlohmann_json::nlohmann_json yaml-cpp
    LABELS e2e
    TIMEOUT 120)
  target_compile_definitions(e2e_test PRIVATE
    NXTMAP_SERVER_PATH="$<TARGET_FILE:nxtmap-server>"
    NXTMAP_REPLAY_PATH="$<TARGET_FILE:nxtmap-replay>"
    NXTMAP_EVAL_PATH="$<TARGET_FILE:nxtmap-eval>"
    NXTMAP_E2E_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NXTMAP_E2E_WITH_GUI=$<BOOL:$<TARGET_EXISTS:nxtmap_gui>>)
  add_dependencies(e2e_test nxtmap-server nxtmap-replay nxtmap-eval)
endif()
