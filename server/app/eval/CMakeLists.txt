# server/app/eval: maps and paths scored against a world's truth (nxtmap-eval, metrics.json).
add_library(nxtmap_eval map_scores.cpp)
target_link_libraries(nxtmap_eval PUBLIC nxtmap_formats nxtmap_world nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME eval_test SOURCES map_scores_test.cpp LIBS nxtmap_eval)
endif()
