#include "server/session/unexplored_counts.h"

#include <algorithm>

namespace nxtmap {

const char* ToString(NodeLeft left) {
  switch (left) {
    case NodeLeft::kExplored: return "explored";
    case NodeLeft::kEveryLinkBlocked: return "every_link_blocked";
    case NodeLeft::kCutOff: return "cut_off";
    case NodeLeft::kInsideObstacle: return "inside_obstacle";
    case NodeLeft::kKnownUnvisited: return "known_unvisited";
    case NodeLeft::kNeverSeen: return "never_seen";
  }
  return "unknown";
}

int UnexploredCounts::Count(NodeLeft left) const {
  return static_cast<int>(std::count(per_node.begin(), per_node.end(), left));
}

}  // namespace nxtmap
