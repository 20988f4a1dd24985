// nxtmap-conformance: the protocol conformance suite for robot clients. Connects to a robot
// endpoint, plays the server's part, and checks each requirement of protocol/README.md in
// turn, one line each, then "N passed, N failed". Exit status 0 only when nothing failed.

#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/clock.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"
#include "protocol/conformance/conformance.h"

int main(int argc, char** argv) {
  using namespace nxtmap;
  CLI::App app{
      "nxtmap-conformance: checks a robot client against the nxtmap link protocol "
      "(protocol/README.md), playing the server's part. Start the robot first; the suite "
      "needs a fresh connection."};
  std::string robot_uri;
  conformance::ConformanceOptions options;
  int timeout_ms = static_cast<int>(options.reply_timeout.count());
  int motion_timeout_ms = static_cast<int>(options.motion_timeout.count());
  int watchdog_ms = static_cast<int>(options.watchdog.count());
  app.add_option("--robot", robot_uri,
                 "the robot's endpoint: tcp://HOST:PORT, serial:///dev/ttyX?baud=N, "
                 "rfcomm://AA:BB:CC:DD:EE:FF/CH")
      ->required();
  app.add_flag("--bench", options.bench,
               "the robot is on a bench: skip the requirements that need it to move");
  app.add_option("--timeout-ms", timeout_ms,
                 "how long to wait for each acknowledgement or quick reply (ms)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--motion-timeout-ms", motion_timeout_ms,
                 "how long to wait for a move or a sweep to end (ms)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--watchdog-ms", watchdog_ms, "the robot's watchdog period the suite expects (ms)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::string token_file;
  app.add_option("--token-file", token_file,
                 "the shared token the robot was given (protocol/README.md section 7.4)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  if (!token_file.empty()) {
    std::ifstream in(token_file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    options.token = text.str();
    if (options.token.find_last_not_of(" \t\r\n\v\f") == std::string::npos) {
      std::cerr << "nxtmap-conformance: --token-file " << token_file << ": the token is empty\n";
      return 2;
    }
  }
  options.reply_timeout = std::chrono::milliseconds(timeout_ms);
  options.motion_timeout = std::chrono::milliseconds(motion_timeout_ms);
  options.watchdog = std::chrono::milliseconds(watchdog_ms);

  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(robot_uri);
  if (!uri) {
    std::cerr << "nxtmap-conformance: --robot: " << uri.error().message << "\n";
    return 2;
  }
  Result<std::unique_ptr<ByteStream>> stream = transport::Open(*uri, std::chrono::seconds(5));
  if (!stream) {
    std::cerr << "nxtmap-conformance: --robot " << robot_uri << ": " << stream.error().ToString()
              << "\n";
    return 2;
  }
  // A second connection for the checks of another server and of a takeover (TCP only: a
  // serial line or an RFCOMM channel has room for one).
  if (uri->kind == transport::EndpointKind::kTcp) {
    options.open_another = [endpoint = *uri] {
      return transport::Open(endpoint, std::chrono::seconds(5));
    };
  }
  std::cout << "nxtmap-conformance: robot at " << (*stream)->Describe() << std::endl;
  SteadyClock clock;
  const conformance::ConformanceReport report =
      conformance::RunConformance(**stream, clock, options, &std::cout);
  return report.ok() ? 0 : 1;
}
