#pragma once
// Why the nodes an exploration left unexplored were left (docs/algorithms.md "Reaching every
// node"): counted by CountUnexplored (exploration_plan.h) when no route is left.

#include <vector>

namespace nxtmap {

// One node's state at the end of an exploration.
enum class NodeLeft {
  kExplored,          // the robot was there (or it is the node the robot ended at)
  kEveryLinkBlocked,  // all its connections removed by blocked moves
  kCutOff,            // connections left, but no route to it
  kInsideObstacle,    // the map shows it occupied
  kKnownUnvisited,    // frontier: its sweep would add nothing, no visit needed
  kNeverSeen,         // frontier: the sensor never showed it free (outside the room)
};

const char* ToString(NodeLeft left);

struct UnexploredCounts {
  std::vector<NodeLeft> per_node;  // by node id; empty until the exploration ends
  int Count(NodeLeft left) const;
  int Unreachable() const {
    return Count(NodeLeft::kEveryLinkBlocked) + Count(NodeLeft::kCutOff) +
           Count(NodeLeft::kInsideObstacle);
  }
};

}  // namespace nxtmap
