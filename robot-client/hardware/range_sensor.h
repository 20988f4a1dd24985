#pragma once
// A range sensor that answers one ping with all of its echoes. Two implementations: the NXT
// ultrasonic sensor over I2C direct commands (robot-client/nxt/), which reports up to 8
// echoes a ping in single-shot mode and one in continuous mode (docs/nxt.md §1.7), and the
// simulated sonar (robot-client/sim/). Filtering several pings into one reading (seed 4.1)
// is sonar_filter.h's job.

#include <optional>
#include <vector>

#include "common/result.h"

namespace nxtmap::robot {

// The echoes of one ping in metres, nearest first and strictly ascending; empty for no
// echo (the NXT's 255).
using Echoes = std::vector<double>;

// {first} or {} for nullopt.
inline Echoes EchoesOf(const std::optional<double>& first) {
  return first ? Echoes{*first} : Echoes{};
}
inline Result<Echoes> EchoesOf(const Result<std::optional<double>>& first) {
  if (!first) return first.error();
  return EchoesOf(*first);
}

class RangeSensor {
 public:
  virtual ~RangeSensor() = default;
  // One ping: every echo it reported.
  virtual Result<Echoes> PingEchoes() = 0;
  // One ping's first echo (nullopt for none): what the obstacle stop needs.
  Result<std::optional<double>> Ping() {
    Result<Echoes> echoes = PingEchoes();
    if (!echoes) return echoes.error();
    if (echoes->empty()) return std::optional<double>{};
    return std::optional<double>{echoes->front()};
  }
};

}  // namespace nxtmap::robot
