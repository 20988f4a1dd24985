#pragma once
// Live charts of the filter (docs/gui.md 4.6 item 8, "Progress"), one point a sweep (Qt
// Charts): the map set's N_eff with the largest and smallest weight times the number of
// maps (their spread: 1 and 1 for an even set), and in simulation the path error of the
// filter's estimate and of odometry alone against the truth.

#include <QWidget>
#include <memory>

#include "server/app/host/view_snapshot.h"

namespace QtCharts {
class QChart;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace nxtmap::gui {

class FilterCharts : public QWidget {
  Q_OBJECT

 public:
  explicit FilterCharts(QWidget* parent = nullptr);

  // Redraws when the snapshot brings new sweeps (cheap otherwise); null clears.
  void SetSnapshot(const std::shared_ptr<const host::ViewSnapshot>& snapshot);

  QtCharts::QLineSeries* n_eff() const { return n_eff_; }
  QtCharts::QLineSeries* largest_weight() const { return largest_; }
  QtCharts::QLineSeries* smallest_weight() const { return smallest_; }
  QtCharts::QLineSeries* filter_error() const { return filter_error_; }
  QtCharts::QLineSeries* odometry_error() const { return odometry_error_; }
  // Shown only when the run knows the truth (simulation).
  QWidget* error_chart() const { return error_view_; }

 private:
  std::shared_ptr<const std::vector<host::SweepStat>> shown_;
  QtCharts::QLineSeries *n_eff_ = nullptr, *largest_ = nullptr, *smallest_ = nullptr;
  QtCharts::QLineSeries *filter_error_ = nullptr, *odometry_error_ = nullptr;
  QtCharts::QChart *sets_chart_ = nullptr, *error_chart_ = nullptr;
  QtCharts::QValueAxis *sets_x_ = nullptr, *n_eff_axis_ = nullptr, *weight_axis_ = nullptr;
  QtCharts::QValueAxis *error_x_ = nullptr, *error_axis_ = nullptr;
  QWidget* error_view_ = nullptr;
};

}  // namespace nxtmap::gui
