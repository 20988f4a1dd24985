#include "server/app/host/map_files.h"

#include <filesystem>

#include "server/app/formats/map_picture.h"
#include "server/app/formats/png_writer.h"
#include "server/app/formats/ros_map.h"
#include "server/app/run/session_outputs.h"

namespace nxtmap::host {
namespace {

Result<const OccupancyGrid*> GridFor(const ViewSnapshot& snapshot, std::size_t index) {
  const OccupancyGrid* grid = snapshot.GridOf(index);
  if (grid == nullptr) {
    return MakeError(ErrorCode::kNotFound, "map " + std::to_string(index) + ": its grid is not known");
  }
  return grid;
}

}  // namespace

std::string RosMapStem(const std::string& path) {
  std::filesystem::path p(path);
  if (p.extension() == ".yaml" || p.extension() == ".pgm") p.replace_extension();
  return p.string();
}

std::vector<std::string> RosMapFiles(const std::string& stem) { return {stem + ".pgm", stem + ".yaml"}; }

std::vector<std::string> ExistingFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> existing;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) existing.push_back(p);
  }
  return existing;
}

Status SaveRosMap(const ViewSnapshot& snapshot, std::size_t index, const std::string& stem) {
  Result<const OccupancyGrid*> grid = GridFor(snapshot, index);
  if (!grid.ok()) return grid.error();
  return app::WriteRosMap(app::ToRosMap(**grid), stem);
}

Status SaveMapPicture(const ViewSnapshot& snapshot, std::size_t index, const std::string& png_path) {
  Result<const OccupancyGrid*> grid = GridFor(snapshot, index);
  if (!grid.ok()) return grid.error();
  const SessionSnapshot& s = *snapshot.session;
  app::MapPictureInput in;
  in.grid = *grid;
  in.nodes = &s.nodes;
  in.current_node = s.current_node;
  in.estimated_path = s.estimated_path;
  in.odometry_path = s.odometry_path;
  in.world = snapshot.world.get();
  return app::WritePng(app::DrawMapPicture(in), png_path);
}

Status CopyWholeFile(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) return MakeError(ErrorCode::kIo, "copying " + from + " to " + to + ": " + ec.message());
  return {};
}

}  // namespace nxtmap::host
