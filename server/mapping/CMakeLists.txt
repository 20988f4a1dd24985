# The mapping core (docs/algorithms.md; seed Algorithms 1-5): grid geometry, the copy-on-write
# occupancy grid, the motion and perception models, weighting, resampling and the particle
# set. common only: no Qt, no Asio, no I/O; its only threads are ParallelFor's.
add_library(nxtmap_mapping
  grid_geometry.cpp
  occupancy_grid.cpp
  tile_pool.cpp
  motion_model.cpp
  sonar_inserter.cpp
  map_weighting.cpp
  resampling.cpp
  parallel_for.cpp
  sweep_evidence.cpp
  evidence_inserter.cpp
  sweep_likelihood.cpp
  scan_matcher.cpp
  particle_set.cpp
)
target_link_libraries(nxtmap_mapping PUBLIC nxtmap_common)
# The fast models must round exactly as the seed's literal loops (the property tests match
# them to 1e-9): no fused multiply-add where the code says multiply, then add.
target_compile_options(nxtmap_mapping PRIVATE -ffp-contract=off)

if(BUILD_TESTING)
  # Unit tests beside the code, and the fast-versus-literal-seed property tests
  # (testing/reference_models.h).
  nxtmap_add_test(NAME mapping_test
    SOURCES grid_geometry_test.cpp occupancy_grid_test.cpp motion_model_test.cpp
            perception_model_test.cpp fast_math_test.cpp sonar_inserter_test.cpp map_weighting_test.cpp
            tile_pool_test.cpp
            resampling_test.cpp parallel_for_test.cpp particle_set_test.cpp
            beam_model_test.cpp evidence_inserter_test.cpp sweep_likelihood_test.cpp
            particle_set_beam_test.cpp
    LIBS nxtmap_mapping
    LABELS asan)  # also run under ASan+UBSan by tools/test
endif()
