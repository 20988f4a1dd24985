#pragma once
// What a map view draws to be read in metres (docs/gui.md 4.6 item 1): a scale bar, an
// optional metric grid, and the legend of the paths. Free functions over a QPainter, so a
// test can check the lengths they choose.

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <functional>
#include <vector>

namespace nxtmap::gui {

// The longest "round" length (1, 2 or 5 times a power of ten, in metres) whose bar is at
// most `max_px` long at `px_per_m`.
double ScaleBarLength_m(double px_per_m, double max_px);
// The grid's spacing: the shortest round length whose lines are at least `min_px` apart.
double GridSpacing_m(double px_per_m, double min_px);
// "5 cm", "20 cm", "1 m", "2 m".
QString MetresText(double metres);

// The scale bar in the bottom left corner of `area`.
void DrawScaleBar(QPainter& p, const QRectF& area, double px_per_m);
// Grid lines every GridSpacing_m over `world_visible` (metres), mapped by `to_screen`.
void DrawMetricGrid(QPainter& p, const QRectF& world_visible, double px_per_m,
                    const std::function<QPointF(QPointF)>& to_screen);

struct LegendEntry {
  QString text;
  QColor colour;
};
// A small box in the top left corner of `area` with one coloured line per entry.
void DrawLegend(QPainter& p, const QRectF& area, const std::vector<LegendEntry>& entries);

}  // namespace nxtmap::gui
