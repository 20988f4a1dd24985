// nxtmap-robot: the robot client. Waits for (--listen) or opens (--connect) the server's
// link and runs the command loop on it with a simulated robot (--driver sim) or a LEGO NXT
// driven by direct commands (--driver nxt), one connection after another, keeping the
// odometry across them. Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 stopped by
// SIGINT or SIGTERM (its normal end); 2 bad command line, config or world; 3 the server
// (--connect) or the NXT brick could not be reached; 5 serving failed.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/clock.h"
#include "common/config.h"
#include "common/exit_codes.h"
#include "protocol/token_file.h"
#include "protocol/transport/endpoint_uri.h"
#include "robot-client/app/link_sources.h"
#include "robot-client/app/robot_config.h"
#include "robot-client/app/robot_drivers.h"
#include "robot-client/app/robot_host.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnSignal(int /*signal*/) { g_stop.store(true); }

int FailWith(int exit_code, const std::string& what) {
  std::cerr << "nxtmap-robot: " << what << "\n";
  return exit_code;
}

int Fail(const std::string& what) { return FailWith(nxtmap::exit_code::kBadInput, what); }

// --listen's forms as a tcp-listen:// URI: PORT, :PORT and tcp://:PORT listen on 127.0.0.1
// (this machine only); tcp://HOST:PORT and tcp-listen://HOST:PORT on HOST. Unlike a
// client's, the port may be 0.
std::string ListenUri(const std::string& given) {
  const std::string tcp = "tcp://", listen = "tcp-listen://";
  std::string rest = given;
  if (rest.rfind(tcp, 0) == 0) {
    rest = rest.substr(tcp.size());
  } else if (rest.rfind(listen, 0) == 0) {
    rest = rest.substr(listen.size());
  } else if (rest.find("://") != std::string::npos) {
    return given;  // another scheme: the parser names it
  }
  if (!rest.empty() && rest.find_first_not_of("0123456789") == std::string::npos) rest = ":" + rest;
  if (!rest.empty() && rest[0] == ':') rest = "127.0.0.1" + rest;
  return listen + rest;
}

