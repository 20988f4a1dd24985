#include "gui/map_view.h"

#include "gui/map_decorations.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace nxtmap::gui {
namespace {

constexpr double kRobotRadius_m = 0.06;       // about the NXT robot's half width
constexpr double kHeadingSectorRad = 0.6;     // half the heading sector's angle
constexpr double kPoseArrow_m = 0.05;         // length of a map pose's arrow
constexpr double kArrowHeadRad = 2.6;         // the arrow head's barbs, from the heading
constexpr double kWheelZoomPerNotch = 1.25;   // 120 angle units = one wheel notch
constexpr double kKeyZoomStep = 1.25;         // + and -
constexpr double kMinScale = 5.0, kMaxScale = 20000.0;  // pixels per metre
constexpr double kFitMargin = 0.95;

const QColor kBackground(48, 48, 48);
const QColor kConnection(150, 150, 150);
const QColor kExplored(40, 180, 70);
const QColor kUnexplored(255, 150, 30);
const QColor kTarget(230, 30, 200);
const QColor kEstimatedPath(40, 110, 255);
const QColor kOdometryPath(230, 40, 40);
constexpr int kPathAlpha = 190;
const QColor kPoseArrow(0, 200, 220, 160);
const QColor kRobotFill(30, 60, 160, 200);
const QColor kRobotHeading(255, 230, 60);
const QColor kSonarCone(255, 255, 0, 60);
const QColor kSonarEdge(200, 160, 0);
const QColor kSonarEnd(255, 40, 40);

QPointF ToQ(Vec2 v) { return {v.x, v.y}; }

}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(200, 200);
  setFocusPolicy(Qt::StrongFocus);
}

void MapView::SetSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  image_grid_ = nullptr;
  if (snapshot_ && (follow_best_ || shown_ >= snapshot_->map_count())) shown_ = snapshot_->session->best_index;
  RebuildImage();
  if (follow_robot_) {
    CentreRobot();
  } else if (fitted_) {
    FitToWindow();
  }
  update();
}

void MapView::SetFollowRobot(bool on) {
  if (on == follow_robot_) return;
  follow_robot_ = on;
  if (on) {
    fitted_ = false;
    CentreRobot();
  }
  update();
  emit FollowRobotChanged(on);
}

void MapView::CentreRobot() {
  if (!follow_robot_ || !snapshot_ || shown_ >= snapshot_->session->maps.size()) return;
  const Pose2& r = snapshot_->session->maps[shown_].pose;
  centre_m_ = {r.x, r.y};
  update();
}

void MapView::SetShowParticles(bool on) {
  show_particles_ = on;
  update();
}

void MapView::SetShowGrid(bool on) {
  show_grid_ = on;
  update();
}

void MapView::SetShowPaths(bool on) {
  show_paths_ = on;
  update();
}

void MapView::ZoomIn() { ZoomAt(QPointF(width() / 2.0, height() / 2.0), kKeyZoomStep); }
void MapView::ZoomOut() { ZoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / kKeyZoomStep); }

void MapView::ShowMap(std::size_t index) {
  if (!snapshot_ || snapshot_->map_count() == 0) return;
  index = std::min(index, snapshot_->map_count() - 1);
  const bool changed = index != shown_;
  shown_ = index;
  follow_best_ = index == snapshot_->session->best_index;
  RebuildImage();
  CentreRobot();
  update();
  if (changed) emit ShownMapChanged(shown_);
}

void MapView::SetPalette(CellPalette palette) {
  palette_ = palette;
  image_grid_ = nullptr;
  RebuildImage();
  update();
}

void MapView::RebuildImage() {
  const OccupancyGrid* grid = snapshot_ ? snapshot_->GridOf(shown_) : nullptr;
  if (grid == nullptr) {
    // Only the best map's grid is known (a replay of an old snapshot): show it.
    grid = snapshot_ ? &snapshot_->session->best_grid : nullptr;
  }
  if (grid == image_grid_ && !image_.isNull()) return;
  image_grid_ = grid;
  image_ = grid != nullptr ? GridToImage(*grid, palette_) : QImage();
}

QPointF MapView::WorldToScreen(QPointF w) const {
  return {(w.x() - centre_m_.x()) * scale_px_per_m_ + width() / 2.0,
          height() / 2.0 - (w.y() - centre_m_.y()) * scale_px_per_m_};
}

