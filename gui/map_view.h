#pragma once
// The map view: the occupancy grid of the selected map, painted with QPainter from a
// QImage of the grid (no OpenGL, so it paints offscreen too), with the search nodes and
// their remaining connections, the estimated and odometry paths, every map's pose as a
// small arrow, the robot (the shown map's pose) as a disc with a heading sector, and the
// last sonar reading as its cone and endpoint; a scale bar, a legend of the paths and an
// optional metric grid (map_decorations.h). The estimated path goes through the best map's
// pose after every robot request (host::ViewSnapshot::estimated_trail). The wheel zooms around the cursor, dragging
// pans, FitToWindow shows the whole grid; the cursor's world position is announced in
// metres. World y points up on screen. Following the robot keeps the robot (the shown map's
// pose) at the centre through later snapshots; a manual pan or a fit turns it off. The
// maps' pose arrows and the two paths can be hidden.

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <memory>

#include "gui/cell_palette.h"
#include "server/app/host/view_snapshot.h"

namespace nxtmap::gui {

class MapView : public QWidget {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  // Shows `snapshot` (null: nothing); the map shown stays the same index when it exists.
  void SetSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot);
  const std::shared_ptr<const host::ViewSnapshot>& snapshot() const { return snapshot_; }
  // The map whose grid and pose are shown; clamped to the set. Showing the best map makes
  // the view follow the best map through later snapshots.
  void ShowMap(std::size_t index);
  std::size_t shown_map() const { return shown_; }

  void SetPalette(CellPalette palette);
  CellPalette palette() const { return palette_; }

  // Pixels per metre, and the mapping between the widget's pixels and world metres.
  double scale() const { return scale_px_per_m_; }
  QPointF WorldToScreen(QPointF world) const;
  QPointF ScreenToWorld(QPointF screen) const;
  // Multiplies the scale by `factor`, keeping the world point under `screen_anchor` still.
  void ZoomAt(QPointF screen_anchor, double factor);
  // Zooms by one step around the widget's centre (the keyboard's + and -).
  void ZoomIn();
  void ZoomOut();
  // Shows the whole grid; the view then follows resizes until the user zooms or pans.
  // Turns following the robot off.
  void FitToWindow();
  QPointF centre() const { return centre_m_; }

  // Centres the robot now and after every snapshot, keeping the scale; off leaves the
  // view where it is.
  void SetFollowRobot(bool on);
  bool follow_robot() const { return follow_robot_; }
  void SetShowParticles(bool on);
  bool show_particles() const { return show_particles_; }
  void SetShowPaths(bool on);
  bool show_paths() const { return show_paths_; }
  // The metric grid under the overlays (the scale bar is always drawn).
  void SetShowGrid(bool on);
  bool show_grid() const { return show_grid_; }

 signals:
  void CursorMoved(QPointF world_m);
  void ShownMapChanged(std::size_t index);
  void FollowRobotChanged(bool on);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void RebuildImage();
  void DrawOverlays(class QPainter& painter) const;
  // Centres the shown map's pose (when following it and there is one).
  void CentreRobot();

  std::shared_ptr<const host::ViewSnapshot> snapshot_;
  std::size_t shown_ = 0;
  bool follow_best_ = true;  // the shown map is the best one, whichever index it has
  CellPalette palette_ = CellPalette::kRvizMap;
  QImage image_;             // the shown grid, one pixel a cell
  const OccupancyGrid* image_grid_ = nullptr;  // what image_ was built from
  double scale_px_per_m_ = 200.0;
  QPointF centre_m_{0.0, 0.0};  // the world point at the widget's centre
  bool fitted_ = true;          // follow the grid's bounds until the user zooms or pans
  bool follow_robot_ = false;
  bool show_particles_ = true;
  bool show_paths_ = true;
  bool show_grid_ = false;
  bool dragging_ = false;
  QPointF drag_last_;
};

}  // namespace nxtmap::gui
