#include "gui/robot_panel.h"

#include <QFormLayout>
#include <QLabel>
#include <cmath>
#include <numbers>

#include "common/angle.h"
#include "server/app/robot/robot_link.h"

namespace nxtmap::gui {
namespace {

constexpr double kStillM = 1e-6;  // a step shorter than this is a turn on the spot

}  // namespace

WheelTurns WheelTurnsAlong(const std::vector<Pose2>& path, const protocol::Capabilities& caps) {
  WheelTurns t;
  const double deg_per_m = 360.0 / (std::numbers::pi * caps.wheel_diameter_m);
  const double half_track = caps.track_width_m / 2.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2& a = path[i - 1];
    const Pose2& b = path[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double distance = std::hypot(dx, dy);
    const double rot1 = distance > kStillM ? NormaliseAngle(std::atan2(dy, dx) - a.theta) : 0.0;
    const double rot2 = NormaliseAngle(b.theta - a.theta - rot1);
    // Each turn on the spot moves the wheels opposite ways; the straight part both alike.
    t.left_deg += (distance - (rot1 + rot2) * half_track) * deg_per_m;
    t.right_deg += (distance + (rot1 + rot2) * half_track) * deg_per_m;
  }
  return t;
}

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("robot_panel");
  auto* form = new QFormLayout(this);
  const auto make = [&](const QString& title, const char* name, const QString& tip) {
    auto* l = new QLabel(this);
    l->setObjectName(name);
    l->setToolTip(tip);
    form->addRow(title, l);
    return l;
  };
  battery_ = make(tr("Battery"), "robot_battery", tr("From the robot's battery report (every 30 s)"));
  range_ = make(tr("Last sonar range"), "robot_range", tr("The last reading of the last sweep"));
  wheels_ = make(tr("Wheels"), "robot_wheels",
                 tr("Degrees each wheel turned, as the robot's reported poses imply (left, right)"));
  rtt_ = make(tr("Link RTT"), "robot_rtt", tr("The link's smoothed round-trip time"));
  Clear();
}

void RobotPanel::Clear() {
  battery_->setText(tr("-"));
  battery_->setStyleSheet(QString());
  range_->setText(tr("-"));
  wheels_->setText(tr("-"));
  rtt_->setText(tr("-"));
  capabilities_ = {};
}

void RobotPanel::SetLink(const host::LinkReport& r) {
  if (r.capabilities) capabilities_ = *r.capabilities;
  if (r.battery_v) {
    const bool low = *r.battery_v < app::kLowBatteryV;
    battery_->setText(low ? tr("%1 V (low)").arg(*r.battery_v, 0, 'f', 2) : tr("%1 V").arg(*r.battery_v, 0, 'f', 2));
    battery_->setStyleSheet(low ? "QLabel { color: #c0141e; font-weight: bold; }" : QString());
  }
  if (r.open) {
    rtt_->setText(r.stats.smoothed_rtt_s > 0 ? tr("%1 ms").arg(r.stats.smoothed_rtt_s * 1000.0, 0, 'f', 2) : tr("-"));
  }
}

void RobotPanel::SetSnapshot(const std::shared_ptr<const host::ViewSnapshot>& v) {
  if (!v) return;
  if (!v->session->last_readings.empty()) {
    range_->setText(v->last_range_m ? tr("%1 m").arg(*v->last_range_m, 0, 'f', 3) : tr("no echo"));
  }
  const WheelTurns t = WheelTurnsAlong(v->session->odometry_path, capabilities_);
  wheels_->setText(tr("L %1 deg, R %2 deg").arg(t.left_deg, 0, 'f', 0).arg(t.right_deg, 0, 'f', 0));
}

}  // namespace nxtmap::gui
