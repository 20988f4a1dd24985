#pragma once
// Colours of occupancy cells in the map view. kRvizMap is RViz's "map" scheme
// (docs/gui.md 4.1): P(occ) rounded to a percentage i becomes grey 255 - 255 i / 100 (free
// white, occupied black) and a cell never observed (log-odds exactly 0) is (0x70, 0x89,
// 0x86). kSeed is the seed's server (seed 4.2, Figure 4.1): free and unknown white, likely
// occupied orange.

#include <QImage>
#include <QRgb>

#include "server/mapping/occupancy_grid.h"

namespace nxtmap::gui {

enum class CellPalette { kRvizMap, kSeed };

inline constexpr QRgb kRvizUnknown = 0xFF708986;   // qRgb(0x70, 0x89, 0x86)
inline constexpr QRgb kSeedOccupied = 0xFFFF8C00;  // orange

QRgb CellColour(double log_odds, CellPalette palette);

// The grid as an image, one pixel a cell, the grid's top row (highest y) first, so the
// image is north up.
QImage GridToImage(const OccupancyGrid& grid, CellPalette palette);

}  // namespace nxtmap::gui
