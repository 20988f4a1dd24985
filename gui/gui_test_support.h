#pragma once
// Hand-made snapshots for the widget tests: a 1 m x 1 m grid of 0.1 m cells, one search
// node at its centre, and `maps` maps at the centre whose grids differ in known cells.

#include <memory>

#include "server/app/host/testing/test_snapshot.h"
#include "server/app/host/view_snapshot.h"

namespace nxtmap::gui::testing {

inline constexpr double kTestResolution = 0.1;
inline constexpr CellIndex kOccupiedCell{2, 3};
inline constexpr CellIndex kFreeCell{6, 7};
inline constexpr CellIndex kUnknownCell{8, 1};
// Occupied in map 1 only, free in the others.
inline constexpr CellIndex kMapMarkerCell{8, 8};

inline std::shared_ptr<const host::ViewSnapshot> MakeTestSnapshot(std::size_t best_index = 1) {
  const GridGeometry geometry({0.0, 0.0}, kTestResolution, 10, 10);
  std::vector<OccupancyGrid> grids;
  std::vector<MapSummary> maps;
  const double weights[] = {0.2, 0.5, 0.3};
  for (int i = 0; i < 3; ++i) {
    OccupancyGrid grid(geometry);
    grid.SetLogOdds(kOccupiedCell, 5.0);
    grid.SetLogOdds(kFreeCell, -5.0);
    grid.SetLogOdds(kMapMarkerCell, i == 1 ? 5.0 : -5.0);
    grids.push_back(grid);
    maps.push_back({Pose2{0.5, 0.5, 0.0}, weights[i]});
  }
  auto v = std::make_shared<host::ViewSnapshot>();
  v->session = host::testing::MakeTestSessionSnapshot(maps, best_index, grids[best_index]);
  v->grids = grids;
  v->effective_sample_size = 2.5;
  return v;
}

}  // namespace nxtmap::gui::testing
