#pragma once
// The bounds a session config is checked against when it is loaded (options_yaml.h): wide
// enough for any room the robot can map, narrow enough that no value makes a session
// allocate without limit or compute for hours before its first move. A value outside is
// refused naming the key, the value and the range; default_config.yaml repeats the reasons.
// The memory the map set needs is checked separately, against app.memory_limit_mb
// (memory_estimate.h).

namespace nxtmap {

// mapping.grid.cell_m. The NXT's sonar reports whole centimetres within +/- 5 cm: cells
// finer than 5 mm resolve nothing more, cells coarser than 1 m lose the room.
inline constexpr double kMinCellM = 0.005;
inline constexpr double kMaxCellM = 1.0;

// mapping.grid: cells per side (200 m at 2 cm) and in all (100 m x 100 m at 2 cm, a
// 25 MB map.pgm), from width_m / cell_m and height_m / cell_m rounded up.
inline constexpr int kMaxGridCellsPerSide = 10'000;
inline constexpr long long kMaxGridCells = 25'000'000;

// mapping.threads: more threads than maps or cores only cost their stacks.
inline constexpr int kMaxThreads = 256;

// explore.spacing_m. Nodes closer than 5 cm (a third of the robot's body, the sonar's
// error margin) sweep from the same place; 100 m is past any room (one node).
inline constexpr double kMinSpacingM = 0.05;
inline constexpr double kMaxSpacingM = 100.0;

// The search nodes the exploration places (explore.area less border_m, at spacing_m): a
// sweep each, so 10,000 nodes (a 30 m x 30 m region at 0.3 m) already take the robot
// days, and every route is planned over all of them.
inline constexpr int kMaxSearchNodes = 10'000;

// explore.link_tries: each try of a blocked link is a blocked move and a back-off.
inline constexpr int kMaxLinkTries = 10;

// session.max_back_off_attempts: a robot blocked this often on the way back is stuck.
inline constexpr int kMaxBackOffAttempts = 100;

}  // namespace nxtmap
