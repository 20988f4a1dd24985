#include "server/session/unexplored_counts.h"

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

}  // namespace nxtmap
