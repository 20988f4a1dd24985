#pragma once
// Choosing the robot: a simulated arena (built in) or world file, a robot simulator or
// bridge over TCP, a serial device, or a Bluetooth address; the choice becomes the endpoint
// URI the headless server's --robot takes (protocol/transport/README.md).

#include <QWidget>
#include <string>

class QComboBox;
class QLineEdit;
class QPushButton;
class QStackedWidget;

namespace nxtmap::gui {

class RobotChooser : public QWidget {
  Q_OBJECT

 public:
  explicit RobotChooser(QWidget* parent = nullptr);

  // "sim:default", "sim:/path/world.yaml", "tcp://host:port", "serial:///dev/ttyUSB0",
  // "rfcomm://AA:BB:CC:DD:EE:FF/1".
  std::string Uri() const;
  // Shows `uri` (any of the forms above; anything else goes to the TCP field as typed).
  void SetUri(const std::string& uri);
  // Empty when the chosen robot can be tried, else what is wrong with it, for the user
  // (a Bluetooth address must be six hex pairs, a TCP endpoint a host and a port, ...).
  QString Problem() const;

 private:
  enum Kind { kArena, kWorldFile, kTcp, kSerial, kBluetooth };

  QComboBox* kind_;
  QComboBox* arena_;
  QLineEdit* text_;
  // Each kind keeps its own text: choosing Serial after TCP must not carry "host:port".
  QString texts_[5];
  int shown_kind_ = 0;
  QPushButton* browse_;
};

}  // namespace nxtmap::gui
