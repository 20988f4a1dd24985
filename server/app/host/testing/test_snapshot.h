#pragma once
// A hand-made session snapshot for tests of what shows or saves a view (the map files, the
// widgets): a 1 m x 1 m area with search nodes 0.4 m apart inside a 0.3 m border, in the
// sweep phase, with the given maps and the best one's grid.

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "server/explore/explore_options.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/occupancy_grid.h"
#include "server/session/session_snapshot.h"

namespace nxtmap::host::testing {

inline std::shared_ptr<const SessionSnapshot> MakeTestSessionSnapshot(std::vector<MapSummary> maps,
                                                                      std::size_t best_index,
                                                                      OccupancyGrid best_grid) {
  ExploreOptions explore;
  explore.area = {{0.5, 0.5}, 1.0, 1.0};
  explore.border_m = 0.3;
  explore.spacing_m = 0.4;
  return std::make_shared<const SessionSnapshot>(SessionSnapshot{
      .phase = SessionPhase::kSweep,
      .best_index = best_index,
      .maps = std::move(maps),
      .best_grid = std::move(best_grid),
      .nodes = SearchNodes(explore),
      .current_node = 0,
      .target_node = std::nullopt,
      .route = {},
      .estimated_path = {},
      .odometry_path = {},
      .last_readings = {},
      .counters = {},
      .error = std::nullopt,
  });
}

}  // namespace nxtmap::host::testing
