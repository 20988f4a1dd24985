# tests/link_faults: whole sessions over a bad link. nxtmap-server --headless and
# nxtmap-robot --driver sim talk through the fault-injecting proxy (tests/fault_proxy) with
# corruption, loss and cuts; the maps, the trajectory and the robot's truth must equal the
# clean run's, each faulty log must replay to the same map, and the run must not take more
# than three times as long.
if(BUILD_TESTING)
  nxtmap_add_test(NAME link_faults_test
    SOURCES link_faults_test.cpp
    LIBS nxtmap_fault_proxy nxtmap_common
    LABELS e2e
    TIMEOUT 300
    SERIAL)
  target_compile_definitions(link_faults_test PRIVATE
    NXTMAP_SERVER_PATH="$<TARGET_FILE:nxtmap-server>"
    NXTMAP_REPLAY_PATH="$<TARGET_FILE:nxtmap-replay>"
    NXTMAP_EVAL_PATH="$<TARGET_FILE:nxtmap-eval>"
    NXTMAP_ROBOT_BIN="$<TARGET_FILE:nxtmap-robot>"
    NXTMAP_E2E_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/e2e/data")
  add_dependencies(link_faults_test nxtmap-server nxtmap-replay nxtmap-robot)
endif()
