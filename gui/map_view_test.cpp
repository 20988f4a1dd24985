#include "gui/map_view.h"

#include <gtest/gtest.h>

#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <vector>

#include "gui/gui_test_support.h"

namespace nxtmap::gui {
namespace {

using testing::kFreeCell;
using testing::kOccupiedCell;
using testing::kUnknownCell;

QRgb PixelAtCell(MapView& view, CellIndex c) {
  const GridGeometry& g = view.snapshot()->session->best_grid.geometry();
  const Vec2 centre = g.CellCentre(c);
  const QPointF s = view.WorldToScreen({centre.x, centre.y});
  const QImage image = view.grab().toImage();
  return image.pixel(static_cast<int>(s.x()), static_cast<int>(s.y())) | 0xFF000000u;
}

void Mouse(QWidget& w, QEvent::Type type, QPointF at, Qt::MouseButton button) {
  const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(Qt::LeftButton);
  QMouseEvent e(type, at, w.mapToGlobal(at.toPoint()), button, held, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &e);
}

struct ShownView {
  MapView view;
  ShownView() {
    view.resize(400, 400);
    view.SetSnapshot(testing::MakeTestSnapshot());
    view.FitToWindow();
  }
};

TEST(MapViewTest, PaintsOccupiedFreeAndUnknownCellsInRvizColoursWhereTheyAre) {
  ShownView v;
  EXPECT_EQ(PixelAtCell(v.view, kOccupiedCell), CellColour(5.0, CellPalette::kRvizMap));
  EXPECT_LT(qGray(PixelAtCell(v.view, kOccupiedCell)), 8);
  EXPECT_EQ(PixelAtCell(v.view, kFreeCell), CellColour(-5.0, CellPalette::kRvizMap));
  EXPECT_GT(qGray(PixelAtCell(v.view, kFreeCell)), 248);
  EXPECT_EQ(PixelAtCell(v.view, kUnknownCell), qRgb(0x70, 0x89, 0x86));
  // The cell's neighbours are not the occupied cell's colour: the picture is not shifted.
  EXPECT_NE(PixelAtCell(v.view, {kOccupiedCell.x + 1, kOccupiedCell.y}), CellColour(5.0, CellPalette::kRvizMap));
  EXPECT_NE(PixelAtCell(v.view, {kOccupiedCell.x, kOccupiedCell.y + 1}), CellColour(5.0, CellPalette::kRvizMap));
}

TEST(MapViewTest, SeedPaletteShowsOccupiedOrangeAndFreeWhite) {
  ShownView v;
  v.view.SetPalette(CellPalette::kSeed);
  EXPECT_EQ(PixelAtCell(v.view, kFreeCell), qRgb(255, 255, 255));
  const QRgb occupied = PixelAtCell(v.view, kOccupiedCell);
  EXPECT_GT(qRed(occupied), 250);
  EXPECT_NEAR(qGreen(occupied), 0x8C, 3);
  EXPECT_LT(qBlue(occupied), 5);
}

TEST(MapViewTest, GridImageIsNorthUp) {
  const auto snapshot = testing::MakeTestSnapshot();
  const QImage image = GridToImage(snapshot->session->best_grid, CellPalette::kRvizMap);
  ASSERT_EQ(image.width(), 10);
  ASSERT_EQ(image.height(), 10);
  EXPECT_EQ(image.pixel(kOccupiedCell.x, 9 - kOccupiedCell.y), CellColour(5.0, CellPalette::kRvizMap));
  EXPECT_EQ(image.pixel(kUnknownCell.x, 9 - kUnknownCell.y), kRvizUnknown);
}

TEST(MapViewTest, WheelZoomKeepsTheWorldPointUnderTheCursor) {
  ShownView v;
  const QPointF cursor(120.0, 270.0);
  const QPointF before = v.view.ScreenToWorld(cursor);
  const double scale = v.view.scale();
  QWheelEvent wheel(cursor, v.view.mapToGlobal(cursor.toPoint()), QPoint(), QPoint(0, 240), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(&v.view, &wheel);
  EXPECT_NEAR(v.view.scale(), scale * 1.25 * 1.25, 1e-9);
  const QPointF after = v.view.ScreenToWorld(cursor);
  EXPECT_NEAR(after.x(), before.x(), 1e-9);
  EXPECT_NEAR(after.y(), before.y(), 1e-9);
  // Other points moved: the scale did change around the cursor.
  EXPECT_GT(std::abs(v.view.ScreenToWorld({300.0, 100.0}).x() - before.x()), 0.01);

  // Zooming out again brings the scale back, the cursor point still fixed.
  QWheelEvent back(cursor, v.view.mapToGlobal(cursor.toPoint()), QPoint(), QPoint(0, -240), Qt::NoButton,
                   Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(&v.view, &back);
  EXPECT_NEAR(v.view.scale(), scale, 1e-9);
  EXPECT_NEAR(v.view.ScreenToWorld(cursor).x(), before.x(), 1e-9);
}

TEST(MapViewTest, DraggingPansByTheMouseMovement) {
  ShownView v;
  const QPointF start(200.0, 200.0);
  const QPointF world = v.view.ScreenToWorld(start);
  Mouse(v.view, QEvent::MouseButtonPress, start, Qt::LeftButton);
  Mouse(v.view, QEvent::MouseMove, {215.0, 190.0}, Qt::NoButton);
  Mouse(v.view, QEvent::MouseMove, {230.0, 180.0}, Qt::NoButton);
  Mouse(v.view, QEvent::MouseButtonRelease, {230.0, 180.0}, Qt::LeftButton);
  const QPointF moved = v.view.WorldToScreen(world);
  EXPECT_NEAR(moved.x(), 230.0, 1e-6);
  EXPECT_NEAR(moved.y(), 180.0, 1e-6);
}

TEST(MapViewTest, FitToWindowShowsTheWholeGrid) {
  ShownView v;
  v.view.ZoomAt({10.0, 10.0}, 8.0);
  v.view.FitToWindow();
  const QPointF lower_left = v.view.WorldToScreen({0.0, 0.0});
  const QPointF upper_right = v.view.WorldToScreen({1.0, 1.0});
  EXPECT_GE(lower_left.x(), 0.0);
  EXPECT_LE(lower_left.y(), 400.0);
  EXPECT_LE(upper_right.x(), 400.0);
  EXPECT_GE(upper_right.y(), 0.0);
  EXPECT_GT(upper_right.x() - lower_left.x(), 350.0);  // and fills most of the window
}

TEST(MapViewTest, CursorPositionIsAnnouncedInMetres) {
  ShownView v;
  QPointF last;
  QObject::connect(&v.view, &MapView::CursorMoved, [&](QPointF w) { last = w; });
  const QPointF target = v.view.WorldToScreen({0.25, 0.75});
  Mouse(v.view, QEvent::MouseMove, target, Qt::NoButton);
  EXPECT_NEAR(last.x(), 0.25, 0.01);
  EXPECT_NEAR(last.y(), 0.75, 0.01);
}

// The test snapshot with every map's pose moved to (x, y).
std::shared_ptr<const host::ViewSnapshot> SnapshotWithRobotAt(double x, double y) {
  auto v = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  auto session = std::make_shared<SessionSnapshot>(*v->session);
  for (MapSummary& m : session->maps) m.pose = Pose2{x, y, 0.5};
  v->session = session;
  return v;
}

TEST(MapViewTest, FollowRobotKeepsTheRobotCentredAndAPanTurnsItOff) {
  ShownView v;
  v.view.ZoomAt({50.0, 50.0}, 3.0);  // somewhere else, zoomed in
  const double scale = v.view.scale();
  std::vector<bool> announced;
  QObject::connect(&v.view, &MapView::FollowRobotChanged, [&](bool on) { announced.push_back(on); });

  v.view.SetFollowRobot(true);
  EXPECT_NEAR(v.view.centre().x(), 0.5, 1e-9);
  EXPECT_NEAR(v.view.centre().y(), 0.5, 1e-9);
  v.view.SetSnapshot(SnapshotWithRobotAt(0.7, 0.3));
  EXPECT_NEAR(v.view.centre().x(), 0.7, 1e-9);
  EXPECT_NEAR(v.view.centre().y(), 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(v.view.scale(), scale);  // the zoom is kept
  v.view.ZoomIn();                          // zooms about the robot
  EXPECT_NEAR(v.view.centre().x(), 0.7, 1e-9);
  EXPECT_GT(v.view.scale(), scale);

  // A manual pan: following stops, and the view stays where the user put it.
  Mouse(v.view, QEvent::MouseButtonPress, {200.0, 200.0}, Qt::LeftButton);
  Mouse(v.view, QEvent::MouseMove, {240.0, 220.0}, Qt::NoButton);
  Mouse(v.view, QEvent::MouseButtonRelease, {240.0, 220.0}, Qt::LeftButton);
  EXPECT_FALSE(v.view.follow_robot());
  const QPointF panned = v.view.centre();
  EXPECT_GT(std::abs(panned.x() - 0.7), 0.01);
  v.view.SetSnapshot(SnapshotWithRobotAt(0.2, 0.8));
  EXPECT_EQ(v.view.centre(), panned);
  EXPECT_EQ(announced, (std::vector<bool>{true, false}));
}

TEST(MapViewTest, TurningFollowOffLeavesTheViewWhereItIs) {
  ShownView v;
  v.view.SetFollowRobot(true);
  v.view.SetSnapshot(SnapshotWithRobotAt(0.7, 0.3));
  v.view.SetFollowRobot(false);
  v.view.SetSnapshot(SnapshotWithRobotAt(0.2, 0.8));
  EXPECT_NEAR(v.view.centre().x(), 0.7, 1e-9);
  EXPECT_NEAR(v.view.centre().y(), 0.3, 1e-9);
}

TEST(MapViewTest, KeyboardZoomStepsAboutTheCentreAndIsUndone) {
  ShownView v;
  const QPointF centre = v.view.centre();
  const double scale = v.view.scale();
  v.view.ZoomIn();
  EXPECT_NEAR(v.view.scale(), scale * 1.25, 1e-9);
  v.view.ZoomOut();
  EXPECT_NEAR(v.view.scale(), scale, 1e-9);
  EXPECT_NEAR(v.view.centre().x(), centre.x(), 1e-9);
  EXPECT_NEAR(v.view.centre().y(), centre.y(), 1e-9);
}

TEST(MapViewTest, HiddenPosesAndPathsAreNotPainted) {
  ShownView v;
  auto snapshot = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  auto session = std::make_shared<SessionSnapshot>(*snapshot->session);
  // A path across the free cell, far from the robot; it paints over the cell's white.
  const Vec2 free = session->best_grid.geometry().CellCentre(kFreeCell);
  snapshot->estimated_trail = std::make_shared<const std::vector<Pose2>>(
      std::vector<Pose2>{Pose2{free.x - 0.2, free.y, 0.0}, Pose2{free.x + 0.2, free.y, 0.0}});
  const QRgb free_colour = PixelAtCell(v.view, kFreeCell);  // no path yet
  snapshot->session = session;
  v.view.SetSnapshot(snapshot);
  EXPECT_NE(PixelAtCell(v.view, kFreeCell), free_colour);
  v.view.SetShowPaths(false);
  EXPECT_EQ(PixelAtCell(v.view, kFreeCell), free_colour);

  // Map 0's pose arrow, away from the robot (map 1's pose): painted only when shown.
  session->maps[0].pose = Pose2{0.2, 0.2, 0.0};
  v.view.SetSnapshot(snapshot);
  const QImage with_poses = v.view.grab().toImage();
  v.view.SetShowParticles(false);
  const QImage without_poses = v.view.grab().toImage();
  EXPECT_NE(with_poses, without_poses);
  const QPointF arrow = v.view.WorldToScreen({0.2 + 0.025, 0.2});
  int differing = 0;
  for (int dx = -2; dx <= 2; ++dx) {
    for (int dy = -2; dy <= 2; ++dy) {
      const QPoint at(static_cast<int>(arrow.x()) + dx, static_cast<int>(arrow.y()) + dy);
      if (with_poses.pixel(at) != without_poses.pixel(at)) ++differing;
    }
  }
  EXPECT_GT(differing, 0);
}

}  // namespace
}  // namespace nxtmap::gui
