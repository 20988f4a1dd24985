#pragma once
// Events of the session flow (docs/algorithms.md "Session flow"), delivered synchronously on the
// session's thread, in the order they happen, during Step(). The observer interface has
// empty defaults so an observer overrides only what it needs; the GUI and the session
// logger are its two implementations.

#include <cstddef>
#include <memory>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/resampling.h"
#include "server/session/session_snapshot.h"

namespace nxtmap {

struct NodeReachedEvent {
  NodeId node = 0;
  Pose2 odom_pose;  // where the robot's odometry says it arrived
};

struct BlockedEvent {
  NodeId from = 0;          // the node the robot set out from
  NodeId to = 0;            // the node it was moving to
  Pose2 odom_pose;          // where it stopped
  bool backing_off = false; // true when the move back to `to` (the previous node) was blocked
};

struct SweepDoneEvent {
  NodeId node = 0;
  // False for the first sweep at the start node: applied to every map, no weighting.
  bool weighted = false;
  // Every map's weight for this sweep (before resampling) and their effective sample size.
  std::vector<double> weights;
  double effective_sample_size = 0.0;
};

struct ResampledEvent {
  ResampleResult result;  // which old map each slot copies, and whether any was copied
};

struct SynchronisedEvent {
  std::size_t best_index = 0;
  Pose2 best_pose;  // the best map's pose
  Pose2 set_pose;   // what SetPose was given (best_pose carried through the sweep's turn)
};

struct FinishedEvent {
  SessionCounters counters;
};

class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  virtual void OnNodeReached(const NodeReachedEvent&) {}
  virtual void OnBlocked(const BlockedEvent&) {}
  virtual void OnSweepDone(const SweepDoneEvent&) {}
  virtual void OnResampled(const ResampledEvent&) {}
  virtual void OnSynchronised(const SynchronisedEvent&) {}
  virtual void OnFinished(const FinishedEvent&) {}
  virtual void OnError(const Error&) {}
  // After every Step(), once its events are delivered.
  virtual void OnSnapshot(const std::shared_ptr<const SessionSnapshot>&) {}
};

}  // namespace nxtmap
