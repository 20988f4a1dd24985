#include "server/app/formats/ros_map.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/check.h"
#include "common/config.h"
#include "common/config_values.h"
#include "server/app/formats/atomic_file.h"

namespace nxtmap::app {

RosMap::RosMap(int width, int height, double resolution_m, Vec2 origin, CellClass fill)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_(origin) {
  NXTMAP_CHECK(width > 0 && height > 0 && resolution_m > 0.0, "a map needs a positive size");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

std::size_t RosMap::Index(int ix, int iy) const {
  NXTMAP_CHECK(Contains(ix, iy), "cell outside the map");
  return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
         static_cast<std::size_t>(ix);
}

Vec2 RosMap::CellCentre(int ix, int iy) const {
  return {origin_.x + (ix + 0.5) * resolution_m_, origin_.y + (iy + 0.5) * resolution_m_};
}

bool RosMap::WorldToCell(Vec2 p, int& ix, int& iy) const {
  const double fx = std::floor((p.x - origin_.x) / resolution_m_);
  const double fy = std::floor((p.y - origin_.y) / resolution_m_);
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

RosMap ClassifyProbabilities(int width, int height, double resolution_m, Vec2 origin,
                             const std::function<double(int ix, int iy)>& p_occ) {
  RosMap map(width, height, resolution_m, origin);
  for (int iy = 0; iy < height; ++iy) {
    for (int ix = 0; ix < width; ++ix) {
      const double p = p_occ(ix, iy);
      map.Set(ix, iy,
              p > kWriteOccupiedThreshold ? CellClass::kOccupied
              : p < kWriteFreeThreshold   ? CellClass::kFree
                                          : CellClass::kUnknown);
    }
  }
  return map;
}

namespace {

std::uint8_t PixelOf(CellClass c) {
  switch (c) {
    case CellClass::kFree:
      return kPixelFree;
    case CellClass::kOccupied:
      return kPixelOccupied;
    case CellClass::kUnknown:
      break;
  }
  return kPixelUnknown;
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A grey image, rows top first.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

// Ok when an image of `width` x `height` is within the bounds (ros_map.h).
Status CheckImageSize(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0 || width > kMaxMapSidePixels || height > kMaxMapSidePixels ||
      width * height > kMaxMapPixels) {
    return MakeError(ErrorCode::kInvalidArgument,
                     path + ": an image of " + std::to_string(width) + " x " +
                         std::to_string(height) + " pixels; a map may have 1 to " +
                         std::to_string(kMaxMapSidePixels) + " a side and at most " +
                         std::to_string(kMaxMapPixels) + " in all");
  }
  return Status::Ok();
}

// Skips whitespace and '#' comments in a PNM header.
void SkipPnmSpace(std::istream& in) {
  for (;;) {
    const int c = in.peek();
    if (c == '#') {
      std::string line;
      std::getline(in, line);
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      in.get();
    } else {
      return;
    }
  }
}

Result<GreyImage> ReadPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(ErrorCode::kNotFound, path + ": cannot open the map image");
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") {
    return MakeError(ErrorCode::kInvalidArgument,
                     path + ": not a PGM image (magic '" + magic + "')");
  }
  GreyImage img;
  int maxval = 0;
  SkipPnmSpace(in);
  in >> img.width;
  SkipPnmSpace(in);
  in >> img.height;
  SkipPnmSpace(in);
  in >> maxval;
  if (!in || maxval <= 0 || maxval > 255) {
    return MakeError(ErrorCode::kInvalidArgument,
                     path + ": bad PGM header (only 8-bit images are supported)");
  }
  if (Status s = CheckImageSize(path, img.width, img.height); !s.ok()) return s.error();
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  in.get();  // the single whitespace after maxval
  // The pixels the rest of the file can hold: one byte each (P5), or a digit and a
  // separator (P2, the last without one).
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const std::streamoff header_bytes = in.tellg();
  const std::uintmax_t header = header_bytes < 0 ? 0 : static_cast<std::uintmax_t>(header_bytes);
  const std::uintmax_t rest =
      ec || header_bytes < 0 ? 0 : file_bytes - std::min(file_bytes, header);
  const std::uintmax_t room = magic == "P5" ? rest : (rest + 1) / 2;
  if (room < n) {
    return MakeError(ErrorCode::kInvalidArgument,
                     path + ": PGM data is truncated: the header says " +
                         std::to_string(img.width) + " x " + std::to_string(img.height) +
                         " pixels, the file holds " + std::to_string(rest) + " bytes after it");
  }
  img.pixels.resize(n);
  if (magic == "P5") {
    in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(n));
    if (in.gcount() != static_cast<std::streamsize>(n)) {
      return MakeError(ErrorCode::kInvalidArgument, path + ": PGM data is truncated");
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      int v = 0;
      if (!(in >> v))
        return MakeError(ErrorCode::kInvalidArgument, path + ": PGM data is truncated");
      img.pixels[i] = static_cast<std::uint8_t>(v);
    }
  }
  if (maxval != 255) {
    for (auto& p : img.pixels) p = static_cast<std::uint8_t>(std::lround(p * 255.0 / maxval));
  }
  return img;
}

Result<GreyImage> ReadPngGrey(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    return MakeError(ErrorCode::kInvalidArgument, path + ": cannot read PNG: " + image.message);
  }
  if (Status s = CheckImageSize(path, image.width, image.height); !s.ok()) {
    png_image_free(&image);
    return s.error();
  }
  image.format = PNG_FORMAT_GRAY;  // colour images are averaged to grey, as map_server does
  GreyImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  img.pixels.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, img.pixels.data(), 0, nullptr) == 0) {
    const std::string why = image.message;
    png_image_free(&image);
    return MakeError(ErrorCode::kInvalidArgument, path + ": cannot decode PNG: " + why);
  }
  return img;
}

}  // namespace

