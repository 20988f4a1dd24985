#include "gui/map_decorations.h"

#include <QFontMetrics>
#include <cmath>

namespace nxtmap::gui {
namespace {

constexpr double kRoundSteps[] = {1.0, 2.0, 5.0};
constexpr double kMargin = 10.0;
constexpr double kScaleBarMaxPx = 160.0;
constexpr double kGridMinPx = 40.0;
constexpr double kSmallest_m = 0.01;

// The round lengths from 1 cm up, in order.
template <typename Accept>
double FirstRound(Accept accept, bool want_largest) {
  double best = kSmallest_m;
  for (double decade = kSmallest_m; decade <= 1e4; decade *= 10.0) {
    for (double step : kRoundSteps) {
      const double length = step * decade;
      if (accept(length)) {
        if (!want_largest) return length;
        best = length;
      } else if (want_largest) {
        return best;
      }
    }
  }
  return best;
}

}  // namespace

double ScaleBarLength_m(double px_per_m, double max_px) {
  return FirstRound([&](double m) { return m * px_per_m <= max_px; }, true);
}

double GridSpacing_m(double px_per_m, double min_px) {
  return FirstRound([&](double m) { return m * px_per_m >= min_px; }, false);
}

QString MetresText(double metres) {
  if (metres < 1.0) return QString("%1 cm").arg(std::lround(metres * 100.0));
  return QString("%1 m").arg(metres, 0, 'g', 4);
}

void DrawScaleBar(QPainter& p, const QRectF& area, double px_per_m) {
  const double length_m = ScaleBarLength_m(px_per_m, kScaleBarMaxPx);
  const double length_px = length_m * px_per_m;
  const QString text = MetresText(length_m);
  const QFontMetrics fm(p.font());
  const double x0 = area.left() + kMargin, y = area.bottom() - kMargin;
  const QRectF box(x0 - 4, y - fm.height() - 10, std::max(length_px, double(fm.horizontalAdvance(text))) + 8,
                   fm.height() + 14);
  p.save();
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 200));
  p.drawRect(box);
  p.setPen(QPen(Qt::black, 2.0));
  p.drawLine(QPointF(x0, y), QPointF(x0 + length_px, y));
  p.drawLine(QPointF(x0, y - 4), QPointF(x0, y + 1));
  p.drawLine(QPointF(x0 + length_px, y - 4), QPointF(x0 + length_px, y + 1));
  p.drawText(QPointF(x0, y - 6), text);
  p.restore();
}

void DrawMetricGrid(QPainter& p, const QRectF& world, double px_per_m,
                    const std::function<QPointF(QPointF)>& to_screen) {
  const double spacing = GridSpacing_m(px_per_m, kGridMinPx);
  p.save();
  p.setPen(QPen(QColor(40, 90, 160, 90), 1.0));
  QVector<QLineF> lines;
  for (double x = std::ceil(world.left() / spacing) * spacing; x <= world.right(); x += spacing) {
    lines.append(QLineF(to_screen({x, world.top()}), to_screen({x, world.bottom()})));
  }
  for (double y = std::ceil(world.top() / spacing) * spacing; y <= world.bottom(); y += spacing) {
    lines.append(QLineF(to_screen({world.left(), y}), to_screen({world.right(), y})));
  }
  p.drawLines(lines);
  p.restore();
}

void DrawLegend(QPainter& p, const QRectF& area, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const QFontMetrics fm(p.font());
  double width = 0;
  for (const LegendEntry& e : entries) width = std::max(width, double(fm.horizontalAdvance(e.text)));
  const double line_h = fm.height() + 2;
  const QRectF box(area.left() + kMargin, area.top() + kMargin, width + 40, line_h * entries.size() + 8);
  p.save();
  p.setPen(QPen(QColor(0, 0, 0, 120), 1.0));
  p.setBrush(QColor(255, 255, 255, 210));
  p.drawRect(box);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double y = box.top() + 4 + line_h * (static_cast<double>(i) + 0.5);
    p.setPen(QPen(entries[i].colour, 3.0));
    p.drawLine(QPointF(box.left() + 6, y), QPointF(box.left() + 28, y));
    p.setPen(Qt::black);
    p.drawText(QPointF(box.left() + 34, y + fm.ascent() / 2.0 - 1), entries[i].text);
  }
  p.restore();
}

}  // namespace nxtmap::gui
