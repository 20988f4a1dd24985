#include "gui/filter_charts.h"

#include <gtest/gtest.h>

#include <QtCharts/QLineSeries>

#include "gui/gui_test_support.h"

namespace nxtmap::gui {
namespace {

std::shared_ptr<host::ViewSnapshot> WithStats(std::vector<host::SweepStat> stats) {
  auto v = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  v->sweep_stats = std::make_shared<const std::vector<host::SweepStat>>(std::move(stats));
  return v;
}

host::SweepStat Stat(int sweep, bool weighted, double n_eff) {
  host::SweepStat s;
  s.sweep = sweep;
  s.weighted = weighted;
  s.effective_sample_size = n_eff;
  s.largest_weight_x_n = 2.0;
  s.smallest_weight_x_n = 0.5;
  return s;
}

TEST(FilterChartsTest, ShowsNeffAndTheWeightSpreadOnePointAWeightedSweep) {
  FilterCharts charts;
  charts.SetSnapshot(WithStats({Stat(0, false, 0.0), Stat(1, true, 80.0), Stat(2, true, 35.5)}));
  ASSERT_EQ(charts.n_eff()->count(), 2);  // the first sweep weights nothing
  EXPECT_EQ(charts.n_eff()->at(1), QPointF(2, 35.5));
  EXPECT_EQ(charts.largest_weight()->at(0), QPointF(1, 2.0));
  EXPECT_EQ(charts.smallest_weight()->at(0), QPointF(1, 0.5));
  EXPECT_TRUE(charts.error_chart()->isHidden());  // no truth: not a simulation
  charts.SetSnapshot(nullptr);
  EXPECT_EQ(charts.n_eff()->count(), 0);
}

TEST(FilterChartsTest, ShowsThePathErrorsWhenTheTruthIsKnown) {
  FilterCharts charts;
  host::SweepStat a = Stat(1, true, 50.0);
  a.filter_error_m = 0.02;
  a.odometry_error_m = 0.05;
  host::SweepStat b = Stat(2, true, 40.0);
  b.filter_error_m = 0.03;
  b.odometry_error_m = 0.11;
  charts.SetSnapshot(WithStats({a, b}));
  EXPECT_FALSE(charts.error_chart()->isHidden());
  ASSERT_EQ(charts.filter_error()->count(), 2);
  EXPECT_EQ(charts.filter_error()->at(1), QPointF(2, 0.03));
  EXPECT_EQ(charts.odometry_error()->at(1), QPointF(2, 0.11));
}

}  // namespace
}  // namespace nxtmap::gui
