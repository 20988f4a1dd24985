#include "server/app/formats/rgb_image.h"

#include <gtest/gtest.h>

namespace nxtmap::app {
namespace {

TEST(RgbImageTest, LinesIncludeBothEndsAndClip) {
  RgbImage image(5, 5, {0, 0, 0});
  image.DrawLine(-3, 0, 4, 4, {1, 1, 1});
  EXPECT_EQ(image.Get(4, 4), (Rgb{1, 1, 1}));
  image.DrawLine(1, 1, 3, 1, {9, 9, 9});
  EXPECT_EQ(image.Get(1, 1), (Rgb{9, 9, 9}));
  EXPECT_EQ(image.Get(2, 1), (Rgb{9, 9, 9}));
  EXPECT_EQ(image.Get(3, 1), (Rgb{9, 9, 9}));
  image.FillDisc(2, 3, 1, {5, 5, 5});
  EXPECT_EQ(image.Get(2, 4), (Rgb{5, 5, 5}));
  EXPECT_EQ(image.Get(1, 3), (Rgb{5, 5, 5}));
  EXPECT_NE(image.Get(1, 4), (Rgb{5, 5, 5}));
}

}  // namespace
}  // namespace nxtmap::app
