# tests/e2e: the headless programs end to end, run as subprocesses (nxtmap-server on a
# small simulated arena, nxtmap-replay, nxtmap-eval, bad input).
if(BUILD_TESTING)
  nxtmap_add_test(NAME e2e_test
    SOURCES e2e_small_session_test.cpp e2e_session_test.cpp e2e_bad_input_test.cpp
            e2e_outputs_test.cpp e2e_seed_preset_test.cpp e2e_continue_test.cpp
    LIBS nxtmap_sim nxtmap_app_robot nlohmann_json::nlohmann_json yaml-cpp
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

# Every program's exit codes (common/exit_codes.h): --help lists them, a bad flag is 2, an
# unreachable robot or server is 3 wherever it happens.
if(BUILD_TESTING)
  set(programs nxtmap-server nxtmap-robot nxtmap-eval nxtmap-replay nxtmap-experiments
               nxtmap-conformance nxtmap-virtual-nxt nxtmap-nxt-timing nxtmap-motion-harness
               nxtmap-gui-screenshot nxtmap-gui-latency)
  set(program_files "")
  foreach(program IN LISTS programs)
    if(TARGET ${program})
      list(APPEND program_files "$<TARGET_FILE:${program}>")
    endif()
  endforeach()
  list(JOIN program_files "," program_list)
  nxtmap_add_test(NAME exit_codes_test
    SOURCES e2e_exit_codes_test.cpp
    LIBS nxtmap_common
    LABELS e2e
    TIMEOUT 60)
  target_compile_definitions(exit_codes_test PRIVATE
    NXTMAP_PROGRAMS="${program_list}"
    NXTMAP_SERVER_PATH="$<TARGET_FILE:nxtmap-server>"
    NXTMAP_REPLAY_PATH="$<TARGET_FILE:nxtmap-replay>"
    NXTMAP_EVAL_PATH="$<TARGET_FILE:nxtmap-eval>"
    NXTMAP_E2E_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NXTMAP_E2E_WITH_GUI=$<BOOL:$<TARGET_EXISTS:nxtmap_gui>>)
  foreach(program nxtmap-robot nxtmap-conformance)
    if(TARGET ${program})
      string(REPLACE "-" "_" define "${program}")
      string(TOUPPER "${define}" define)
      target_compile_definitions(exit_codes_test PRIVATE ${define}_PATH="$<TARGET_FILE:${program}>")
    endif()
  endforeach()
  foreach(program IN LISTS programs)
    if(TARGET ${program})
      add_dependencies(exit_codes_test ${program})
    endif()
  endforeach()
endif()
