#include "server/app/host/replay_run.h"

#include <optional>

#include "common/clock.h"
#include "server/app/host/view_session_core.h"
#include "server/app/run/replay.h"

namespace nxtmap::host {
namespace {

// Named in the replay's metrics.json.
constexpr const char* kProgram = "nxtmap-server 0.1.0 (GUI replay)";

// The replay's notes and warnings, as log lines.
class ForwardInfo final : public app::RunObserver {
 public:
  explicit ForwardInfo(HostSink& sink) : sink_(sink) {}
  void OnInfo(const std::string& line) override { sink_.OnLog(line, false); }

 private:
  HostSink& sink_;
};

}  // namespace

void RunReplay(const std::string& log_path, const std::string& out_dir, ReplayGate& gate, HostSink& sink) {
  ForwardInfo info(sink);
  ViewHooks hooks;
  hooks.publish = [&](std::shared_ptr<const ViewSnapshot> v) { sink.OnSnapshot(std::move(v)); };
  hooks.log = [&](const std::string& line, bool error) { sink.OnLog(line, error); };
  SteadyClock clock;
  ReplayPacer pacer(clock);
  std::atomic<bool> run_stop{false};
  app::ReplayOptions options;
  options.observer = &info;
  options.stop = &run_stop;
  options.program = kProgram;
  options.prepare = [&](app::CoreInputs& in, const std::shared_ptr<const world::World>& world) {
    sink.OnLog("replaying " + log_path + " into " + out_dir, false);
    AttachViewHooks(in, hooks, world);
  };
  options.before_step = [&](const app::ReplayStep& step) { gate.BeforeStep(step, pacer, run_stop); };
  for (;;) {
    Result<app::RunSummary> summary = app::ReplaySessionLog(log_path, out_dir, options);
    const std::optional<int> again = gate.TakeRestart();
    if (summary.ok() && again) {
      sink.OnLog("seeking back to step " + std::to_string(*again) + ": the replay starts again from the log's start",
                 false);
      run_stop.store(false);
      pacer.Restart();
      continue;
    }
    if (!summary.ok()) {
      sink.OnLog(summary.error().ToString(), true);
      return;
    }
    sink.OnLog(std::string("replay ") + app::ToString(summary->end) + ": " + summary->message + "; outputs in " +
                   out_dir,
               false);
    sink.OnSummary(*summary);
    return;
  }
}

}  // namespace nxtmap::host
