#pragma once
// Why the nodes an exploration left unexplored were left (docs/algorithms.md "Reaching every
// node"): counted by CountUnexplored (exploration_plan.h) when no route is left.

namespace nxtmap {

struct UnexploredCounts {
  int every_link_blocked = 0;  // all its connections removed by blocked moves
  int cut_off = 0;             // connections left, but no route to it
  int inside_obstacle = 0;     // the map shows it occupied
  int known_unvisited = 0;     // frontier: its sweep would add nothing, no visit needed
  int never_seen = 0;          // frontier: the sensor never showed it free (outside the room)
  int Unreachable() const { return every_link_blocked + cut_off + inside_obstacle; }
};

}  // namespace nxtmap
