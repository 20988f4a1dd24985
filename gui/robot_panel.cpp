#include "gui/robot_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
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
  qRegisterMetaType<host::RobotCheck>();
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
  wheels_ = make(tr("Wheels"), "robot_wheels", QString());
  rtt_ = make(tr("Link RTT"), "robot_rtt", tr("The link's smoothed round-trip time"));
  auto* buttons = new QHBoxLayout;
  const auto button = [&](const QString& text, const char* name, host::RobotCheck check, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(name);
    b->setToolTip(tip + tr(" (while connected, before Start)"));
    connect(b, &QPushButton::clicked, this, [this, check] { emit CheckRequested(check); });
    buttons->addWidget(b);
    return b;
  };
  ping_ = button(tr("Ping sonar"), "check_ping", host::RobotCheck::kPingSonar, tr("One sonar reading"));
  turn_ = button(tr("Turn 90"), "check_turn", host::RobotCheck::kTurn90, tr("Turn 90 degrees on the spot"));
  drive_ = button(tr("Drive 0.1 m"), "check_drive", host::RobotCheck::kDrive10cm, tr("Drive 0.1 m straight ahead"));
  form->addRow(buttons);  // the whole width: three buttons do not fit beside a label
  check_ = make(tr("Last check"), "robot_check", tr("What the last check found"));
  check_->setWordWrap(true);
  SetChecksEnabled(false);
  Clear();
}

QPushButton* RobotPanel::check_button(host::RobotCheck check) const {
  switch (check) {
    case host::RobotCheck::kPingSonar: return ping_;
    case host::RobotCheck::kTurn90: return turn_;
    case host::RobotCheck::kDrive10cm: return drive_;
  }
  return nullptr;
}

void RobotPanel::SetChecksEnabled(bool enabled) {
  for (QPushButton* b : {ping_, turn_, drive_}) b->setEnabled(enabled);
}

void RobotPanel::SetCheckResult(const host::CheckResult& r) {
  check_->setText(QString::fromStdString(r.text));
  if (r.check == host::RobotCheck::kPingSonar && r.range_m) range_->setText(tr("%1 m").arg(*r.range_m, 0, 'f', 3));
}

void RobotPanel::Clear() {
  battery_->setText(tr("-"));
  battery_->setStyleSheet(QString());
  range_->setText(tr("-"));
  wheels_->setText(tr("-"));
  rtt_->setText(tr("-"));
  check_->setText(tr("-"));
  capabilities_ = {};
  tacho_.reset();
  from_poses_.reset();
  ShowWheels();
}

void RobotPanel::ShowWheels() {
  if (tacho_) {
    wheels_->setText(tr("L %1 deg, R %2 deg (tacho)").arg(tacho_->left_deg).arg(tacho_->right_deg));
    wheels_->setToolTip(tr("The wheel motors' own rotation counts in degrees (left, right), from the "
                           "robot's last tacho report, sent after each move and sweep"));
  } else if (from_poses_) {
    wheels_->setText(tr("L %1 deg, R %2 deg (from poses)")
                         .arg(from_poses_->left_deg, 0, 'f', 0)
                         .arg(from_poses_->right_deg, 0, 'f', 0));
    wheels_->setToolTip(tr("Degrees each wheel turned, as the robot's reported poses imply (left, "
                           "right): the robot sends no tacho counts of its own"));
  } else {
    wheels_->setText(tr("-"));
    wheels_->setToolTip(tr("Degrees each wheel turned (left, right): the robot's tacho counts, "
                           "or what its reported poses imply"));
  }
}

void RobotPanel::SetLink(const host::LinkReport& r) {
  if (r.capabilities) capabilities_ = *r.capabilities;
  if (r.tacho) {
    tacho_ = *r.tacho;
    ShowWheels();
  }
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
  from_poses_ = WheelTurnsAlong(v->session->odometry_path, capabilities_);
  ShowWheels();
}

}  // namespace nxtmap::gui
