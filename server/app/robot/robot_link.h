#pragma once
// The robot at the end of a link that may drop (a Bluetooth link out of range, a robot
// restarted): a Robot that owns the byte stream, the Connection and the ProtocolRobot, logs
// every frame (session_log.h), and, when a command fails because the link is gone
// (kDisconnected, kTimeout, kIo), opens the endpoint again and handshakes, backing off
// between attempts for up to `reconnect_for`, then sends the command again under its own
// command number (protocol/README.md "Sessions and reconnects"): every HELLO of a session
// carries its session id, so the robot recognises the command, never executes it twice, and
// answers it from memory or when it is done. A link that drops again is reopened again, each
// outage with its own `reconnect_for`; only when no new link comes within it is the link
// lost for good and the error returned.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "protocol/connection.h"
#include "protocol/hello_proof.h"
#include "server/app/robot/protocol_robot.h"
#include "server/app/formats/session_log.h"

namespace nxtmap::app {

// Under this the NXT's six AA cells are nearly flat: motors slow down and the brick may
// reset (LEGO's low-battery warning sits about here).
inline constexpr double kLowBatteryV = 6.5;

// What the link itself says about its connection as it changes, for a front end that must
// show the truth at every moment: the connection's own state (connecting, connected, stale,
// lost: protocol::Connection::SetStateHandler), a lost link being reopened (with the time
// left before it is given up), a new link up again, a link lost for good.
struct LinkChange {
  enum class Kind { kState, kReconnecting, kReconnected, kLostForGood };
  Kind kind = Kind::kReconnecting;
  Duration left{};  // kReconnecting: the reconnect time still left
  protocol::LinkState state = protocol::LinkState::kConnecting;  // kState: the new state
};

struct RobotLinkOptions {
  Duration connect_timeout = std::chrono::seconds(5);  // one open plus handshake
  Duration reconnect_for = std::chrono::seconds(30);   // 0: a lost link is lost for good
  ProtocolRobotOptions robot;
  // The shared token (protocol/README.md "Shared token"): HELLO carries its proof, and a
  // HELLO_ACK without the robot's proof is refused. None: proofs 0.
  std::optional<protocol::TokenKey> token;
  // Optional, called on the link's thread as the link changes (LinkChange).
  std::function<void(const LinkChange&)> on_change;
};

class RobotLink final : public Robot {
 public:
  using Opener = std::function<Result<std::unique_ptr<ByteStream>>(Duration timeout)>;
  using Info = std::function<void(const std::string&)>;

  // Opens the first link and handshakes; an error names what failed. `log`, `clock` and
  // `stop` must outlive the link.
  static Result<std::unique_ptr<RobotLink>> Connect(Opener open, RobotLinkOptions options,
                                                    SessionLogWriter& log, Clock& clock,
                                                    const std::atomic<bool>* stop, Info info);

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;
  // Stops the motors (no reconnect).
  Result<Pose2> Stop();

  const protocol::HelloAck& hello() const { return hello_; }
  // The statistics of every connection of the session, summed (the smoothed RTT is the
  // last connection's).
  protocol::LinkStats stats() const;
  std::uint32_t session_id() const { return session_id_; }
  int reconnects() const { return reconnects_; }
  // The robot's last BATTERY_REPORT in volts; nullopt before the first (or a 1.0 robot).
  std::optional<double> battery_v() const { return battery_v_; }
  // The robot's last TACHO_REPORT: its wheels' rotation counts in degrees; nullopt before
  // the first (a robot of minor 1 or a drive without counts sends none).
  std::optional<protocol::TachoReport> tacho() const { return tacho_; }
  // For a watcher between commands (the GUI, while idle or paused): keeps the link alive
  // (protocol::Connection::Poll: heartbeats, acknowledgements) and reports its state and
  // endpoint. No reconnect here: a dropped link is reopened by the next command.
  Status Poll();
  protocol::LinkState state() const {
    return connection_ ? connection_->state() : protocol::LinkState::kLost;
  }
  std::string endpoint() const { return stream_ ? stream_->Describe() : std::string(); }
  // While off, no frame goes into the session log: a check of the robot before its session
  // (a front end's "ping the sonar") is not one of the session's commands, which a replay
  // must meet exactly as logged. On by default.
  void SetLogging(bool on);

 private:
  RobotLink(Opener open, RobotLinkOptions options, SessionLogWriter& log, Clock& clock,
            const std::atomic<bool>* stop, Info info);
  // Opens the endpoint and handshakes, both within `timeout`.
  Status Open(Duration timeout);
  // Runs `call`; on a lost link reconnects and runs it again (see above).
  template <typename R, typename F>
  R WithReconnect(F call);

  Opener open_;
  RobotLinkOptions options_;
  SessionLogWriter& log_;
  Clock& clock_;
  const std::atomic<bool>* stop_;
  Info info_;
  std::unique_ptr<ByteStream> stream_;
  std::unique_ptr<protocol::Connection> connection_;
  std::unique_ptr<ProtocolRobot> robot_;
  protocol::HelloAck hello_;
  // The connections before the current one, summed.
  protocol::LinkStats past_stats_;
  std::uint32_t session_id_ = 0;
  int reconnects_ = 0;
  std::optional<double> battery_v_;
  std::optional<protocol::TachoReport> tacho_;
  bool logging_ = true;
  // A status report from the robot: the battery, logged, with a warning when it is low;
  // the wheels' counts, kept (not logged: one comes after every move and sweep).
  void NoteStatus(const protocol::Message& message);
};

}  // namespace nxtmap::app
