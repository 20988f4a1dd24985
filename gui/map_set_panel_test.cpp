#include "gui/map_set_panel.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QTest>

#include "gui/gui_test_support.h"
#include "gui/map_view.h"

namespace nxtmap::gui {
namespace {

struct Panel {
  MapView view;
  MapSetPanel panel{view};
  Panel() {
    view.resize(400, 400);
    view.SetSnapshot(testing::MakeTestSnapshot(/*best_index=*/1));
    view.FitToWindow();
    panel.Refresh();
  }
  QString Text(const char* name) { return panel.findChild<QLabel*>(name)->text(); }
  void Click(const char* name) { QTest::mouseClick(panel.findChild<QPushButton*>(name), Qt::LeftButton); }
  QRgb MarkerPixel() {
    const Vec2 c = view.snapshot()->session->best_grid.geometry().CellCentre(testing::kMapMarkerCell);
    const QPointF s = view.WorldToScreen({c.x, c.y});
    return view.grab().toImage().pixel(s.toPoint()) | 0xFF000000u;
  }
};

TEST(MapSetPanelTest, StartsOnTheBestMapWithItsWeightAndNeff) {
  Panel p;
  EXPECT_EQ(p.view.shown_map(), 1u);
  EXPECT_EQ(p.Text("map_index"), "Map 2 of 3 (best)");
  EXPECT_EQ(p.Text("map_weight"), "Weight: 0.5");
  EXPECT_EQ(p.Text("map_n_eff"), "N_eff: 2.5 of 3");
  EXPECT_EQ(p.MarkerPixel(), CellColour(5.0, CellPalette::kRvizMap));  // map 1's own grid
}

TEST(MapSetPanelTest, NextPreviousAndBestChangeTheMapShownAndItsWeight) {
  Panel p;
  p.Click("next_map");
  EXPECT_EQ(p.view.shown_map(), 2u);
  EXPECT_EQ(p.Text("map_index"), "Map 3 of 3");
  EXPECT_EQ(p.Text("map_weight"), "Weight: 0.3");
  EXPECT_EQ(p.MarkerPixel(), CellColour(-5.0, CellPalette::kRvizMap));  // map 2's grid: free there

  p.Click("next_map");  // wraps around
  EXPECT_EQ(p.view.shown_map(), 0u);
  EXPECT_EQ(p.Text("map_weight"), "Weight: 0.2");

  p.Click("previous_map");
  EXPECT_EQ(p.view.shown_map(), 2u);

  p.Click("best_map");
  EXPECT_EQ(p.view.shown_map(), 1u);
  EXPECT_EQ(p.Text("map_weight"), "Weight: 0.5");
  EXPECT_EQ(p.MarkerPixel(), CellColour(5.0, CellPalette::kRvizMap));
}

TEST(MapSetPanelTest, AMapChosenByHandStaysShownThroughNewSnapshots) {
  Panel p;
  p.Click("previous_map");
  ASSERT_EQ(p.view.shown_map(), 0u);
  p.view.SetSnapshot(testing::MakeTestSnapshot(/*best_index=*/2));
  EXPECT_EQ(p.view.shown_map(), 0u);
  p.Click("best_map");
  p.view.SetSnapshot(testing::MakeTestSnapshot(/*best_index=*/0));
  EXPECT_EQ(p.view.shown_map(), 0u);  // following the best map
}

// Before the first weighted sweep "Weight 0 / N_eff 0.0" would read as a collapsed set.
TEST(MapSetPanelTest, BeforeTheFirstWeightingItSaysSo) {
  Panel p;
  auto v = std::make_shared<host::ViewSnapshot>(*p.view.snapshot());
  v->effective_sample_size = 0.0;
  p.view.SetSnapshot(v);
  p.panel.Refresh();
  EXPECT_EQ(p.Text("map_weight"), "Weight: even (not weighted yet)");
  EXPECT_EQ(p.Text("map_n_eff"), "N_eff: - (no weighted sweep yet)");
}

}  // namespace
}  // namespace nxtmap::gui