bool IsLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nxtmap;
  CLI::App app{
      "nxtmap-robot: the nxtmap robot client. Takes the server's commands over the nxtmap "
      "link and drives a simulated robot or a LEGO NXT (stock firmware, direct commands).\n\n" +
      exit_code::ExitCodesHelp(
          {{"0", "stopped by SIGINT or SIGTERM: the robot's normal end (the motors stopped)"},
           {"2", "bad command line, config (--config) or world"},
           {"3", "the server (--connect) or the NXT brick (--nxt) could not be reached"},
           {"5", "serving failed (the link source broke), or the truth log could not be written"}})};
  std::string listen_uri, connect_uri, config_path;
  robot::DriverOptions driver;
  robot::HostOptions host;
  double stop_distance_m = host.robot.move.stop_distance_m;
  int watchdog_ms = static_cast<int>(host.robot.watchdog.count());
  int handshake_ms = static_cast<int>(host.robot.handshake_deadline.count());
  bool bench = false;

  auto* listen = app.add_option(
      "--listen", listen_uri,
      "wait for the server on this TCP endpoint: PORT or tcp://:PORT listens on 127.0.0.1 "
      "only (this machine), tcp://HOST:PORT on that address (a warning unless it is loopback: "
      "anyone who reaches it can drive the robot; give --token-file); port 0: any free port, "
      "printed");
  auto* connect = app.add_option("--connect", connect_uri,
                                 "open this endpoint to the server: serial:///dev/ttyX?baud=N, "
                                 "rfcomm://AA:BB:CC:DD:EE:FF/CH or tcp://HOST:PORT");
  listen->excludes(connect);
  connect->excludes(listen);
  app.add_option("--driver", driver.driver, "the robot: sim (simulated) or nxt (LEGO NXT)")
      ->check(CLI::IsMember({"sim", "nxt"}))
      ->capture_default_str();
  app.add_option("--world", driver.world,
                 "sim: a world file or a built-in arena (" + robot::BuiltInArenaList() + ")")
      ->capture_default_str();
  app.add_option("--seed", driver.seed, "sim: seed of the motion and sonar noise")
      ->capture_default_str();
  auto* realtime = app.add_flag("--realtime", driver.realtime,
                                "sim: motions take real time (default: as fast as possible)");
  app.add_option("--speed", driver.speed,
                 "sim: robot time runs this many times real time (default: as fast as possible)")
      ->check(CLI::PositiveNumber)
      ->excludes(realtime);
  app.add_option("--config", config_path,
                 "sim: the simulated robot's options (noise, speeds, sonar) from this YAML "
                 "file's `sim` section, the server's config file format (its other sections "
                 "are not read; with --driver nxt the file is checked but unused)");
  app.add_option("--truth-log", driver.truth_log,
                 "sim: write the truth log (time, true pose, odometry pose) as CSV here on exit");
  app.add_option("--nxt", driver.nxt_uri,
                 "nxt: the byte stream to the brick, e.g. serial:///dev/rfcomm0, "
                 "rfcomm://00:16:53:AA:BB:CC/1, or a virtual brick's pty or tcp:// port");
  app.add_option("--left-motor", driver.left_motor, "nxt: output port of the left wheel (A, B, C)")
      ->check(CLI::IsMember({"A", "B", "C"}))
      ->capture_default_str();
  app.add_option("--right-motor", driver.right_motor,
                 "nxt: output port of the right wheel (A, B, C)")
      ->check(CLI::IsMember({"A", "B", "C"}))
      ->capture_default_str();
  app.add_option("--sonar-port", driver.sonar_port,
                 "nxt: input port of the ultrasonic sensor (1..4)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  app.add_option("--wheel-diameter-m", driver.wheel_diameter_m, "nxt: wheel diameter (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--track-width-m", driver.track_width_m,
                 "nxt: distance between the wheels' contact points (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--name", host.robot.name, "the robot's name sent to the server (<= 16 bytes)")
      ->capture_default_str();
  app.add_option("--stop-distance-m", stop_distance_m,
                 "stop a move short of an obstacle closer than this to the sonar (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--watchdog-ms", watchdog_ms,
                 "stop the motors when the server has been silent this long (ms)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--handshake-timeout-ms", handshake_ms,
                 "with --listen: drop a connection that has not sent a valid HELLO this long "
                 "after it was accepted, so a silent client cannot hold the robot (ms; 0: "
                 "never). A --connect link is the robot's own and waits for its server")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  int pings = host.robot.sonar.filter.pings;
  app.add_option("--pings", pings, "sonar pings per filtered reading (seed 4.1: several)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  std::string agreeing = "auto";
  app.add_option("--agreeing-pings", agreeing,
                 "end a reading early once this many first pings agree (0: never; auto: 3 "
                 "with --driver nxt, where each ping is a Bluetooth round trip, 0 with sim)")
      ->capture_default_str();
  std::string predict = "auto";
  app.add_option("--predict-stop", predict,
                 "brake for an obstacle early by the range's closing per check (auto: on "
                 "with --driver nxt, off with sim)")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  std::string token_file;
  app.add_option("--token-file", token_file,
                 "accept only a server that proves this file's token in its HELLO, and prove it "
                 "back (protocol/README.md, \"Shared token\"); give the server the same file");
  app.add_flag("--bench", bench,
               "a robot on a bench: refuse moves and sweeps (capabilities: cannot move)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(std::string(e.what()) + "\n(see nxtmap-robot --help)");
  }

  if (listen_uri.empty() && connect_uri.empty()) {
    return Fail("give --listen PORT (or tcp://HOST:PORT) or --connect URI (see --help)");
  }
  if (!config_path.empty()) {
    try {
      driver.sim = robot::LoadRobotConfigFile(config_path);
    } catch (const ConfigError& e) {
      return Fail(e.what());
    }
  }
  host.robot.move.stop_distance_m = stop_distance_m;
  host.robot.watchdog = std::chrono::milliseconds(watchdog_ms);
  // A link the robot opened itself (a serial line, RFCOMM) waits for a server that may come
  // much later; closing it to reopen could lose that server's HELLO.
  host.robot.handshake_deadline =
      std::chrono::milliseconds(listen_uri.empty() ? 0 : handshake_ms);
  host.robot.capabilities.can_move = !bench;
  if (!token_file.empty()) {
    Result<protocol::TokenKey> key = protocol::ReadTokenFile(token_file);
    if (!key) return Fail(key.error().message);
    host.robot.check_hello =
        [key = *key](const protocol::Hello& hello) -> std::optional<protocol::ErrorMessage> {
      if (hello.proof == protocol::HelloProof(key, hello.nonce, hello.session_id)) {
        return std::nullopt;
      }
      return protocol::ErrorMessage{protocol::ErrorKind::kNotAuthorised,
                                    hello.proof == 0 ? "no token proof in HELLO"
                                                     : "wrong token proof in HELLO"};
    };
    host.robot.ack_proof = [key = *key](const protocol::Hello& hello) {
      return protocol::AckProof(key, hello.nonce, hello.session_id);
    };
  }
  // The simulator answers at once: with no link latency to make up for, predicting the
  // stop from noisy range deltas would only add false stops (move_executor.h), and a ping
  // costs nothing, so every reading takes all its pings as the seed's did.
  const bool slow_link = driver.driver != "sim";
  host.robot.move.predict_stop = predict == "auto" ? slow_link : predict == "on";
  host.robot.sonar.filter.pings = pings;
  if (agreeing == "auto") {
    host.robot.sonar.filter.agreeing_pings = slow_link && pings >= 3 ? 3 : 0;
  } else {
    try {
      std::size_t used = 0;
      host.robot.sonar.filter.agreeing_pings = std::stoi(agreeing, &used);
      if (used != agreeing.size()) throw std::invalid_argument(agreeing);
    } catch (const std::exception&) {
      return Fail("--agreeing-pings: expected auto or a number, got '" + agreeing + "'");
    }
    const int k = host.robot.sonar.filter.agreeing_pings;
    if (k != 0 && (k < 2 || k > pings)) {
      return Fail("--agreeing-pings must be 0 or from 2 to --pings (" + std::to_string(pings) +
                  "), got " + agreeing);
    }
  }

  Result<std::unique_ptr<robot::RobotDriver>> made = robot::MakeDriver(driver);
  if (!made) {
    // Opening the brick failed (not an option of it): the NXT could not be reached.
    const bool unreachable =
        driver.driver == "nxt" && made.error().code != ErrorCode::kInvalidArgument;
    return FailWith(unreachable ? exit_code::kUnreachable : exit_code::kBadInput,
                    made.error().ToString());
  }
  robot::RobotDriver& parts = **made;
  parts.Describe(host.robot.capabilities);
  if (Status valid = robot::Validate(host.robot); !valid) return Fail(valid.error().message);

  SteadyClock link_clock;
  std::unique_ptr<robot::LinkSource> source;
  if (!listen_uri.empty()) {
    Result<transport::EndpointUri> uri = transport::ParseEndpointUri(ListenUri(listen_uri));
    if (!uri) return Fail("--listen: " + uri.error().message);
    if (!IsLoopback(uri->host)) {
      std::cout << "nxtmap-robot: warning: listening on " << uri->host
                << ", not loopback: anyone who can reach this port can drive the robot"
                << (token_file.empty() ? "; give --token-file so that only your server can"
                                       : " (a server must prove the --token-file token)")
                << std::endl;
    }
    Result<std::unique_ptr<robot::ListenSource>> bound = robot::ListenSource::Bind(*uri);
    if (!bound) return Fail("--listen " + listen_uri + ": " + bound.error().ToString());
    std::cout << "nxtmap-robot: listening on " << (*bound)->Describe() << " port "
              << (*bound)->port() << std::endl;
    source = std::move(bound).value();
  } else {
    Result<transport::EndpointUri> uri = transport::ParseEndpointUri(connect_uri);
    if (!uri) return Fail("--connect: " + uri.error().message);
    auto opener = std::make_unique<robot::OpenSource>(*uri, link_clock, host.reopen_delay);
    if (Status opened = opener->OpenFirst(std::chrono::seconds(5)); !opened) {
      return FailWith(exit_code::kUnreachable,
                      "--connect " + connect_uri + ": " + opened.error().ToString());
    }
    std::cout << "nxtmap-robot: connected to " << opener->Describe() << std::endl;
    source = std::move(opener);
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  auto log = [](const std::string& line) { std::cout << "nxtmap-robot: " << line << std::endl; };
  Status served = robot::ServeConnections(*source, parts.hardware(), link_clock, host, g_stop, log);
  if (Status finished = parts.Finish(); !finished) {
    return FailWith(exit_code::kFailed, finished.error().ToString());
  }
  if (!served) return FailWith(exit_code::kFailed, served.error().ToString());
  return exit_code::kOk;
}
