# server/explore: search nodes and breadth-first routes (docs/algorithms.md "Search nodes and
# routes"; seed 3.3, Algorithm 6). On common only.
add_library(nxtmap_explore
  explore_options.cpp
  nearest_route.cpp
  route_planner.cpp
  search_nodes.cpp
)
target_link_libraries(nxtmap_explore PUBLIC nxtmap_common)

if(BUILD_TESTING)
  nxtmap_add_test(NAME explore_test
    SOURCES search_nodes_test.cpp route_planner_test.cpp nearest_route_test.cpp
    LIBS nxtmap_explore)
endif()
