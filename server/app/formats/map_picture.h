#pragma once
// map.png: a colour picture of the best map (grey levels: white free, black occupied,
// mid-grey unknown) with the search nodes (green explored, orange not yet, the current
// one ringed), their remaining connections (light blue), the robot's estimated path
// (blue) and its odometry path (red), and, in simulation, the world's true surfaces as a
// thin green outline. North up: the map's top row is the picture's top row.

#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/world/world.h"
#include "server/app/formats/rgb_image.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/occupancy_grid.h"

namespace nxtmap::app {

struct MapPictureInput {
  const OccupancyGrid* grid = nullptr;  // required
  const SearchNodes* nodes = nullptr;   // optional
  std::optional<NodeId> current_node;
  std::vector<Pose2> estimated_path;
  std::vector<Pose2> odometry_path;
  const world::World* world = nullptr;  // optional: the truth outline
};

// About `target_size_px` pixels along the map's longer side (whole pixels per cell).
RgbImage DrawMapPicture(const MapPictureInput& input, int target_size_px = 640);

}  // namespace nxtmap::app
