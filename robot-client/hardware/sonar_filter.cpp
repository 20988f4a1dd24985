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
  if (options.agreeing_pings != 0 &&
      (options.agreeing_pings < 2 || options.agreeing_pings > options.pings)) {
    return InvalidArgument("agreeing_pings must be 0 (off) or in [2, pings]");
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

std::optional<std::optional<double>> EarlyReading(std::span<const std::optional<double>> pings,
                                                  int failed, const SonarFilterOptions& options) {
  if (options.agreeing_pings == 0) return std::nullopt;
  int echoes = 0;
  for (const auto& p : pings) echoes += p ? 1 : 0;
  // The full reading filters the pings that answered; the most it can still have is every
  // ping not yet taken answering with an echo.
  const int left = options.pings - static_cast<int>(pings.size()) - failed;
  const int most_answered = static_cast<int>(pings.size()) + left;
  if (most_answered > 0 &&
      static_cast<double>(echoes + left) < options.min_echo_fraction * most_answered) {
    return std::optional<double>{};
  }
  if (static_cast<int>(pings.size()) != options.agreeing_pings || echoes != options.agreeing_pings) {
    return std::nullopt;
  }
  std::vector<double> values;
  for (const auto& p : pings) values.push_back(*p);
  const double mean = Mean(values);
  for (double v : values) {
    if (std::abs(v - mean) > options.outlier_threshold_m) return std::nullopt;
  }
  return std::optional<double>{mean};
}

Echoes WithLaterEchoes(const std::optional<double>& filtered, std::span<const Echoes> pings) {
  if (!filtered) return {};
  const Echoes* chosen = nullptr;
  for (const Echoes& p : pings) {
    if (p.empty()) continue;
    if (chosen == nullptr || std::abs(p.front() - *filtered) < std::abs(chosen->front() - *filtered)) {
      chosen = &p;
    }
  }
  Echoes echoes{*filtered};
  if (chosen == nullptr) return echoes;
  for (std::size_t i = 1; i < chosen->size(); ++i) {
    if ((*chosen)[i] > echoes.back()) echoes.push_back((*chosen)[i]);
  }
  return echoes;
}

FilteredRangeSensor::FilteredRangeSensor(RangeSensor& inner, SonarFilterOptions options)
    : inner_(inner), options_(options) {
  NXTMAP_CHECK(ValidateSonarFilterOptions(options_).ok(), "invalid SonarFilterOptions");
}

Result<Echoes> FilteredRangeSensor::PingEchoes() {
  std::vector<std::optional<double>> pings;  // the first echoes, what the filter works on
  std::vector<Echoes> answered;
  pings.reserve(static_cast<std::size_t>(options_.pings));
  last_failed_pings_ = 0;
  Error last;
  for (int i = 0; i < options_.pings; ++i) {
    auto ping = inner_.PingEchoes();
    if (ping.ok()) {
      pings.push_back(ping->empty() ? std::nullopt : std::optional<double>(ping->front()));
      answered.push_back(std::move(*ping));
      if (auto decided = EarlyReading(pings, last_failed_pings_, options_)) {
        return WithLaterEchoes(*decided, answered);
      }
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
  return WithLaterEchoes(FilterPings(pings, options_), answered);
}

}  // namespace nxtmap::robot
