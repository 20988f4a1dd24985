#pragma once
// The robot client's command loop over one connection (docs/algorithms.md, "Session flow",
// the robot client paragraph; protocol/README.md): accept the server's Hello, then execute
// commands and answer them. Moves and sweeps are carried out step by step so the link is
// processed while the robot moves: a Stop ends the motion, GetPose is answered, other
// commands are refused as busy. A safety watchdog (docs/protocol.md, "Liveness") stops the
// motors when no valid frame has come from the server for `watchdog`. The Connection
// acknowledges retransmitted commands without delivering them again, and the loop
// recognises a command sent again under the same command number (after a reconnect) and
// never executes it twice: it sends that command's reply again, or lets the one still
// running finish. One loop serves every connection of the robot's life (Attach, Detach):
// its session (protocol/README.md "Sessions and reconnects") outlives a dropped link, with
// the motion in progress, the replies not yet acknowledged and the watchdog's clock.

#include <array>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/clock.h"
#include "common/result.h"
#include "protocol/connection.h"
#include "protocol/messages.h"
#include "robot-client/app/move_executor.h"
#include "robot-client/app/sonar_reader.h"
#include "robot-client/app/sweep_executor.h"
#include "robot-client/app/tacho_reporter.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/hardware/range_sensor.h"

namespace nxtmap::robot {

// The robot's hardware and the clock its motions run on: the simulator's clock (a FakeClock
// for as-fast-as-possible runs) or the real one. The loop sleeps on it between motion
// updates.
struct RobotHardware {
  Drive& drive;
  RangeSensor& sensor;
  Clock& clock;
  // Called every RobotOptions::keep_alive_interval when set (the NXT's sleep timer).
  std::function<Status()> keep_alive;
  // Hardware whose steps block on a slow link of its own (the NXT over Bluetooth: a
  // filtered reading is seconds of telegrams) takes a hook here and runs it while it waits
  // (serving_stream.h); the loop serves the server's link from it. Empty: steps are short.
  std::function<void(std::function<void()>)> set_busy_hook;
  // The battery's voltage in millivolts (the NXT: GETBATTERYLEVEL); empty: not known.
  std::function<Result<int>()> battery_mv;
  // One line on the hardware's faults so far, for the log ("sonar on port 4: 12 queries
  // retried, 0 failed every try"); empty: nothing to tell.
  std::function<std::string()> health;
  // Brakes every motor at once and changes nothing else, so it may run from the busy hook
  // in the middle of another hardware call (the NXT: one no-reply SETOUTPUTSTATE to port
  // 0xFF). The watchdog uses it when the period runs out inside a long step; the stop
  // that follows the step brings the drive's own state up to date. Empty: none.
  std::function<Status()> brake_now;
};

struct RobotOptions {
  std::string name = "nxtmap-robot";  // sent in HelloAck (at most kMaxNameLength bytes)
  // Decides on each Hello of the right version before it is answered: nullopt to accept it,
  // or the ErrorMessage refusing it (the shared token's check). Empty: every Hello is
  // accepted.
  std::function<std::optional<protocol::ErrorMessage>(const protocol::Hello&)> check_hello;
  // Sets the HelloAck's proof for a Hello (the shared token). Empty: proof 0.
  std::function<std::uint64_t(const protocol::Hello&)> ack_proof;
  protocol::Capabilities capabilities;
  MoveOptions move;
  SonarReaderOptions sonar;
  // No valid frame from the server for this long: the motors are stopped. The server sends
  // a heartbeat every 250 ms when it has nothing else to send, so three may be lost.
  std::chrono::milliseconds watchdog{1000};
  // How long one idle Step waits for a frame (a busy Step does not wait). 0 for tests
  // driven by a FakeClock.
  std::chrono::milliseconds idle_wait{20};
  // Robot time slept between two updates of a motion in progress.
  std::chrono::milliseconds motion_poll{20};
  // How often hardware.keep_alive is called (real time, on the link clock).
  std::chrono::milliseconds keep_alive_interval{30000};
  // A link silent for this long (no valid frame) ends the loop so the host can wait for a
  // new connection (a server gone without closing its end: Bluetooth out of range). Well
  // past the protocol's 5 s "lost", so a server busy mapping is not dropped. Zero: never.
  std::chrono::milliseconds give_up_after{30000};
  // A connection whose handshake has not succeeded this long after it opened ends the loop:
  // a client that is silent, or sends only garbage, must not hold the robot from the real
  // server. Zero: never.
  std::chrono::milliseconds handshake_deadline{5000};
  // How often the battery is reported to the server (BATTERY_REPORT), besides once right
  // after the handshake.
  std::chrono::milliseconds battery_interval{30000};
};

// Refuses out-of-range options with a message naming the option.
Status Validate(const RobotOptions& options);

// One stop by the watchdog, timed on the link clock from the server's last frame.
struct WatchdogStop {
  Duration silent;         // when the watchdog tripped
  Duration braked_after;   // when the first brake went out
  Duration stopped_after;  // when the brake was confirmed: the drive's Stop() returned
};

class CommandLoop {
 public:
  // `link_clock` times the link and the watchdog (real time, or a FakeClock in tests).
  // `connection` is attached at once; null: none yet (Attach one).
  CommandLoop(protocol::Connection* connection, RobotHardware hardware, Clock& link_clock,
              RobotOptions options);
  CommandLoop(protocol::Connection& connection, RobotHardware hardware, Clock& link_clock,
              RobotOptions options)
      : CommandLoop(&connection, std::move(hardware), link_clock, std::move(options)) {}
  ~CommandLoop();
  CommandLoop(const CommandLoop&) = delete;
  CommandLoop& operator=(const CommandLoop&) = delete;