QPointF MapView::ScreenToWorld(QPointF s) const {
  return {centre_m_.x() + (s.x() - width() / 2.0) / scale_px_per_m_,
          centre_m_.y() - (s.y() - height() / 2.0) / scale_px_per_m_};
}

void MapView::ZoomAt(QPointF anchor, double factor) {
  if (follow_robot_) anchor = QPointF(width() / 2.0, height() / 2.0);  // the robot stays centred
  const QPointF w = ScreenToWorld(anchor);
  scale_px_per_m_ = std::clamp(scale_px_per_m_ * factor, kMinScale, kMaxScale);
  // Put w back under the anchor.
  centre_m_ = {w.x() - (anchor.x() - width() / 2.0) / scale_px_per_m_,
               w.y() + (anchor.y() - height() / 2.0) / scale_px_per_m_};
  fitted_ = false;
  update();
}

void MapView::FitToWindow() {
  SetFollowRobot(false);
  fitted_ = true;
  if (!snapshot_) return;
  const GridGeometry& g = snapshot_->session->best_grid.geometry();
  const double w_m = g.width() * g.resolution_m(), h_m = g.height() * g.resolution_m();
  if (w_m <= 0.0 || h_m <= 0.0 || width() <= 0 || height() <= 0) return;
  scale_px_per_m_ = std::clamp(kFitMargin * std::min(width() / w_m, height() / h_m), kMinScale, kMaxScale);
  centre_m_ = {g.origin().x + w_m / 2.0, g.origin().y + h_m / 2.0};
  update();
}

void MapView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  if (!snapshot_) {
    painter.setPen(Qt::lightGray);
    painter.drawText(rect(), Qt::AlignCenter, tr("No session yet: choose a robot and connect"));
    return;
  }
  if (!image_.isNull() && image_grid_ != nullptr) {
    const GridGeometry& g = image_grid_->geometry();
    const QPointF top_left = WorldToScreen({g.origin().x, g.origin().y + g.height() * g.resolution_m()});
    const QPointF bottom_right = WorldToScreen({g.origin().x + g.width() * g.resolution_m(), g.origin().y});
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(QRectF(top_left, bottom_right), image_);
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  if (show_grid_) {
    const QPointF a = ScreenToWorld({0.0, double(height())}), b = ScreenToWorld({double(width()), 0.0});
    DrawMetricGrid(painter, QRectF(a, b).normalized(), scale_px_per_m_, [this](QPointF w) { return WorldToScreen(w); });
  }
  DrawOverlays(painter);
  DrawScaleBar(painter, rect(), scale_px_per_m_);
  if (show_paths_) {
    DrawLegend(painter, rect(), {{tr("estimate (best map, every pose)"), kEstimatedPath}, {tr("odometry alone"), kOdometryPath}});
  }
}

