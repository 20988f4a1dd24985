#pragma once
// Test support (header-only) for the session tests (session_*_test.cpp): small, fast
// session options, an observer that records every event, and the rooms the tests share
// beyond the scripted robot's SquareRoom (server/session/scripted_robot.h).

#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "common/vec2.h"
#include "server/session/scripted_robot.h"
#include "server/session/session.h"

namespace nxtmap::testing {

// Small and fast: 20 maps at 4 cm over the seed's 1.6 m arena and its 3 x 3 nodes, explored
// the seed's way (the session tests check the seed's flow, Figure 4.2; the other
// explorations are session_exploration_test.cpp's).
inline SessionOptions TestOptions() {
  SessionOptions o;
  o.mapping.map_count = 20;
  o.mapping.grid.resolution_m = 0.04;
  o.explore = SeedExploration(o.explore);
  return o;
}

// Records every event in order, as text and as data.
struct Recorder : SessionObserver {
  std::vector<std::string> kinds;
  std::vector<NodeReachedEvent> reached;
  std::vector<BlockedEvent> blocked;
  std::vector<SweepDoneEvent> sweeps;
  std::vector<ResampledEvent> resampled;
  std::vector<SynchronisedEvent> synchronised;
  std::vector<Error> errors;
  int finished = 0;
  int snapshots = 0;

  void OnNodeReached(const NodeReachedEvent& e) override { kinds.push_back("reached"); reached.push_back(e); }
  void OnBlocked(const BlockedEvent& e) override { kinds.push_back("blocked"); blocked.push_back(e); }
  void OnSweepDone(const SweepDoneEvent& e) override { kinds.push_back("sweep"); sweeps.push_back(e); }
  void OnResampled(const ResampledEvent& e) override { kinds.push_back("resampled"); resampled.push_back(e); }
  void OnSynchronised(const SynchronisedEvent& e) override { kinds.push_back("sync"); synchronised.push_back(e); }
  void OnFinished(const FinishedEvent&) override { kinds.push_back("finished"); ++finished; }
  void OnError(const Error& e) override { kinds.push_back("error"); errors.push_back(e); }
  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>&) override { ++snapshots; }
};

// Whether `a` and `b` are the same point (to rounding).
inline bool Near(Vec2 a, Vec2 b) { return Distance(a, b) < 1e-9; }

// A short wall across the path from the centre to the east node: that move is blocked.
inline std::vector<Segment> RoomWithWallEastOfCentre() {
  std::vector<Segment> walls = SquareRoom(1.6);
  walls.push_back({{0.2, -0.06}, {0.2, 0.06}});
  return walls;
}

}  // namespace nxtmap::testing
