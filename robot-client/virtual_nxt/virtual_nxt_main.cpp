// nxtmap-virtual-nxt: a virtual LEGO NXT brick (virtual_brick.h) standalone, so that any
// direct-command client can be tried against it. It serves Bluetooth-framed direct
// commands (docs/nxt.md §1.1) on a pseudo-terminal, as a /dev/rfcommN would carry them, and
// prints the device path; or on a TCP port (the same frames), printing the port. Its
// motors move a simulated robot in a world and its ultrasonic sensor measures that world.
// Latency is brick time per telegram in both clock modes. --clock real defaults to a
// Bluetooth link's (docs/nxt.md §1.8): 60 ms a telegram and 30 ms more for one that wants a
// reply. --clock fast keeps 10 ms and no extra for a reply: there brick time passes only
// with the telegrams, so their cost sets the brick's pace against the client's real time,
// and at 10 + 30 ms an eagerly polling client (nxtmap-robot) sees the brick run faster than
// real time (the conformance suite's watchdog check then has no motion left to stop).
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 stopped by SIGINT or SIGTERM (its
// normal end); 2 bad command line or world, or a --tcp port that cannot be bound; 5 the
// pseudo-terminal could not be opened, or serving failed.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

#include "common/clock.h"
#include "common/exit_codes.h"
#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/arenas.h"
#include "protocol/transport/tcp_listener.h"
#include "robot-client/virtual_nxt/pseudo_terminal.h"
#include "robot-client/virtual_nxt/virtual_brick.h"
#include "robot-client/virtual_nxt/virtual_brick_server.h"
#include "robot-client/sim/sim_robot.h"
#include "common/world/world.h"

namespace {

using namespace nxtmap;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int /*signal*/) { g_stop.store(true); }

constexpr auto kAcceptPoll = std::chrono::milliseconds(200);
// --telegram-ms and --reply-penalty-ms by --clock (see the header comment).
constexpr int kFastTelegramMs = 10;
constexpr int kFastReplyPenaltyMs = 0;
constexpr int kRealTelegramMs = 60;
constexpr int kRealReplyPenaltyMs = 30;

int FailWith(int exit_code, const std::string& what) {
  std::cerr << "nxtmap-virtual-nxt: " << what << "\n";
  return exit_code;
}

int Fail(const std::string& what) { return FailWith(exit_code::kBadInput, what); }

std::uint8_t MotorPort(const std::string& letter) {
  return static_cast<std::uint8_t>(letter[0] - 'A');
}

// A ValidateVirtualBrickOptions message in terms of the flags that set the option.
std::string FlagMessage(const std::string& why) {
  if (why == "left_port and right_port must differ") {
    return "--left-motor and --right-motor must differ";
  }
  static const std::pair<const char*, const char*> kFlags[] = {
      {"i2c_error_rate", "--i2c-error-rate"}, {"i2c_pending_rate", "--i2c-pending-rate"},
      {"name", "--name"}};
  for (const auto& [option, flag] : kFlags) {
    if (why.rfind(std::string(option) + " ", 0) == 0) return flag + why.substr(std::strlen(option));
  }
  return why;
}

std::string ArenaList() {
  std::string names;
  for (const auto& n : world::BuiltInArenaNames()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

// Serves one client after another on the listener until a signal.
Status ServeTcp(nxt::VirtualBrick& brick, transport::TcpListener& listener) {
  while (!g_stop.load()) {
    auto client = listener.Accept(kAcceptPoll);
    if (!client) {
      if (client.error().code == ErrorCode::kTimeout) continue;
      return client.error();
    }
    std::cerr << "nxtmap-virtual-nxt: client " << (*client)->Describe() << " connected\n";
    Status served = nxt::ServeVirtualBrick(brick, **client, g_stop);
    std::cerr << "nxtmap-virtual-nxt: client " << (*client)->Describe() << " left"
              << (served ? std::string() : ": " + served.error().ToString()) << "\n";
  }
  return Status::Ok();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "nxtmap-virtual-nxt: a virtual LEGO NXT brick answering direct commands (stock "
      "firmware behaviour) with Bluetooth framing, on a pseudo-terminal (default; prints its "
      "device path) or a TCP port (prints the port). Its motors drive a simulated robot in a "
      "world; its ultrasonic sensor measures that world.\n\n" +
      exit_code::ExitCodesHelp(
          {{"0", "stopped by SIGINT or SIGTERM: the brick's normal end"},
           {"2", "bad command line or world, or a --tcp port that cannot be bound"},
           {"5", "the pseudo-terminal could not be opened, or serving it failed"}})};
  std::string world_spec = "default";
  std::uint64_t seed = 1;
  int tcp_port = -1;
  std::string host = "127.0.0.1";
  std::string clock_kind = "fast";
  int telegram_ms = kFastTelegramMs;
  int reply_penalty_ms = kFastReplyPenaltyMs;
  std::string left_motor = "B";
  std::string right_motor = "C";
  int sonar_port = 4;
  nxt::VirtualBrickOptions options;
  sim::SimRobotOptions body;
  int battery_mv = options.battery_millivolts;

  app.add_option("--world", world_spec,
                 "a world file or a built-in arena (" + ArenaList() + ")")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the motion and sonar noise")->capture_default_str();
  app.add_option("--tcp", tcp_port,
                 "serve on this TCP port instead of a pseudo-terminal (0: any free port, "
                 "printed)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", host, "with --tcp: the address to listen on")->capture_default_str();
  app.add_option("--clock", clock_kind,
                 "fast: brick time passes only by the telegrams' latency (--telegram-ms, "
                 "--reply-penalty-ms), as fast as the client; real: brick time is real time")
      ->check(CLI::IsMember({"fast", "real"}))
      ->capture_default_str();
  CLI::Option* telegram_flag =
      app.add_option("--telegram-ms", telegram_ms,
                     "brick time each telegram takes before it is handled, the link's latency "
                     "(default 10 with --clock fast; 60, a Bluetooth link's, with --clock "
                     "real, a real delay)")
          ->check(CLI::Range(0, 1000));
  CLI::Option* penalty_flag =
      app.add_option("--reply-penalty-ms", reply_penalty_ms,
                     "brick time a telegram that wants a reply (type 0x00/0x01) costs on top, "
                     "the Bluecore's switch from receiving to transmitting (default 0 with "
                     "--clock fast, 30 with --clock real)")
          ->check(CLI::Range(0, 1000));
  app.add_option("--left-motor", left_motor, "output port of the left wheel (A, B, C)")
      ->check(CLI::IsMember({"A", "B", "C"}))
      ->capture_default_str();
  app.add_option("--right-motor", right_motor, "output port of the right wheel (A, B, C)")
      ->check(CLI::IsMember({"A", "B", "C"}))
      ->capture_default_str();
  app.add_option("--sonar-port", sonar_port, "input port of the ultrasonic sensor (1..4)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  app.add_option("--wheel-diameter-m", options.wheel_diameter_m, "wheel diameter (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--track-width-m", options.track_width_m,
                 "distance between the wheels' contact points (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--robot-radius-m", body.radius_m, "the robot's footprint as a disc (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-speed-dps", options.motor.max_speed_deg_per_s,
                 "wheel speed at power 100 (degrees per second)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--battery-mv", battery_mv, "what GETBATTERYLEVEL answers (mV)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--name", options.name, "the brick's name in GETDEVICEINFO (<= 14 characters)")
      ->capture_default_str();
  // Checked by ValidateVirtualBrickOptions rather than CLI11, so the message is the brick's.
  app.add_option("--i2c-error-rate", options.i2c_error_rate,
                 "probability (0-1) that an LSWRITE answers 0xE0 or an LSGETSTATUS/LSREAD "
                 "0xDD (a failed I2C transaction)")
      ->capture_default_str();
  app.add_option("--i2c-pending-rate", options.i2c_pending_rate,
                 "probability (0-1) that an LSGETSTATUS/LSREAD answers 0x20 (pending) once more")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(std::string(e.what()) + "\n(see nxtmap-virtual-nxt --help)");
  }

  options.left_port = MotorPort(left_motor);
  options.right_port = MotorPort(right_motor);
  options.sonar_port = static_cast<std::uint8_t>(sonar_port - 1);
  options.battery_millivolts = static_cast<std::uint16_t>(battery_mv);
  if (clock_kind == "real") {
    if (telegram_flag->count() == 0) telegram_ms = kRealTelegramMs;
    if (penalty_flag->count() == 0) reply_penalty_ms = kRealReplyPenaltyMs;
  }
  options.telegram_duration = std::chrono::milliseconds(telegram_ms);
  options.reply_penalty = std::chrono::milliseconds(reply_penalty_ms);
  if (Status valid = nxt::ValidateVirtualBrickOptions(options); !valid.ok()) {
    return Fail(FlagMessage(valid.error().message));
  }

  auto world = world::LoadWorld(world_spec);
  if (!world) return Fail("--world " + world_spec + ": " + world.error().ToString());
  if (Status clear = sim::CheckStartClear(*world, body.radius_m); !clear) {
    return Fail("--world " + world_spec + ": " + clear.error().message);
  }
  Rng body_rng(seed);
  Rng sonar_rng(seed ^ 0x5EED50AA7ULL);
  sim::SimRobot robot(*world, body, body_rng);
  FakeClock fast_clock;
  SteadyClock real_clock;
  Clock& clock = clock_kind == "real" ? static_cast<Clock&>(real_clock) : fast_clock;
  nxt::VirtualBrick brick(robot, clock, sonar_rng, options);

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Status served;
  if (tcp_port >= 0) {
    auto listener = transport::TcpListener::Bind(host, static_cast<std::uint16_t>(tcp_port));
    if (!listener) return Fail("--tcp " + std::to_string(tcp_port) + ": " + listener.error().ToString());
    std::cout << (*listener)->LocalPort() << std::endl;
    std::cerr << "nxtmap-virtual-nxt: world '" << world->name << "', serving on "
              << (*listener)->Describe() << "\n";
    served = ServeTcp(brick, **listener);
  } else {
    auto pty = nxt::PseudoTerminal::Open();
    if (!pty) return FailWith(exit_code::kFailed, pty.error().ToString());
    std::cout << (*pty)->slave_path() << std::endl;
    std::cerr << "nxtmap-virtual-nxt: world '" << world->name << "', serving on "
              << (*pty)->slave_path() << " (open it as serial://" << (*pty)->slave_path()
              << ")\n";
    served = nxt::ServeVirtualBrick(brick, (*pty)->master(), g_stop);
  }
  if (!served) return FailWith(exit_code::kFailed, served.error().ToString());
  return exit_code::kOk;
}
