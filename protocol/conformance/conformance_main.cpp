// nxtmap-conformance: the protocol conformance suite for robot clients. Connects to a robot
// endpoint, plays the server's part, and checks each requirement of protocol/README.md in
// turn, one line each, then "N passed, N failed". Exit codes (common/exit_codes.h,
// docs/exit_codes.md): 0 nothing failed; 2 bad command line; 3 the robot could not be
// reached; 5 a requirement failed.

#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/clock.h"
#include "common/exit_codes.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"
#include "protocol/conformance/conformance.h"

int main(int argc, char** argv) {
  using namespace nxtmap;
  CLI::App app{
      "nxtmap-conformance: checks a robot client against the nxtmap link protocol "
      "(protocol/README.md), playing the server's part. Start the robot first; the suite "
      "needs a fresh connection.\n\n" +
      exit_code::ExitCodesHelp({{"0", "every requirement passed"},
                                {"2", "bad command line (an option, the --robot URI)"},
                                {"3", "the robot's endpoint could not be opened"},
                                {"5", "a requirement failed (the report says which)"},
                                {"128+N", "killed by signal N"}})};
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-conformance: " << e.what() << "\n(see nxtmap-conformance --help)\n";
    return exit_code::kBadInput;
  }
  if (!token_file.empty()) {
    std::ifstream in(token_file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    options.token = text.str();
    if (options.token.find_last_not_of(" \t\r\n\v\f") == std::string::npos) {
      std::cerr << "nxtmap-conformance: --token-file " << token_file << ": the token is empty\n";
      return exit_code::kBadInput;
    }
  }
  options.reply_timeout = std::chrono::milliseconds(timeout_ms);
  options.motion_timeout = std::chrono::milliseconds(motion_timeout_ms);
  options.watchdog = std::chrono::milliseconds(watchdog_ms);

  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(robot_uri);
  if (!uri) {
    std::cerr << "nxtmap-conformance: --robot: " << uri.error().message << "\n";
    return exit_code::kBadInput;
  }
  Result<std::unique_ptr<ByteStream>> stream = transport::Open(*uri, std::chrono::seconds(5));
  if (!stream) {
    std::cerr << "nxtmap-conformance: --robot " << robot_uri << ": " << stream.error().ToString()
              << "\n";
    return exit_code::kUnreachable;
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
  return report.ok() ? exit_code::kOk : exit_code::kFailed;
}
