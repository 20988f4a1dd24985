#pragma once
// Encodes an RgbImage as an 8-bit RGB PNG with libpng.

#include <string>

#include "common/result.h"
#include "server/app/formats/rgb_image.h"

namespace nxtmap::app {

// Writes `image` to `path` atomically (a temporary file beside it, then a rename), so a
// reader never sees half a picture and a crash leaves the previous one intact.
Status WritePng(const RgbImage& image, const std::string& path);

}  // namespace nxtmap::app
