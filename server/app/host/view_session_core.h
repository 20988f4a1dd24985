#pragma once
// A front end's run of one session (live or replayed) on the host's thread:
// app::RunSessionCore (server/app/run/session_core.h) itself, so the same steps and the same
// outputs, with a view's hooks: an observer that turns every step into a ViewSnapshot (every
// map's grid) and the session's events (N_eff, blocked moves, resampling) into log lines,
// and a pause between robot requests.

#include <functional>
#include <memory>
#include <string>

#include "server/app/host/view_snapshot.h"
#include "server/app/run/session_core.h"

namespace nxtmap::host {

struct ViewHooks {
  // Every step's view of the session (called on the session's thread).
  std::function<void(std::shared_ptr<const ViewSnapshot>)> publish;
  // A line for the log; `error` marks failures.
  std::function<void(const std::string& line, bool error)> log;
  // Called before every robot request; returns when the session may go on (it waits
  // while the user has paused, keeping the link alive) or a stop was requested.
  std::function<void()> before_step;
};

// Sets in.make_observer and in.before_step from `hooks` (which must outlive the run);
// `world` (may be null) is in.world's owner. Call after in.robot_time_s is set.
void AttachViewHooks(app::CoreInputs& in, const ViewHooks& hooks, std::shared_ptr<const world::World> world);

// app::RunSessionCore with AttachViewHooks; `in.stop` is honoured before every request.
app::RunSummary RunViewSessionCore(app::CoreInputs in, const ViewHooks& hooks,
                                   std::shared_ptr<const world::World> world);

}  // namespace nxtmap::host
