#include "robot-client/hardware/sonar_filter.h"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

namespace nxtmap::robot {
namespace {

using Pings = std::vector<std::optional<double>>;

std::optional<double> Filter(const Pings& pings, SonarFilterOptions options = {}) {
  return FilterPings(pings, options);
}

TEST(FilterPingsTest, AgreeingPingsGiveTheirMean) {
  const auto r = Filter({0.30, 0.31, 0.29, 0.30, 0.30});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.30, 1e-12);
}

TEST(FilterPingsTest, OutOfCharacterPingIsDiscardedAndTheMeanRecomputed) {
  // Mean 0.265; deviations 0.065, 0.045, 0.025, 0.135: only 0.40 exceeds 0.08.
  const auto r = Filter({0.20, 0.22, 0.24, 0.40});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.22, 1e-12);
}

TEST(FilterPingsTest, ThresholdDecidesWhatIsOutOfCharacter) {
  SonarFilterOptions wide;
  wide.outlier_threshold_m = 0.2;
  const auto r = Filter({0.20, 0.22, 0.24, 0.40}, wide);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.265, 1e-12);  // nothing discarded
}

TEST(FilterPingsTest, NoEchoStaysNoEcho) {
  EXPECT_FALSE(Filter({std::nullopt, std::nullopt, std::nullopt}).has_value());
  EXPECT_FALSE(Filter({}).has_value());
}

TEST(FilterPingsTest, MostlyNoEchoIsNoEcho) {
  EXPECT_FALSE(Filter({0.3, std::nullopt, std::nullopt, std::nullopt, std::nullopt}).has_value());
  EXPECT_FALSE(Filter({0.3, 0.3, std::nullopt, std::nullopt, std::nullopt}).has_value());
}

TEST(FilterPingsTest, NoEchoPingsTakeNoPartInTheMean) {
  const auto r = Filter({0.3, std::nullopt, 0.32, 0.31});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.31, 1e-12);
  const auto half = Filter({0.4, std::nullopt});  // exactly half answered: an echo
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(*half, 0.4, 1e-12);
}

TEST(FilterPingsTest, WhenEveryPingIsOutOfCharacterTheNearestWins) {
  // Mean 0.35, both 0.15 away.
  const auto r = Filter({0.2, 0.5});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.2, 1e-12);
}

TEST(FilterPingsTest, OptionsAreValidated) {
  EXPECT_TRUE(ValidateSonarFilterOptions({}).ok());
  EXPECT_EQ(ValidateSonarFilterOptions({0, 0.08, 0.5}).error().message, "pings must be >= 1");
  EXPECT_EQ(ValidateSonarFilterOptions({5, 0.0, 0.5}).error().message,
            "outlier_threshold_m must be > 0");
  EXPECT_EQ(ValidateSonarFilterOptions({5, 0.08, 0.0}).error().message,
            "min_echo_fraction must be in (0, 1]");
  EXPECT_EQ(ValidateSonarFilterOptions({5, 0.08, 1.5}).error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(ValidateSonarFilterOptions({5, 0.08, 0.5, 3}).ok());
  EXPECT_TRUE(ValidateSonarFilterOptions({5, 0.08, 0.5, 5}).ok());
  for (const int k : {1, 6, -1}) {
    EXPECT_EQ(ValidateSonarFilterOptions({5, 0.08, 0.5, k}).error().message,
              "agreeing_pings must be 0 (off) or in [2, pings]")
        << k;
  }
}

SonarFilterOptions Agreeing(int k) {
  SonarFilterOptions options;
  options.agreeing_pings = k;
  return options;
}

TEST(EarlyReadingTest, OffByDefaultNothingIsDecidedEarly) {
  EXPECT_FALSE(EarlyReading(Pings{0.30, 0.30, 0.30}, 0, {}).has_value());
  EXPECT_FALSE(EarlyReading(Pings{std::nullopt, std::nullopt, std::nullopt}, 0, {}).has_value());
}

TEST(EarlyReadingTest, AgreeingFirstPingsDecideWithTheirMean) {
  const auto r = EarlyReading(Pings{0.30, 0.34, 0.32}, 0, Agreeing(3));
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.32, 1e-12);
  // Not yet k pings, a ping out of character, or a no echo among them: the reading goes on.
  EXPECT_FALSE(EarlyReading(Pings{0.30, 0.30}, 0, Agreeing(3)).has_value());
  EXPECT_FALSE(EarlyReading(Pings{0.30, 0.30, 0.50}, 0, Agreeing(3)).has_value());
  EXPECT_FALSE(EarlyReading(Pings{0.30, std::nullopt, 0.30}, 0, Agreeing(3)).has_value());
}

