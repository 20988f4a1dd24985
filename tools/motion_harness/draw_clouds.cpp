#include "tools/motion_harness/draw_clouds.h"

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPen>
#include <QPointF>
#include <QString>
#include <cmath>

#include "common/angle.h"

namespace nxtmap::tools {
namespace {

constexpr double kMin_m = -0.15;  // the picture covers [kMin_m, kMax_m] on both axes
constexpr double kMax_m = 0.45;
constexpr double kGrid_m = 0.05;
constexpr double kTick_m = 0.007;  // heading tick on each end position

// One colour a cloud, in SeedMovements order (straight blue, turn orange as in most plots
// of Figure 3.4's kind), then a fallback.
QColor CloudColour(std::size_t i) {
  static const QColor kColours[] = {QColor(31, 119, 180), QColor(230, 110, 20), QColor(44, 160, 44)};
  return kColours[i % 3];
}

struct View {
  double scale_px_per_m;
  int size_px;
  QPointF operator()(double x_m, double y_m) const {
    return {(x_m - kMin_m) * scale_px_per_m, size_px - (y_m - kMin_m) * scale_px_per_m};
  }
};

}  // namespace

QImage DrawClouds(const std::vector<Cloud>& clouds, const std::string& title, int size_px) {
  QImage image(size_px, size_px, QImage::Format_RGB32);
  image.fill(Qt::white);
  const View view{size_px / (kMax_m - kMin_m), size_px};
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing, true);

  // 5 cm grid, axes through the start, labels every 10 cm.
  QFont small = painter.font();
  small.setPixelSize(std::max(10, size_px / 60));
  painter.setFont(small);
  const int lines = static_cast<int>(std::lround((kMax_m - kMin_m) / kGrid_m));
  for (int i = 0; i <= lines; ++i) {
    const double v = kMin_m + i * kGrid_m;
    const bool axis = std::abs(v) < 1e-9;
    painter.setPen(QPen(axis ? QColor(120, 120, 120) : QColor(225, 225, 225), axis ? 1.5 : 1.0));
    painter.drawLine(view(v, kMin_m), view(v, kMax_m));
    painter.drawLine(view(kMin_m, v), view(kMax_m, v));
    const long cm = std::lround(v * 100.0);
    if (cm % 10 == 0) {
      painter.setPen(QColor(90, 90, 90));
      const QString label = QString::number(cm) + " cm";
      painter.drawText(view(v, kMin_m) + QPointF(3, -4), label);
      painter.drawText(view(kMin_m, v) + QPointF(3, -4), label);
    }
  }

  // Nominal paths (dashed) and the start pose.
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    QPen dashed(CloudColour(c).darker(130), 1.5, Qt::DashLine);
    painter.setPen(dashed);
    const Pose2& end = clouds[c].movement.odom_current;
    painter.drawLine(view(0.0, 0.0), view(end.x, end.y));
  }
  painter.setPen(QPen(Qt::black, 2.0));
  painter.setBrush(Qt::black);
  painter.drawEllipse(view(0.0, 0.0), 5.0, 5.0);
  painter.drawLine(view(0.0, 0.0), view(0.04, 0.0));  // heading 0

  // Every sampled end position, with a short tick along its heading.
  const double radius_px = std::max(2.0, size_px / 300.0);
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    const QColor colour = CloudColour(c);
    QColor fill = colour;
    fill.setAlpha(170);
    painter.setBrush(fill);
    painter.setPen(QPen(colour.darker(140), 1.0));
    for (const Pose2& p : clouds[c].ends) {
      const QPointF at = view(p.x, p.y);
      painter.drawEllipse(at, radius_px, radius_px);
      painter.drawLine(at, view(p.x + kTick_m * std::cos(p.theta), p.y + kTick_m * std::sin(p.theta)));
    }
  }

  // Title and legend.
  QFont big = painter.font();
  big.setPixelSize(std::max(12, size_px / 45));
  painter.setFont(big);
  painter.setPen(Qt::black);
  painter.drawText(QPointF(12, 10 + big.pixelSize()), QString::fromStdString(title));
  // The legend sits in the empty lower right, below the straight move's path.
  painter.setFont(small);
  const double legend_x = view(0.02, 0.0).x();
  double y = view(0.0, -0.04).y();
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    const Spread& s = clouds[c].spread;
    painter.setBrush(CloudColour(c));
    painter.setPen(QPen(CloudColour(c).darker(140), 1.0));
    painter.drawEllipse(QPointF(legend_x, y - small.pixelSize() / 3.0), radius_px + 1, radius_px + 1);
    painter.setPen(Qt::black);
    const QString text =
        QString::fromStdString(clouds[c].movement.name) +
        QString::asprintf(":  sd x %.1f mm, y %.1f mm, heading %.2f deg", s.sd_x_m * 1000.0,
                          s.sd_y_m * 1000.0, RadToDeg(s.sd_theta_rad));
    painter.drawText(QPointF(legend_x + 12, y), text);
    y += 1.6 * small.pixelSize();
  }
  painter.end();
  return image;
}

}  // namespace nxtmap::tools
