#include "server/app/formats/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

#include "server/app/formats/atomic_file.h"

namespace nxtmap::app {
namespace {

// libpng reports errors by longjmp; keep this function free of objects with destructors
// between setjmp and the calls that may jump.
bool EncodeTo(std::FILE* file, const RgbImage& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {  // NOLINT: libpng's error mechanism
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Status WritePng(const RgbImage& image, const std::string& path) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height()));
  // libpng takes non-const row pointers but only reads them when writing.
  auto* base = const_cast<std::uint8_t*>(image.bytes().data());  // NOLINT
  for (int y = 0; y < image.height(); ++y) {
    rows[static_cast<std::size_t>(y)] =
        base + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width()) * 3;
  }
  return WriteFileAtomically(path, [&](std::FILE* file) -> Status {
    if (!EncodeTo(file, image, rows)) return MakeError(ErrorCode::kIo, "libpng failed on " + path);
    return {};
  });
}

}  // namespace nxtmap::app