  // A new connection to serve: it starts without a handshake. `hello` is one already read
  // from it (a takeover, see robot_host.h): answered at the first Step.
  void Attach(protocol::Connection& connection, std::optional<protocol::Hello> hello = {});
  // The connection is over: the session, the motion in progress and the replies not yet
  // acknowledged stay, for the next connection of the same session.
  void Detach();
  bool attached() const { return connection_ != nullptr; }
  // Called while a reply waits for its acknowledgement (the host watches its listener
  // meanwhile: a takeover must not wait for a send to a dead link to give up). It must not
  // call into the loop, but it may close the attached connection's stream.
  void SetWaitHook(std::function<void()> hook) { wait_hook_ = std::move(hook); }

  // One iteration: the handshake while none has succeeded, else at most one delivered
  // message handled, one step of the motion in progress, the watchdog checked, the replies
  // sent. An error means this connection is over (the peer went away, the link was lost);
  // the motion goes on (StepDetached) until the watchdog stops it.
  Status Step();
  // Without a connection (between two of them): one step of the motion and the watchdog.
  Status StepDetached();

  // Steps until Step fails; returns why.
  Status Run();

  bool handshaken() const { return handshaken_; }
  bool busy() const { return move_.active() || sweep_.active(); }
  bool watchdog_tripped() const { return watchdog_tripped_; }
  // The session of the last accepted Hello (0: none yet).
  std::uint32_t session_id() const { return session_id_; }
  // Whether `hello` passes check_hello (a takeover must prove the token too).
  bool Accepts(const protocol::Hello& hello) const;
  // How many times the watchdog has stopped the motors, and the last of them.
  int watchdog_stops() const { return watchdog_stops_; }
  const std::optional<WatchdogStop>& last_watchdog_stop() const { return last_watchdog_stop_; }
  // How many commands of `type` this loop has executed (tests: a duplicate is not).
  int executed(protocol::MessageType type) const;
  // Commands received again under a number already executed, and answered from memory.
  int repeats() const { return repeats_; }
  // Replies waiting for the server's acknowledgement.
  std::size_t unacknowledged() const { return outbox_.size(); }
  // The TACHO_REPORTs: how many were sent, and why the drive gave no counts (for the log).
  const TachoReporter& tacho() const { return tacho_; }

 private:
  // What the robot remembers of a command of this session (README "Sessions").
  struct CommandRecord {
    protocol::CommandId id = 0;
    protocol::MessageType type{};
    bool done = false;
    std::vector<protocol::Message> replies;
  };
  enum class Ending { kStop, kWatchdog, kSessionOver };

