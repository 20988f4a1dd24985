#include "gui/cell_palette.h"

#include <cmath>

namespace nxtmap::gui {

QRgb CellColour(double log_odds, CellPalette palette) {
  const double p = LogOddsToProbability(log_odds);
  switch (palette) {
    case CellPalette::kRvizMap: {
      if (log_odds == 0.0) return kRvizUnknown;
      const int percent = static_cast<int>(std::lround(p * 100.0));
      const int v = 255 - 255 * percent / 100;
      return qRgb(v, v, v);
    }
    case CellPalette::kSeed: {
      // White up to P(occ) = 0.5, then toward orange as the cell becomes likely occupied.
      const double t = p <= 0.5 ? 0.0 : (p - 0.5) * 2.0;
      const auto mix = [t](int white, int orange) {
        return static_cast<int>(std::lround(white + (orange - white) * t));
      };
      return qRgb(mix(255, qRed(kSeedOccupied)), mix(255, qGreen(kSeedOccupied)),
                  mix(255, qBlue(kSeedOccupied)));
    }
  }
  return kRvizUnknown;
}

QImage GridToImage(const OccupancyGrid& grid, CellPalette palette) {
  const GridGeometry& g = grid.geometry();
  QImage image(g.width(), g.height(), QImage::Format_RGB32);
  image.fill(CellColour(0.0, palette));
  const int top = g.height() - 1;
  grid.ForEachTouchedCell([&](CellIndex c, double log_odds) {
    if (log_odds == 0.0) return;
    reinterpret_cast<QRgb*>(image.scanLine(top - c.y))[c.x] = CellColour(log_odds, palette);
  });
  return image;
}

}  // namespace nxtmap::gui
