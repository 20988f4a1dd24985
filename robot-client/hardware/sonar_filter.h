#pragma once
// Sonar filtering (seed 4.1): "The sensor is polled multiple times, and a mean average
// reading is calculated. Out-of-character readings (those which deviate greatly from the
// average) are disregarded. The mean is recalculated and returned." No echo stays no echo:
// the no-echo pings take no part in the mean, and when fewer than `min_echo_fraction` of
// the pings answered the reading is no echo. The filter works on each ping's first echo;
// the reading's later echoes are those of the ping it chose (WithLaterEchoes).

#include <optional>
#include <span>
#include <string>

#include "common/result.h"
#include "robot-client/hardware/range_sensor.h"

namespace nxtmap::robot {

struct SonarFilterOptions {
  int pings = 5;                     // pings per reading, >= 1
  double outlier_threshold_m = 0.08; // a ping farther than this from the mean is discarded
  double min_echo_fraction = 0.5;    // in (0, 1]: fewer echoes than this fraction: no echo
  // 0: every reading takes all `pings` (seed 4.1). k in [2, pings]: a reading ends early
  // once its first k pings are echoes all within outlier_threshold_m of their mean (the
  // filter would keep them all; that mean is the reading), or once too few pings are left
  // for min_echo_fraction to be met (no echo, as the full reading would be). On a slow
  // link every ping is a round trip or more (docs/nxt.md §1.8).
  int agreeing_pings = 0;
};

// The reading `pings` (the first of options.pings, failed ones left out; `failed` of them
// failed) already decide, when options.agreeing_pings allows ending early; else nullopt.
// The outer optional is "decided", the inner the filtered range (nullopt: no echo).
std::optional<std::optional<double>> EarlyReading(std::span<const std::optional<double>> pings,
                                                  int failed, const SonarFilterOptions& options);

// The filtered reading of `pings`. When every echo is out of character (two clusters
// equally far from the mean), the nearest echo is returned: a departure from the seed,
// which does not say; the nearer surface is the safe one for the obstacle stop.
std::optional<double> FilterPings(std::span<const std::optional<double>> pings,
                                  const SonarFilterOptions& options);

// The echoes of a reading whose first echo is `filtered` (FilterPings or EarlyReading of the
// pings' first echoes): `filtered`, then the later echoes of the ping it chose, the answered
// ping whose first echo is nearest `filtered` (the first of them on a tie), those beyond
// `filtered` and ascending. No echo: {}. The seed filters one range; the later echoes of
// one real ping are kept whole rather than averaged across pings whose echoes need not pair.
Echoes WithLaterEchoes(const std::optional<double>& filtered, std::span<const Echoes> pings);

// A RangeSensor that pings `inner` options.pings times and filters. A ping that fails (an
// error from `inner`, e.g. an I2C fault the NXT driver could not retry away) is left out
// and the pings that answered are filtered as above, min_echo_fraction counting those
// only. The reading fails only when every ping failed (the last ping's error, its code
// kept), or at once when `inner` reports kDisconnected (the link is gone, the rest would
// fail too).
class FilteredRangeSensor final : public RangeSensor {
 public:
  // Aborts (NXTMAP_CHECK) on invalid options; validate them where they are loaded.
  FilteredRangeSensor(RangeSensor& inner, SonarFilterOptions options);
  Result<Echoes> PingEchoes() override;

  // How many pings of the last Ping() failed (0 before the first).
  int last_failed_pings() const { return last_failed_pings_; }

 private:
  RangeSensor& inner_;
  SonarFilterOptions options_;
  int last_failed_pings_ = 0;
};

// Ok when `options` are valid, else kInvalidArgument saying what is wrong ("pings must be
// >= 1").
Status ValidateSonarFilterOptions(const SonarFilterOptions& options);

}  // namespace nxtmap::robot