  Status TryHandshake();
  protocol::Message AnswerHello(const protocol::Hello& hello);
  Status Handle(const protocol::Message& message);
  Status Execute(const protocol::Message& message);
  Status HandleHello(const protocol::Hello& hello);
  Status HandleMoveTo(const protocol::MoveTo& move);
  Status HandleSweep(const protocol::SweepRequest& request);
  Status HandleStop(protocol::CommandId id);
  Status AdvanceMotion();
  // Ends a move or sweep in progress (motors stopped); its reply says how (a new session
  // drops it instead).
  Status EndMotion(Ending ending);
  Status ReplyMove();
  Status ReplySweep();
  Status ReplyPose(protocol::CommandId id);
  Status ReplyError(protocol::CommandId id, protocol::ErrorKind kind, std::string text);
  // Queues a reply (remembered with its command) and sends what is queued, unless the
  // server is silent (the watchdog tripped): then it waits until the server is heard.
  Status Reply(const protocol::Message& message);
  // Queues a reply (remembered with its command) without sending it.
  void Queue(const protocol::Message& message);
  Status Flush();
  Status CheckWatchdog();
  // Stops the motors for the watchdog and ends the motion (its reply held back).
  Status TripWatchdog(Duration silent, TimePoint silent_since, std::optional<TimePoint> braked_at);
  protocol::HelloAck MakeHelloAck() const;
  CommandRecord* FindRecord(protocol::CommandId id);
  // The busy hook: while the hardware blocks, the server's link is read without waiting
  // (ACKs sent, heartbeats answered and sent, retransmissions), its sign of life noted for
  // the watchdog, and any command that arrives queued for the next Step. It never touches
  // the hardware (the hardware is mid-exchange) and never re-enters itself.
  void ServeLinkWhileBusy();
  // While a reply waits for its acknowledgement: the motion goes on, the watchdog watches.
  void KeepMoving();
  // Notes a valid frame from the server, if one came since the last look.
  void NoteHeard();
  // Sends BATTERY_REPORT when one is due.
  Status MaybeReportBattery();

  protocol::Connection* connection_ = nullptr;
  Drive& drive_;
  Clock& robot_clock_;
  std::function<Status()> keep_alive_;
  Clock& clock_;
  RobotOptions options_;
  SonarReader reader_;
  MoveExecutor move_;
  SweepExecutor sweep_;
  TachoReporter tacho_;
  // This connection.
  bool handshaken_ = false;
  std::optional<protocol::Hello> pending_hello_;
  std::uint64_t frames_seen_ = 0;
  TimePoint opened_at_;
  // Commands delivered while the hardware was busy, handled one a Step in arrival order.
  std::deque<protocol::Message> inbox_;
  // A link failure met while the hardware was busy, returned by the next Step.
  std::optional<Error> busy_link_error_;
  bool serving_link_ = false;
  bool flushing_ = false;
  bool keeping_moving_ = false;
  // The session, across connections.
  std::uint32_t session_id_ = 0;
  std::deque<CommandRecord> recent_;
  protocol::CommandId motion_command_ = 0;
  std::deque<protocol::Message> outbox_;
  bool watchdog_tripped_ = false;
  int watchdog_stops_ = 0;
  int repeats_ = 0;
  std::optional<WatchdogStop> last_watchdog_stop_;
  // The period ran out inside a step and hardware.brake_now braked the motors: the trip
  // the step's end owes, timed from the silence it ended.
  struct EarlyBrake {
    Duration silent;
    TimePoint silent_since, braked_at;
  };
  std::optional<EarlyBrake> early_brake_;
  TimePoint last_heard_;
  TimePoint last_keep_alive_;
  std::array<int, 256> executed_{};
  std::function<void(std::function<void()>)> set_busy_hook_;
  std::function<Result<int>()> battery_mv_;
  std::function<Status()> brake_now_;
  std::function<void()> wait_hook_;
  TimePoint next_battery_report_;
};

}  // namespace nxtmap::robot
