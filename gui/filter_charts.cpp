#include "gui/filter_charts.h"

#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>

namespace nxtmap::gui {
namespace {

using QtCharts::QChart;
using QtCharts::QChartView;
using QtCharts::QLineSeries;
using QtCharts::QValueAxis;

constexpr double kSmallestErrorAxis_m = 0.05;

QFont SmallFont() {
  QFont f;
  f.setPointSizeF(std::max(6.0, f.pointSizeF() - 2.0));
  return f;
}

QValueAxis* AddAxis(QChart* chart, Qt::Alignment side, const QString& title) {
  auto* axis = new QValueAxis(chart);
  axis->setLabelsFont(SmallFont());
  axis->setTitleFont(SmallFont());
  axis->setTitleText(title);
  axis->setLabelFormat("%.3g");
  chart->addAxis(axis, side);
  return axis;
}

QLineSeries* AddSeries(QChart* chart, const QString& name, const char* object_name, QColor colour, QValueAxis* x,
                       QValueAxis* y) {
  auto* s = new QLineSeries(chart);
  s->setName(name);
  s->setObjectName(object_name);
  s->setPen(QPen(colour, 2));
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
  return s;
}

// Small type and margins: the charts share a short dock with the log.
QChart* MakeChart(const QString& title) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setTitleFont(SmallFont());
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setFont(SmallFont());
  chart->setMargins(QMargins(0, 0, 0, 0));
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setBackgroundRoundness(0);
  return chart;
}

// From 0 to `max` with a little headroom.
void Fit(QValueAxis* axis, double max) { axis->setRange(0.0, max * 1.1); }

}  // namespace

FilterCharts::FilterCharts(QWidget* parent) : QWidget(parent) {
  setObjectName("filter_charts");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  sets_chart_ = MakeChart(tr("Map set per sweep"));
  sets_x_ = AddAxis(sets_chart_, Qt::AlignBottom, QString());
  n_eff_axis_ = AddAxis(sets_chart_, Qt::AlignLeft, tr("N_eff"));
  // The weights times N sit near 1 while N_eff runs to the number of maps: their own axis.
  weight_axis_ = AddAxis(sets_chart_, Qt::AlignRight, tr("weight x N"));
  n_eff_ = AddSeries(sets_chart_, tr("N_eff"), "chart_n_eff", QColor(0x1f, 0x5f, 0xbf), sets_x_, n_eff_axis_);
  largest_ = AddSeries(sets_chart_, tr("largest weight x N"), "chart_largest_weight", QColor(0xd0, 0x60, 0x10),
                       sets_x_, weight_axis_);
  smallest_ = AddSeries(sets_chart_, tr("smallest weight x N"), "chart_smallest_weight", QColor(0x60, 0x60, 0x60),
                        sets_x_, weight_axis_);
  error_chart_ = MakeChart(tr("Path error per sweep (simulation)"));
  error_x_ = AddAxis(error_chart_, Qt::AlignBottom, QString());
  error_axis_ = AddAxis(error_chart_, Qt::AlignLeft, tr("m"));
  filter_error_ = AddSeries(error_chart_, tr("filter"), "chart_filter_error", QColor(0x1f, 0x5f, 0xbf), error_x_,
                            error_axis_);
  odometry_error_ = AddSeries(error_chart_, tr("odometry"), "chart_odometry_error", QColor(0xc0, 0x14, 0x1e),
                              error_x_, error_axis_);
  auto* sets_view = new QChartView(sets_chart_, this);
  sets_view->setRenderHint(QPainter::Antialiasing);
  auto* error_view = new QChartView(error_chart_, this);
  error_view->setRenderHint(QPainter::Antialiasing);
  error_view_ = error_view;
  error_view_->setVisible(false);
  layout->addWidget(sets_view, 1);
  layout->addWidget(error_view_, 1);
  SetSnapshot(nullptr);
}

void FilterCharts::SetSnapshot(const std::shared_ptr<const host::ViewSnapshot>& snapshot) {
  const auto stats = snapshot ? snapshot->sweep_stats : nullptr;
  if (stats == shown_ && stats) return;
  shown_ = stats;
  QList<QPointF> n_eff, largest, smallest, filter, odometry;
  double max_n_eff = 1.0, max_weight = 1.0, max_error = 0.0;
  if (stats) {
    for (const host::SweepStat& s : *stats) {
      if (s.weighted) {
        n_eff.append({double(s.sweep), s.effective_sample_size});
        largest.append({double(s.sweep), s.largest_weight_x_n});
        smallest.append({double(s.sweep), s.smallest_weight_x_n});
        max_n_eff = std::max(max_n_eff, s.effective_sample_size);
        max_weight = std::max(max_weight, s.largest_weight_x_n);
      }
      if (s.filter_error_m && s.odometry_error_m) {
        filter.append({double(s.sweep), *s.filter_error_m});
        odometry.append({double(s.sweep), *s.odometry_error_m});
        max_error = std::max({max_error, *s.filter_error_m, *s.odometry_error_m});
      }
    }
  }
  n_eff_->replace(n_eff);
  largest_->replace(largest);
  smallest_->replace(smallest);
  filter_error_->replace(filter);
  odometry_error_->replace(odometry);
  const double sweeps = stats && !stats->empty() ? std::max(1, stats->back().sweep) : 1.0;
  sets_x_->setRange(0.0, sweeps);
  error_x_->setRange(0.0, sweeps);
  Fit(n_eff_axis_, max_n_eff);
  Fit(weight_axis_, max_weight);
  Fit(error_axis_, std::max(kSmallestErrorAxis_m, max_error));
  error_view_->setVisible(!filter.isEmpty());
}

}  // namespace nxtmap::gui