TEST(EarlyReadingTest, NoEchoIsDecidedOnceTheEchoesCanNoLongerReachTheFraction) {
  // 5 pings, half must echo: after 3 no echoes at most 2 of 5 can.
  const auto r = EarlyReading(Pings{std::nullopt, std::nullopt, std::nullopt}, 0, Agreeing(3));
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->has_value());
  EXPECT_FALSE(EarlyReading(Pings{std::nullopt, std::nullopt}, 0, Agreeing(3)).has_value());
  // A failed ping counts for neither side: 2 no echoes and a failure leave 2 pings, and 2
  // echoes of 4 answers would still meet the fraction.
  EXPECT_FALSE(EarlyReading(Pings{std::nullopt, std::nullopt}, 1, Agreeing(3)).has_value());
}

TEST(EarlyReadingTest, AnEarlyNoEchoIsWhatTheFullReadingWouldSay) {
  // Every completion of the first pings: whenever EarlyReading decides no echo, filtering
  // all five pings says no echo too.
  const std::optional<double> kNone;
  const std::vector<std::optional<double>> kValues{kNone, 0.3};
  for (int code = 0; code < 32; ++code) {
    Pings all;
    for (int i = 0; i < 5; ++i) all.push_back(kValues[static_cast<std::size_t>((code >> i) & 1)]);
    for (std::size_t taken = 1; taken <= all.size(); ++taken) {
      const Pings first(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(taken));
      const auto early = EarlyReading(first, 0, Agreeing(3));
      if (early && !early->has_value()) {
        EXPECT_FALSE(FilterPings(all, Agreeing(3)).has_value()) << code << " " << taken;
      }
    }
  }
}

// A range sensor that answers from a script and counts its pings.
class ScriptedSensor final : public RangeSensor {
 public:
  explicit ScriptedSensor(std::deque<Result<std::optional<double>>> script)
      : script_(std::move(script)) {}
  Result<Echoes> PingEchoes() override { return EchoesOf(FirstEcho()); }
  Result<std::optional<double>> FirstEcho() {
    ++pings;
    if (script_.empty()) return MakeError(ErrorCode::kInternal, "script exhausted");
    auto r = script_.front();
    script_.pop_front();
    return r;
  }
  int pings = 0;

 private:
  std::deque<Result<std::optional<double>>> script_;
};

TEST(FilteredRangeSensorTest, PingsTheInnerSensorNTimesAndFilters) {
  ScriptedSensor inner({std::optional<double>(0.20), std::optional<double>(0.22),
                        std::optional<double>(0.24), std::optional<double>(0.40),
                        std::optional<double>(0.9)});
  SonarFilterOptions options;
  options.pings = 4;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.Ping();
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.22, 1e-12);
  EXPECT_EQ(inner.pings, 4);
}

TEST(FilteredRangeSensorTest, NoEchoThroughTheDecorator) {
  ScriptedSensor inner({std::optional<double>(), std::optional<double>(),
                        std::optional<double>()});
  SonarFilterOptions options;
  options.pings = 3;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.Ping();
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_value());
}

using Script = std::deque<Result<std::optional<double>>>;

Result<std::optional<double>> Echo(double range_m) { return std::optional<double>(range_m); }
Result<std::optional<double>> Fault(ErrorCode code = ErrorCode::kDevice) {
  return MakeError(code, "ultrasonic sensor on port 4: 3 tries failed, the last: NXT LSREAD "
                         "failed: communication bus error (status 0xDD)");
}

TEST(FilteredRangeSensorTest, FailedPingsAreLeftOutAndTheRestFiltered) {
  // 0.40 is out of character among the answered pings, as without the failures.
  ScriptedSensor inner({Echo(0.20), Fault(), Echo(0.22), Echo(0.24), Fault(ErrorCode::kTimeout),
                        Echo(0.40)});
  SonarFilterOptions options;
  options.pings = 6;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.Ping();
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.22, 1e-12);
  EXPECT_EQ(inner.pings, 6);
  EXPECT_EQ(filtered.last_failed_pings(), 2);
}

TEST(FilteredRangeSensorTest, EchoFractionCountsTheAnsweredPingsOnly) {
  // 2 of 3 answers are echoes (>= 0.5), though only 2 of the 5 pings.
  ScriptedSensor inner({Fault(), Echo(0.3), std::optional<double>(), Fault(), Echo(0.32)});
  FilteredRangeSensor filtered(inner, SonarFilterOptions{});
  const auto r = filtered.Ping();
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.31, 1e-12);
  EXPECT_EQ(filtered.last_failed_pings(), 2);
}

