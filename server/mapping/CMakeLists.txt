# The mapping core (algorithms.md; seed Algorithms 1-5): grid geometry, the copy-on-write
# occupancy grid, the motion and perception models, weighting, resampling and the particle
# set. common only: no Qt, no Asio, no I/O; its only threads are ParallelFor's.
add_library(nxtmap_mapping
  grid_geometry.cpp
  occupancy_grid.cpp
  motion_model.cpp
  perception_model.cpp
  sonar_inserter.cpp
  map_weighting.cpp
  resampling.cpp
  parallel_for.cpp
  particle_set.cpp
)
target_link_libraries(nxtmap_mapping PUBLIC nxtmap_common)
