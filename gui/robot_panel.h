#pragma once
// The robot's health at a glance (docs/gui.md 4.6 item 6, after leJOS's panels of the last
// move and the last readings): the battery from the robot's own BATTERY_REPORT, the last
// sonar range, how far each wheel has turned (the robot's own TACHO_REPORT counts when it
// sends them, else what its reported poses imply, each labelled), and the link's round-trip time; and buttons
// to check the robot before mapping (ping the sonar once, turn 90 degrees, drive 0.1 m;
// server/app/host/robot_check.h), enabled only while connected with no session. Fed by
// the host's link reports, the view's snapshots and the checks' results.

#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "server/app/host/host_sink.h"
#include "server/app/host/view_snapshot.h"

class QLabel;
class QPushButton;

namespace nxtmap::gui {

// How far each wheel has turned, in degrees, along `odometry_path` driven as
// rotate-translate-rotate between its poses with the robot's wheels (`capabilities`):
// the counts that path implies, shown for a robot that reports no counts of its own.
struct WheelTurns {
  double left_deg = 0.0;
  double right_deg = 0.0;
};
WheelTurns WheelTurnsAlong(const std::vector<Pose2>& odometry_path, const protocol::Capabilities& capabilities);

class RobotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RobotPanel(QWidget* parent = nullptr);

  void SetLink(const host::LinkReport& report);
  void SetSnapshot(const std::shared_ptr<const host::ViewSnapshot>& snapshot);
  // Back to "-" everywhere (a new connection or replay).
  void Clear();
  // A check's result: its text, and the range of a sonar ping.
  void SetCheckResult(const host::CheckResult& result);
  // The check buttons (the window enables them while connected, before Start).
  void SetChecksEnabled(bool enabled);

  QLabel* battery_label() const { return battery_; }
  QLabel* range_label() const { return range_; }
  QLabel* wheels_label() const { return wheels_; }
  QLabel* rtt_label() const { return rtt_; }
  QLabel* check_label() const { return check_; }
  QPushButton* check_button(host::RobotCheck check) const;

 signals:
  void CheckRequested(nxtmap::host::RobotCheck check);

 private:
  QLabel* battery_ = nullptr;
  QLabel* range_ = nullptr;
  QLabel* wheels_ = nullptr;
  QLabel* rtt_ = nullptr;
  QLabel* check_ = nullptr;
  QPushButton *ping_ = nullptr, *turn_ = nullptr, *drive_ = nullptr;
  protocol::Capabilities capabilities_;
  // The robot's last TACHO_REPORT, and the turns its poses imply: the first is shown when
  // there is one.
  std::optional<protocol::TachoReport> tacho_;
  std::optional<WheelTurns> from_poses_;
  void ShowWheels();
};

}  // namespace nxtmap::gui

Q_DECLARE_METATYPE(nxtmap::host::RobotCheck)