TEST(FilteredRangeSensorTest, OnlyAReadingWhosePingsAllFailIsAnError) {
  ScriptedSensor inner({Fault(), Fault(), Fault(ErrorCode::kTimeout), Echo(0.3), Fault(),
                        Fault()});
  SonarFilterOptions options;
  options.pings = 3;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.Ping();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kTimeout);  // the last ping's
  EXPECT_EQ(r.error().message, "all 3 pings of the reading failed, the last: ultrasonic sensor "
                               "on port 4: 3 tries failed, the last: NXT LSREAD failed: "
                               "communication bus error (status 0xDD)");
  EXPECT_EQ(filtered.last_failed_pings(), 3);
  // The next reading starts afresh: one ping of three answered.
  const auto next = filtered.Ping();
  ASSERT_TRUE(next.ok());
  ASSERT_TRUE(next->has_value());
  EXPECT_NEAR(**next, 0.3, 1e-12);
  EXPECT_EQ(filtered.last_failed_pings(), 2);
}

TEST(FilteredRangeSensorTest, ALinkThatWentAwayEndsTheReadingAtOnce) {
  ScriptedSensor inner({Echo(0.3), Fault(ErrorCode::kDisconnected), Echo(0.3)});
  SonarFilterOptions options;
  options.pings = 3;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.Ping();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(inner.pings, 2);
  EXPECT_EQ(filtered.last_failed_pings(), 1);
}

TEST(FilteredRangeSensorTest, AgreeingPingsEndTheReadingEarly) {
  ScriptedSensor inner({Echo(0.50), Echo(0.52), Echo(0.51), Echo(0.9), Echo(0.9)});
  FilteredRangeSensor filtered(inner, Agreeing(3));
  const auto r = filtered.Ping();
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.51, 1e-12);
  EXPECT_EQ(inner.pings, 3);

  // Without agreement the reading takes all five and filters them (0.70 discarded).
  ScriptedSensor spread({Echo(0.50), Echo(0.70), Echo(0.51), Echo(0.52), Echo(0.50)});
  FilteredRangeSensor full(spread, Agreeing(3));
  const auto all = full.Ping();
  ASSERT_TRUE(all.ok());
  ASSERT_TRUE(all->has_value());
  EXPECT_NEAR(**all, 0.5075, 1e-12);
  EXPECT_EQ(spread.pings, 5);
}

TEST(WithLaterEchoesTest, TheChosenPingsLaterEchoesBeyondTheReading) {
  // The reading 0.31 is nearest the second ping's first echo: its later echoes come along.
  const std::vector<Echoes> pings = {{0.30, 0.80}, {0.32, 0.90, 1.40}, {}, {0.36}};
  EXPECT_EQ(WithLaterEchoes(0.318, pings), (Echoes{0.318, 0.90, 1.40}));
  // A tie goes to the first; an echo not beyond the reading is dropped.
  EXPECT_EQ(WithLaterEchoes(0.5, std::vector<Echoes>{{0.25, 0.375, 0.8}, {0.75, 0.9}}),
            (Echoes{0.5, 0.8}));
  EXPECT_EQ(WithLaterEchoes(std::nullopt, pings), Echoes{});
  EXPECT_EQ(WithLaterEchoes(0.31, std::vector<Echoes>{}), Echoes{0.31});
}

// Pings of several echoes each, scripted.
class EchoScript final : public RangeSensor {
 public:
  explicit EchoScript(std::deque<Echoes> script) : script_(std::move(script)) {}
  Result<Echoes> PingEchoes() override {
    Echoes e = script_.front();
    script_.pop_front();
    return e;
  }

 private:
  std::deque<Echoes> script_;
};

TEST(FilteredRangeSensorTest, FiltersTheFirstEchoesAndKeepsTheChosenPingsLaterOnes) {
  EchoScript inner({{0.20, 0.70}, {0.22, 0.75, 1.2}, {0.24}, {0.40, 0.9}});
  SonarFilterOptions options;
  options.pings = 4;
  FilteredRangeSensor filtered(inner, options);
  const auto r = filtered.PingEchoes();
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 3u);
  EXPECT_NEAR((*r)[0], 0.22, 1e-12);  // as FilterPings of the first echoes
  EXPECT_EQ((*r)[1], 0.75);
  EXPECT_EQ((*r)[2], 1.2);
  // Ending early, the reading takes the later echoes of the agreeing pings' chosen one.
  EchoScript agreeing({{0.50, 1.0}, {0.51, 1.1}, {0.52}});
  options.pings = 5;
  options.agreeing_pings = 3;
  FilteredRangeSensor early(agreeing, options);
  const auto e = early.PingEchoes();
  ASSERT_TRUE(e.ok());
  ASSERT_EQ(e->size(), 2u);
  EXPECT_NEAR((*e)[0], 0.51, 1e-12);
  EXPECT_EQ((*e)[1], 1.1);
}

}  // namespace
}  // namespace nxtmap::robot
