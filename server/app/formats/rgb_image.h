#pragma once
// A small Qt-free RGB raster (Qt belongs in gui/ and tools/ only): pixels, lines and discs
// for drawing map pictures. Pixel (0, 0) is the top-left corner; drawing outside the image
// is clipped silently.

#include <cstdint>
#include <vector>

namespace nxtmap::app {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class RgbImage {
 public:
  RgbImage(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  Rgb Get(int x, int y) const;
  void Set(int x, int y, Rgb colour);
  void FillRect(int x0, int y0, int x1, int y1, Rgb colour);  // inclusive corners
  // Bresenham line from (x0, y0) to (x1, y1), both ends included, `thickness` pixels wide.
  void DrawLine(int x0, int y0, int x1, int y1, Rgb colour, int thickness = 1);
  void FillDisc(int cx, int cy, int radius, Rgb colour);
  void DrawCircle(int cx, int cy, int radius, Rgb colour);

  // Row-major RGB bytes, top row first (what PNG wants).
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::size_t Offset(int x, int y) const;

  int width_;
  int height_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace nxtmap::app
