#include "server/app/formats/png_writer.h"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <vector>

namespace nxtmap::app {
namespace {

TEST(PngWriterTest, WritesPixelsLibpngReadsBack) {
  RgbImage image(4, 3, {10, 20, 30});
  image.Set(0, 0, {255, 0, 0});
  image.DrawLine(0, 2, 3, 2, {0, 255, 0});
  const std::string path =
      (std::filesystem::temp_directory_path() / "nxtmap_png_test.png").string();
  ASSERT_TRUE(WritePng(image, path).ok());

  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  ASSERT_NE(png_image_begin_read_from_file(&read, path.c_str()), 0);
  read.format = PNG_FORMAT_RGB;
  ASSERT_EQ(read.width, 4u);
  ASSERT_EQ(read.height, 3u);
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_NE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr), 0);
  EXPECT_EQ(pixels, image.bytes());
}

TEST(PngWriterTest, UnwritablePathIsAnError) {
  const RgbImage image(2, 2);
  const Status s = WritePng(image, "/nonexistent-dir/x.png");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("/nonexistent-dir/x.png"), std::string::npos);
}


}  // namespace
}  // namespace nxtmap::app
