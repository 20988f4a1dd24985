#include "gui/map_decorations.h"

#include <gtest/gtest.h>

#include "gui/gui_test_support.h"
#include "gui/map_view.h"

namespace nxtmap::gui {
namespace {

TEST(MapDecorationsTest, TheScaleBarIsTheLongestRoundLengthThatFits) {
  EXPECT_DOUBLE_EQ(ScaleBarLength_m(200.0, 160.0), 0.5);   // 100 px
  EXPECT_DOUBLE_EQ(ScaleBarLength_m(100.0, 160.0), 1.0);   // 100 px
  EXPECT_DOUBLE_EQ(ScaleBarLength_m(1000.0, 160.0), 0.1);  // 100 px
  EXPECT_DOUBLE_EQ(ScaleBarLength_m(30.0, 160.0), 5.0);    // 150 px
  EXPECT_EQ(MetresText(0.5), "50 cm");
  EXPECT_EQ(MetresText(2.0), "2 m");
}

TEST(MapDecorationsTest, GridLinesAreARoundLengthApartAndNotCrowded) {
  EXPECT_DOUBLE_EQ(GridSpacing_m(200.0, 40.0), 0.2);   // 40 px
  EXPECT_DOUBLE_EQ(GridSpacing_m(150.0, 40.0), 0.5);   // 75 px
  EXPECT_DOUBLE_EQ(GridSpacing_m(1000.0, 40.0), 0.05);
}

TEST(MapDecorationsTest, TheMapViewDrawsTheGridOnlyWhenAsked) {
  MapView view;
  view.resize(400, 400);
  view.SetSnapshot(testing::MakeTestSnapshot());
  view.FitToWindow();
  const QImage without = view.grab().toImage();
  view.SetShowGrid(true);
  const QImage with = view.grab().toImage();
  EXPECT_NE(without, with);
  view.SetShowGrid(false);
  EXPECT_EQ(view.grab().toImage(), without);
}

}  // namespace
}  // namespace nxtmap::gui
