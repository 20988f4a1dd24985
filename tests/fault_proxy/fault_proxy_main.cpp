// nxtmap-fault-proxy: the FaultProxy (fault_proxy.h) as a program, to put between
// nxtmap-server and a robot by hand: it listens on 127.0.0.1, forwards to --upstream and
// drops, corrupts, delays and cuts as told, reproducibly from --seed. Prints
// "listening on 127.0.0.1:PORT" once ready and its counters when stopped (SIGINT, SIGTERM).
// Exit codes: 0 stopped by SIGINT or SIGTERM; 1 could not start (the port is taken, the
// upstream name does not resolve); 2 bad command line.

#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tests/fault_proxy/cut_schedule.h"
#include "tests/fault_proxy/fault_proxy.h"

namespace {

using namespace nxtmap;
using namespace nxtmap::fault_proxy;

constexpr int kExitCannotStart = 1;
constexpr int kExitUsage = 2;

bool IsDigits(const std::string& s) {
  return !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
}

std::optional<std::uint64_t> ParseCount(const std::string& s) {
  if (!IsDigits(s)) return std::nullopt;
  try {
    return std::stoull(s);
  } catch (const std::out_of_range&) {
    return std::nullopt;
  }
}

// "HOST:PORT" or "[IPV6]:PORT"; an error message otherwise.
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(const std::string& text) {
  std::string host;
  std::string port;
  if (!text.empty() && text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      return InvalidArgument("want [IPV6]:PORT, got '" + text + "'");
    }
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string::npos) return InvalidArgument("want HOST:PORT, got '" + text + "'");
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (host.find(':') != std::string::npos) {
      return InvalidArgument("an IPv6 address goes in brackets, [ADDR]:PORT; got '" + text + "'");
    }
  }
  const std::optional<std::uint64_t> number = ParseCount(port);
  if (host.empty()) return InvalidArgument("no host in '" + text + "'");
  if (!number || *number == 0 || *number > 65535) {
    return InvalidArgument("port must be 1..65535, got '" + port + "'");
  }
  return std::pair{host, static_cast<std::uint16_t>(*number)};
}

// "5,12,40": counts of frames after which to cut, increasing.
Result<std::vector<std::uint64_t>> ParseCuts(const std::string& text) {
  std::vector<std::uint64_t> cuts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    const std::optional<std::uint64_t> count = ParseCount(item);
    if (!count) return InvalidArgument("want positive frame counts, got '" + item + "'");
    cuts.push_back(*count);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (Status valid = ValidateCuts(cuts); !valid) return valid.error();
  return cuts;
}

int Usage(const std::string& message) {
  std::cerr << "nxtmap-fault-proxy: " << message << "\n(see nxtmap-fault-proxy --help)\n";
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  FaultProxyOptions options;
  int listen_port = 0;
  std::string upstream;
  std::string seed = std::to_string(options.seed);
  double jitter_ms = 0.0;
  std::string cut_after;
  std::size_t max_connections = options.max_connections;

  CLI::App app{
      "nxtmap-fault-proxy: a TCP proxy that injects faults, for testing nxtmap's link. It "
      "listens on 127.0.0.1, connects each client to --upstream and forwards both ways, "
      "cutting the byte stream into frames at the 0x00 delimiters and dropping, corrupting "
      "and delaying them independently per direction, reproducibly from --seed. Prints "
      "\"listening on 127.0.0.1:PORT\" when ready and its counters when stopped.\n\n"
      "Exit codes: 0 stopped by SIGINT or SIGTERM; 1 could not start (port taken, upstream "
      "name not resolved); 2 bad command line."};
  app.add_option("--upstream", upstream, "Where to forward: HOST:PORT or [IPV6]:PORT")->required();
  app.add_option("--listen-port", listen_port, "Port to listen on at 127.0.0.1 (0: any, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--seed", seed, "Seed of the fault generators")
      ->type_name("UINT64")
      ->capture_default_str();
  app.add_option("--corrupt", options.faults.corrupt_byte_probability,
                 "Probability that a byte is XORed with a random non-zero byte")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--drop", options.faults.drop_frame_probability,
                 "Probability that a frame (a chunk ending at a 0x00) is dropped")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--jitter-ms", jitter_ms,
                 "Each frame is delayed by a uniform time up to this (ms); order is kept")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--cut-after", cut_after,
                 "Comma list of increasing frame counts (client to upstream, over all "
                 "connections) after which the current connection is closed on both sides")
      ->type_name("N,N,...");
  app.add_option("--max-connections", max_connections, "Clients served at once; more wait")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Usage(e.what());
  }

  const auto host_port = ParseHostPort(upstream);
  if (!host_port) return Usage("--upstream: " + host_port.error().message);
  options.upstream_host = host_port->first;
  options.upstream_port = host_port->second;
  const std::optional<std::uint64_t> seed_value = ParseCount(seed);
  if (!seed_value) return Usage("--seed: must be a non-negative integer, got '" + seed + "'");
  options.seed = *seed_value;
  options.listen_port = static_cast<std::uint16_t>(listen_port);
  options.faults.jitter =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::milli>(jitter_ms));
  if (app.count("--cut-after") > 0) {
    auto cuts = ParseCuts(cut_after);
    if (!cuts) return Usage("--cut-after: " + cuts.error().message);
    options.cuts = std::move(cuts).value();
  }
  options.max_connections = max_connections;

  // Blocked before the io thread starts, so that thread inherits the mask and the signals
  // reach sigwait below.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto proxy = FaultProxy::Start(options);
  if (!proxy) {
    if (proxy.error().code == ErrorCode::kInvalidArgument) return Usage(proxy.error().message);
    std::cerr << "nxtmap-fault-proxy: " << proxy.error().message << "\n";
    return kExitCannotStart;
  }
  std::cout << "listening on 127.0.0.1:" << (*proxy)->port() << std::endl;

  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  const FaultProxyStats stats = (*proxy)->stats();
  proxy->reset();
  std::cout << "stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM") << "\n"
            << StatsText(stats) << std::flush;
  return 0;
}
