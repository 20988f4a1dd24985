#pragma once
// Saving a view's maps with the headless server's own writers (server/app/formats/ros_map.h,
// map_picture.h, png_writer.h), so a map a front end saves is byte for byte what the
// headless run writes for the same grid. Nothing here overwrites: the caller checks
// ExistingFiles and asks first ("save as" never overwrites silently).

#include <string>
#include <vector>

#include "common/result.h"
#include "server/app/host/view_snapshot.h"

namespace nxtmap::host {

// The ROS map files for `stem` ("dir/map" -> dir/map.pgm, dir/map.yaml), a trailing
// ".yaml" or ".pgm" dropped.
std::string RosMapStem(const std::string& path);
std::vector<std::string> RosMapFiles(const std::string& stem);
// Which of `paths` exist already.
std::vector<std::string> ExistingFiles(const std::vector<std::string>& paths);

// Map `index`'s grid as stem.pgm + stem.yaml; kNotFound when its grid is not known.
Status SaveRosMap(const ViewSnapshot& snapshot, std::size_t index, const std::string& stem);
// Map `index` as the headless map.png picture (grid, nodes, paths, truth outline).
Status SaveMapPicture(const ViewSnapshot& snapshot, std::size_t index, const std::string& png_path);
// Copies a file (the session log); an existing `to` is replaced.
Status CopyWholeFile(const std::string& from, const std::string& to);

}  // namespace nxtmap::host
