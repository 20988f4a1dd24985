#include "server/app/formats/rgb_image.h"

#include <algorithm>
#include <cstdlib>

#include "common/check.h"

namespace nxtmap::app {

RgbImage::RgbImage(int width, int height, Rgb fill) : width_(width), height_(height) {
  NXTMAP_CHECK(width > 0 && height > 0, "an image needs a positive size");
  bytes_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < bytes_.size(); i += 3) {
    bytes_[i] = fill.r;
    bytes_[i + 1] = fill.g;
    bytes_[i + 2] = fill.b;
  }
}

std::size_t RgbImage::Offset(int x, int y) const {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
          static_cast<std::size_t>(x)) *
         3;
}

Rgb RgbImage::Get(int x, int y) const {
  NXTMAP_CHECK(Contains(x, y), "pixel outside the image");
  const std::size_t o = Offset(x, y);
  return {bytes_[o], bytes_[o + 1], bytes_[o + 2]};
}

void RgbImage::Set(int x, int y, Rgb colour) {
  if (!Contains(x, y)) return;
  const std::size_t o = Offset(x, y);
  bytes_[o] = colour.r;
  bytes_[o + 1] = colour.g;
  bytes_[o + 2] = colour.b;
}

void RgbImage::FillRect(int x0, int y0, int x1, int y1, Rgb colour) {
  const int xa = std::max(0, std::min(x0, x1)), xb = std::min(width_ - 1, std::max(x0, x1));
  const int ya = std::max(0, std::min(y0, y1)), yb = std::min(height_ - 1, std::max(y0, y1));
  for (int y = ya; y <= yb; ++y) {
    for (int x = xa; x <= xb; ++x) Set(x, y, colour);
  }
}

void RgbImage::DrawLine(int x0, int y0, int x1, int y1, Rgb colour, int thickness) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  const int half = (thickness - 1) / 2;
  int err = dx + dy;
  for (;;) {
    if (thickness <= 1) {
      Set(x0, y0, colour);
    } else {
      FillRect(x0 - half, y0 - half, x0 - half + thickness - 1, y0 - half + thickness - 1, colour);
    }
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void RgbImage::FillDisc(int cx, int cy, int radius, Rgb colour) {
  for (int y = -radius; y <= radius; ++y) {
    for (int x = -radius; x <= radius; ++x) {
      if (x * x + y * y <= radius * radius) Set(cx + x, cy + y, colour);
    }
  }
}

void RgbImage::DrawCircle(int cx, int cy, int radius, Rgb colour) {
  const int outer = radius * radius + radius, inner = radius * radius - radius;
  for (int y = -radius; y <= radius; ++y) {
    for (int x = -radius; x <= radius; ++x) {
      const int d = x * x + y * y;
      if (d <= outer && d >= inner) Set(cx + x, cy + y, colour);
    }
  }
}

}  // namespace nxtmap::app