Status WriteRosMap(const RosMap& map, const std::string& stem) {
  const std::string pgm_path = stem + ".pgm";
  const std::string image_name = std::filesystem::path(pgm_path).filename().string();
  std::string pgm = "P5\n# CREATOR: nxtmap " + Format("%.3f", map.resolution_m()) + " m/pix\n" +
                    std::to_string(map.width()) + " " + std::to_string(map.height()) + "\n255\n";
  const std::size_t header = pgm.size();
  pgm.resize(header +
             static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()));
  std::size_t o = header;
  for (int iy = map.height() - 1; iy >= 0; --iy) {  // top row first
    for (int ix = 0; ix < map.width(); ++ix) pgm[o++] = static_cast<char>(PixelOf(map.At(ix, iy)));
  }
  if (Status s = WriteStringAtomically(pgm_path, pgm); !s.ok()) return s;

  const std::string yaml =
      "image: " + image_name + "\nresolution: " + Format("%.6f", map.resolution_m()) +
      "\norigin: [" + Format("%.6f", map.origin().x) + ", " + Format("%.6f", map.origin().y) +
      ", 0.0]\nnegate: 0\noccupied_thresh: " + Format("%.3f", kYamlOccupiedThreshold) +
      "\nfree_thresh: " + Format("%.3f", kYamlFreeThreshold) + "\nmode: trinary\n";
  return WriteStringAtomically(stem + ".yaml", yaml);
}

Result<RosMap> ReadRosMap(const std::string& yaml_path) {
  std::string image;
  double resolution = 0.0, occ = 0.65, free = 0.196;
  int negate = 0;
  std::vector<double> origin;
  try {
    const ConfigReader r(LoadYamlFile(yaml_path), "", yaml_path);
    image = r.Require<std::string>("image");
    resolution = r.Require<double>(
        "resolution", FiniteBetween(kMinMapResolutionM, true, kMaxMapResolutionM, true));
    auto o = r.GetNumbers("origin", 3);
    if (!o) r.Fail("origin", "is required (a list of 3 numbers)");
    if (!std::isfinite((*o)[0]) || !std::isfinite((*o)[1]) || !std::isfinite((*o)[2])) {
      r.Fail("origin", "must be three finite numbers [x, y, yaw]");
    }
    origin = *o;
    negate = r.Get<int>("negate", 0, InRange(0, 1));
    occ = r.Get<double>("occupied_thresh", occ, InRange(0.0, 1.0));
    free = r.Get<double>("free_thresh", free, InRange(0.0, 1.0));
    const std::string mode = r.Get<std::string>("mode", "trinary");
    if (mode != "trinary" && mode != "scale") {
      r.Fail("mode", "only trinary and scale maps can be read, got '" + mode + "'");
    }
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  std::filesystem::path image_path(image);
  if (image_path.is_relative())
    image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  const std::string ext = image_path.extension().string();
  Result<GreyImage> grey = (ext == ".png" || ext == ".PNG") ? ReadPngGrey(image_path.string())
                                                            : ReadPgm(image_path.string());
  if (!grey.ok()) return grey.error();
  RosMap map(grey->width, grey->height, resolution, {origin[0], origin[1]});
  for (int row = 0; row < grey->height; ++row) {
    const int iy = grey->height - 1 - row;
    for (int ix = 0; ix < grey->width; ++ix) {
      const std::uint8_t x =
          grey->pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(grey->width) +
                       static_cast<std::size_t>(ix)];
      const double p = negate != 0 ? x / 255.0 : (255.0 - x) / 255.0;
      map.Set(ix, iy,
              p > occ    ? CellClass::kOccupied
              : p < free ? CellClass::kFree
                         : CellClass::kUnknown);
    }
  }
  return map;
}

}  // namespace nxtmap::app
