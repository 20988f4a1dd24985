#pragma once
// Draws the harness's clouds of end positions as a picture like the seed's Figure 3.4: the
// start pose, the nominal paths, every sampled end position, a 5 cm grid and a legend with
// each cloud's spread. Needs a QGuiApplication (for fonts).

#include <QImage>
#include <string>
#include <vector>

#include "tools/motion_harness/motion_clouds.h"

namespace nxtmap::tools {

// A square picture of `size_px` covering -0.15 m .. 0.45 m in x and y, +y up.
QImage DrawClouds(const std::vector<Cloud>& clouds, const std::string& title, int size_px);

}  // namespace nxtmap::tools