void MapView::DrawOverlays(QPainter& p) const {
  const host::ViewSnapshot& v = *snapshot_;
  const SessionSnapshot& s = *v.session;
  const double px = scale_px_per_m_;

  // Connections, then nodes.
  p.setPen(QPen(kConnection, 1.5));
  for (const auto& [a, b] : s.nodes.Connections()) {
    p.drawLine(WorldToScreen(ToQ(s.nodes.node(a).position)), WorldToScreen(ToQ(s.nodes.node(b).position)));
  }
  const double node_r = std::max(3.0, 0.1 * s.nodes.spacing_m() * px);
  for (NodeId id = 0; id < s.nodes.size(); ++id) {
    const SearchNode& n = s.nodes.node(id);
    p.setPen(QPen(Qt::black, 1.0));
    p.setBrush(n.explored ? kExplored : kUnexplored);
    p.drawEllipse(WorldToScreen(ToQ(n.position)), node_r, node_r);
  }
  if (s.target_node) {
    p.setPen(QPen(kTarget, 2.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(WorldToScreen(ToQ(s.nodes.node(*s.target_node).position)), node_r * 1.8, node_r * 1.8);
  }

  // Paths.
  // Thin and a little transparent: 180 sweeps of both paths must not hide the map.
  const auto draw_path = [&](const std::vector<Pose2>& path, QColor colour) {
    if (path.size() < 2) return;
    QPolygonF line;
    for (const Pose2& q : path) line << WorldToScreen({q.x, q.y});
    colour.setAlpha(kPathAlpha);
    p.setPen(QPen(colour, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
  };
  if (show_paths_) {
    draw_path(s.odometry_path, kOdometryPath);
    draw_path(*v.estimated_trail, kEstimatedPath);
  }

  // Every map's pose, as one batch of lines (a thousand maps paint in a few milliseconds).
  QVector<QLineF> arrows;
  arrows.reserve(show_particles_ ? static_cast<int>(3 * s.maps.size()) : 0);
  const double head = 0.4 * kPoseArrow_m;
  for (const MapSummary& m : s.maps) {
    if (!show_particles_) break;
    const double tip_x = m.pose.x + kPoseArrow_m * std::cos(m.pose.theta);
    const double tip_y = m.pose.y + kPoseArrow_m * std::sin(m.pose.theta);
    const QPointF tip = WorldToScreen({tip_x, tip_y});
    arrows.append(QLineF(WorldToScreen({m.pose.x, m.pose.y}), tip));
    for (double side : {kArrowHeadRad, -kArrowHeadRad}) {
      arrows.append(QLineF(tip, WorldToScreen({tip_x + head * std::cos(m.pose.theta + side),
                                               tip_y + head * std::sin(m.pose.theta + side)})));
    }
  }
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(QPen(kPoseArrow, 1.0));
  p.drawLines(arrows);
  p.setRenderHint(QPainter::Antialiasing, true);

  // The last sonar reading in the shown map: its cone and its endpoint.
  if (shown_ < v.last_sensor_poses.size()) {
    const Pose2& sp = v.last_sensor_poses[shown_];
    const double reach = v.last_range_m.value_or(v.sonar.range_m);
    QPolygonF cone;
    cone << WorldToScreen({sp.x, sp.y});
    constexpr int kArcSteps = 16;
    for (int i = 0; i <= kArcSteps; ++i) {
      const double a = sp.theta - v.sonar.half_angle_rad + 2.0 * v.sonar.half_angle_rad * i / kArcSteps;
      cone << WorldToScreen({sp.x + reach * std::cos(a), sp.y + reach * std::sin(a)});
    }
    p.setPen(QPen(kSonarEdge, 1.0, Qt::DashLine));
    p.setBrush(kSonarCone);
    p.drawPolygon(cone);
    if (v.last_range_m) {
      p.setPen(Qt::NoPen);
      p.setBrush(kSonarEnd);
      p.drawEllipse(WorldToScreen({sp.x + reach * std::cos(sp.theta), sp.y + reach * std::sin(sp.theta)}), 4.0, 4.0);
    }
  }

  // The robot: the shown map's pose, a disc with a heading sector.
  if (shown_ < s.maps.size()) {
    const Pose2& r = s.maps[shown_].pose;
    const QPointF c = WorldToScreen({r.x, r.y});
    const double rad = std::max(5.0, kRobotRadius_m * px);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(kRobotFill);
    p.drawEllipse(c, rad, rad);
    // Qt angles: degrees counter-clockwise on screen, which is counter-clockwise in the
    // world too because the y axis is flipped.
    const QRectF box(c.x() - rad, c.y() - rad, 2 * rad, 2 * rad);
    p.setPen(Qt::NoPen);
    p.setBrush(kRobotHeading);
    const double start_deg = (r.theta - kHeadingSectorRad) * 180.0 / M_PI;
    p.drawPie(box, static_cast<int>(std::lround(start_deg * 16.0)),
              static_cast<int>(std::lround(2.0 * kHeadingSectorRad * 180.0 / M_PI * 16.0)));
  }
}

void MapView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches != 0.0) ZoomAt(event->position(), std::pow(kWheelZoomPerNotch, notches));
  event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    dragging_ = true;
    drag_last_ = event->localPos();
    setCursor(Qt::ClosedHandCursor);
  }
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_) {
    const QPointF d = event->localPos() - drag_last_;
    drag_last_ = event->localPos();
    centre_m_ -= QPointF(d.x() / scale_px_per_m_, -d.y() / scale_px_per_m_);
    fitted_ = false;
    if (d != QPointF()) SetFollowRobot(false);  // a manual pan
    update();
  }
  emit CursorMoved(ScreenToWorld(event->localPos()));
}

void MapView::mouseReleaseEvent(QMouseEvent*) {
  dragging_ = false;
  unsetCursor();
}

void MapView::resizeEvent(QResizeEvent*) {
  if (fitted_) FitToWindow();
}

}  // namespace nxtmap::gui
