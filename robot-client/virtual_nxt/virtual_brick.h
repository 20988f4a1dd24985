#pragma once
// A virtual LEGO NXT brick: the brick's side of the direct-command protocol (docs/nxt.md §1),
// answering as the stock firmware does (reply layouts padded to their full length, the
// same error statuses), backed by the simulated world. Its two drive motors turn wheels
// over simulated time and move a sim::SimRobot (true pose, motion noise, contact stop;
// the wheels stall at a contact, so the tacho counts stop too); its ultrasonic sensor's
// I2C reads return sim::SimulatePing from the body's true pose, in cm.
//
// Time comes from `clock`: each telegram first costs `telegram_duration` on it (a
// FakeClock: a fast simulation in which the link's latency is the only time that passes;
// a SteadyClock: real time, the latency a real delay), then the world is advanced to
// clock.Now() and the telegram handled; one that wants a reply then costs `reply_penalty`
// more before the reply goes out (the Bluecore's switch to transmitting, docs/nxt.md
// §1.8). Low-speed (I2C) commands fail at random at `i2c_error_rate` and answer pending
// at `i2c_pending_rate`, drawn from `rng`. Thread-safe: the serving thread calls Handle()
// while a test injects faults or reads the true pose.
//
// Answered: SETOUTPUTSTATE, GETOUTPUTSTATE, RESETMOTORPOSITION, SETINPUTMODE,
// GETINPUTVALUES, LSWRITE, LSGETSTATUS, LSREAD, GETBATTERYLEVEL, KEEPALIVE, PLAYTONE,
// STOPSOUNDPLAYBACK, GETCURRENTPROGRAMNAME (no program: 0xEC) and the system commands
// GETFIRMWAREVERSION and GETDEVICEINFO. Any other opcode: status 0xBE, no payload.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/result.h"
#include "common/rng.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/replies.h"
#include "robot-client/virtual_nxt/virtual_input_port.h"
#include "robot-client/virtual_nxt/virtual_motor.h"
#include "robot-client/virtual_nxt/virtual_ultrasonic.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/sim_sonar.h"

namespace nxtmap::nxt {

struct VirtualBrickOptions {
  // The drive: which motors turn which wheel, and the wheel geometry (match the driver's
  // NxtDriveConfig).
  std::uint8_t left_port = kOutputPortB;
  std::uint8_t right_port = kOutputPortC;
  double wheel_diameter_m = 0.056;
  double track_width_m = 0.12;
  VirtualMotorOptions motor;
  // The ultrasonic sensor: its input port and its pose on the body (identity: at the
  // centre, looking forward).
  std::uint8_t sonar_port = 3;
  Pose2 sonar_mount;
  sim::SimSonarOptions sonar;
  VirtualUltrasonicOptions ultrasonic;
  // Brick time each telegram takes before it is handled (see the header comment): a
  // Bluetooth link's latency, docs/nxt.md §1.8 budgeting about 60 ms per request/reply.
  Duration telegram_duration = std::chrono::milliseconds(60);
  // Brick time a telegram that wants a reply (type 0x00 or 0x01) costs on top: the
  // Bluecore's ~30 ms from receiving to transmitting (docs/nxt.md §1.8). 0x80/0x81 do not.
  Duration reply_penalty = std::chrono::milliseconds(30);
  // Injected I2C faults, each in [0, 1] (0: none; nothing is drawn then). With probability
  // i2c_error_rate an LSWRITE answers 0xE0 (not started) and an LSGETSTATUS or LSREAD 0xDD
  // (the transaction failed); with probability i2c_pending_rate an LSGETSTATUS or LSREAD
  // answers 0x20 once more (virtual_input_port.h I2cFault; statuses docs/nxt.md §1.3-1.4).
  double i2c_error_rate = 0.0;
  double i2c_pending_rate = 0.0;
  // The brick's own answers.
  std::uint16_t battery_millivolts = 8100;
  std::uint32_t sleep_timeout_ms = 600000;  // 10 minutes
  FirmwareVersion firmware{124, 1, 31, 1};  // protocol 1.124, firmware 1.31
  std::string name = "NXT";
  std::array<std::uint8_t, kBluetoothAddressBytes> bluetooth_address{0x00, 0x16, 0x53,
                                                                     0x0A, 0x0B, 0x0C, 0x00};
  std::uint32_t free_flash_bytes = 40960;
};

// Ok when usable, else kInvalidArgument saying what is wrong.
Status ValidateVirtualBrickOptions(const VirtualBrickOptions& options);

class VirtualBrick {
 public:
  // `robot`, `clock` and `rng` (the sonar's draws) must outlive the brick; the brick is
  // their only user while it lives. Aborts on invalid options (validate them at the edge).
  VirtualBrick(sim::SimRobot& robot, Clock& clock, Rng& rng, VirtualBrickOptions options = {});

  // Handles one telegram (without the Bluetooth length): the reply telegram, or nullopt
  // when none is due (a no-reply command, a reply telegram, an unusable one, or while
  // silent).
  std::optional<std::vector<std::uint8_t>> Handle(std::span<const std::uint8_t> telegram);

  // Fault injection for tests. The next `count` requests with `opcode` are answered with
  // `status` (the reply padded to its full length) and not carried out; with
  // kStatusPending on LSGETSTATUS or LSREAD that is "pending N times". Counted before any
  // random I2C fault is drawn.
  void InjectStatus(std::uint8_t opcode, std::uint8_t status, int count = 1);
  // A silent brick takes every telegram and answers none (a brick that stopped answering).
  void SetSilent(bool silent);

  // What the brick has seen and done.
  int RequestCount(std::uint8_t opcode) const;
  Pose2 TruePose() const;
  OutputState MotorState(std::uint8_t port) const;
  bool in_contact() const;

 private:
  struct Injected {
    std::uint8_t status = 0;
    int remaining = 0;
  };
  std::vector<std::uint8_t> Dispatch(std::uint8_t opcode, std::span<const std::uint8_t> params,
                                     bool system);
  void AdvanceTo(TimePoint now);
  void StepWorld(double dt_s);
  std::vector<std::uint8_t> MeasureCm();
  I2cFault DrawI2cFault(std::uint8_t opcode);

  mutable std::mutex mutex_;
  sim::SimRobot& robot_;
  Clock& clock_;
  Rng& rng_;
  VirtualBrickOptions options_;
  std::array<VirtualMotor, kOutputPortCount> motors_;
  std::unique_ptr<VirtualUltrasonic> ultrasonic_;
  std::vector<VirtualInputPort> inputs_;
  TimePoint world_time_;
  bool new_motion_ = true;
  bool silent_ = false;
  std::map<std::uint8_t, Injected> injected_;
  std::map<std::uint8_t, int> request_counts_;
};

}  // namespace nxtmap::nxt
