#include "robot-client/hardware/sonar_filter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/check.h"

namespace nxtmap::robot {
namespace {

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

}  // namespace

Status ValidateSonarFilterOptions(const SonarFilterOptions& options) {
  if (options.pings < 1) return InvalidArgument("pings must be >= 1");
  if (!(options.outlier_threshold_m > 0.0)) return InvalidArgument("outlier_threshold_m must be > 0");
  if (!(options.min_echo_fraction > 0.0 && options.min_echo_fraction <= 1.0)) {
    return InvalidArgument("min_echo_fraction must be in (0, 1]");
  }
  return Status::Ok();
}

// seed 4.1: the mean of the pings, the out-of-character pings discarded, the mean again.
std::optional<double> FilterPings(std::span<const std::optional<double>> pings,
                                  const SonarFilterOptions& options) {
  std::vector<double> echoes;
  for (const auto& p : pings) {
    if (p) echoes.push_back(*p);
  }
  if (echoes.empty()) return std::nullopt;
  const double needed = options.min_echo_fraction * static_cast<double>(pings.size());
  if (static_cast<double>(echoes.size()) < needed) return std::nullopt;

  const double mean = Mean(echoes);
  std::vector<double> kept;
  for (double e : echoes) {
    if (std::abs(e - mean) <= options.outlier_threshold_m) kept.push_back(e);
  }
  if (kept.empty()) return *std::min_element(echoes.begin(), echoes.end());
  return Mean(kept);
}

FilteredRangeSensor::FilteredRangeSensor(RangeSensor& inner, SonarFilterOptions options)
    : inner_(inner), options_(options) {
  NXTMAP_CHECK(ValidateSonarFilterOptions(options_).ok(), "invalid SonarFilterOptions");
}

Result<std::optional<double>> FilteredRangeSensor::Ping() {
  std::vector<std::optional<double>> pings;
  pings.reserve(static_cast<std::size_t>(options_.pings));
  last_failed_pings_ = 0;
  Error last;
  for (int i = 0; i < options_.pings; ++i) {
    auto ping = inner_.Ping();
    if (ping.ok()) {
      pings.push_back(*ping);
      continue;
    }
    ++last_failed_pings_;
    last = ping.error();
    if (last.code == ErrorCode::kDisconnected) return last;
  }
  if (pings.empty()) {
    return MakeError(last.code, "all " + std::to_string(options_.pings) +
                                    " pings of the reading failed, the last: " + last.message);
  }
  return FilterPings(pings, options_);
}

}  // namespace nxtmap::robot
