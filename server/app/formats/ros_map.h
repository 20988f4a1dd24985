#pragma once
// Maps in the ROS map_server format (docs/gui.md 4.2): a PGM image, rows top first, free 254,
// occupied 0, unknown 205, and a YAML sidecar with image, resolution, origin (the world
// coordinates of the lower-left corner of the lower-left pixel, yaw 0), negate,
// occupied_thresh and free_thresh. Reading accepts any map_server map (PGM P5/P2 or PNG,
// negate 0/1, trinary thresholds), so nxtmap-eval can score anyone's map.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "common/vec2.h"

namespace nxtmap::app {

enum class CellClass : std::uint8_t { kFree, kOccupied, kUnknown };

// Classifying our probabilities when writing: nav2 map_saver's defaults.
inline constexpr double kWriteOccupiedThreshold = 0.65;  // P(occ) > this: occupied
inline constexpr double kWriteFreeThreshold = 0.25;      // P(occ) < this: free
// The thresholds written to the YAML: ROS 1 map_saver's, which load the pixels 0, 205 and
// 254 back as occupied, unknown and free in every ROS reader (205 -> p = 0.19608 > 0.196).
inline constexpr double kYamlOccupiedThreshold = 0.65;
inline constexpr double kYamlFreeThreshold = 0.196;

// What ReadRosMap accepts: wider than the map of any building (20,000 pixels a side is
// 1 km at 5 cm), narrow enough that no header or YAML makes a reader allocate without
// limit or score for hours. The resolution is bounded away from 0: at 1e-9 m the scoring's
// surface points (every half cell along every surface) never end.
inline constexpr int kMaxMapSidePixels = 20'000;
inline constexpr long long kMaxMapPixels = 100'000'000;
inline constexpr double kMinMapResolutionM = 0.001;
inline constexpr double kMaxMapResolutionM = 100.0;

inline constexpr std::uint8_t kPixelFree = 254;
inline constexpr std::uint8_t kPixelOccupied = 0;
inline constexpr std::uint8_t kPixelUnknown = 205;

// A trinary map. Cell (ix, iy) has its lower-left corner at origin + (ix, iy) * resolution;
// iy = 0 is the bottom row (the image's last row).
class RosMap {
 public:
  RosMap() = default;
  RosMap(int width, int height, double resolution_m, Vec2 origin,
         CellClass fill = CellClass::kUnknown);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  Vec2 origin() const { return origin_; }

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  CellClass At(int ix, int iy) const { return cells_[Index(ix, iy)]; }
  void Set(int ix, int iy, CellClass c) { cells_[Index(ix, iy)] = c; }
  Vec2 CellCentre(int ix, int iy) const;
  // The cell containing `p`; false when outside.
  bool WorldToCell(Vec2 p, int& ix, int& iy) const;

 private:
  std::size_t Index(int ix, int iy) const;

  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.0;
  Vec2 origin_;
  std::vector<CellClass> cells_;
};

// Classifies P(occ) of each cell (kWrite* thresholds).
RosMap ClassifyProbabilities(int width, int height, double resolution_m, Vec2 origin,
                             const std::function<double(int ix, int iy)>& p_occ);

// Writes `stem`.pgm and `stem`.yaml (each atomically); the YAML's image is the PGM's file
// name, relative to the YAML.
Status WriteRosMap(const RosMap& map, const std::string& stem);

// Reads a map_server YAML and its image, applying its thresholds (trinary). A resolution,
// origin or size outside the bounds above, or a header the file's size cannot hold, is
// refused (kInvalidArgument) before the pixels are allocated.
Result<RosMap> ReadRosMap(const std::string& yaml_path);

}  // namespace nxtmap::app
