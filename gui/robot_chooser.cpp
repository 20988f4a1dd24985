#include "common/world/arenas.h"
#include "gui/robot_chooser.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>

#include "common/world/world.h"

namespace nxtmap::gui {
namespace {

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

RobotChooser::RobotChooser(QWidget* parent) : QWidget(parent) {
  kind_ = new QComboBox(this);
  kind_->setObjectName("robot_kind");
  kind_->addItems({tr("Simulated arena"), tr("Simulated world file"), tr("TCP (host:port)"),
                   tr("Serial device"), tr("Bluetooth address")});
  arena_ = new QComboBox(this);
  arena_->setObjectName("robot_arena");
  for (const std::string& name : world::BuiltInArenaNames()) arena_->addItem(QString::fromStdString(name));
  text_ = new QLineEdit(this);
  text_->setObjectName("robot_text");
  browse_ = new QPushButton(tr("Browse..."), this);

  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(arena_, 1);
  row->addWidget(text_, 1);
  row->addWidget(browse_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(kind_);
  layout->addLayout(row);

  const auto update = [this] {
    const int k = kind_->currentIndex();
    texts_[shown_kind_] = text_->text();
    text_->setText(texts_[k]);
    shown_kind_ = k;
    arena_->setVisible(k == kArena);
    text_->setVisible(k != kArena);
    browse_->setVisible(k == kWorldFile || k == kSerial);
    static const char* kHints[] = {"", "path/to/world.yaml", "127.0.0.1:4711", "/dev/ttyUSB0",
                                   "00:16:53:01:02:03/1"};
    text_->setPlaceholderText(kHints[k]);
  };
  connect(kind_, qOverload<int>(&QComboBox::currentIndexChanged), this, update);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const bool world = kind_->currentIndex() == kWorldFile;
    const QString path = QFileDialog::getOpenFileName(this, world ? tr("World file") : tr("Serial device"),
                                                      world ? QString() : QString("/dev"),
                                                      world ? tr("World files (*.yaml *.yml);;All files (*)") : QString());
    if (!path.isEmpty()) text_->setText(path);
  });
  update();
}

QString RobotChooser::Problem() const {
  const QString t = text_->text().trimmed();
  switch (kind_->currentIndex()) {
    case kArena: return {};
    case kWorldFile: return t.isEmpty() ? tr("choose a world file for the simulated robot") : QString();
    case kTcp: {
      const QString rest = t.startsWith("tcp://") ? t.mid(6) : t;
      static const QRegularExpression kHostPort("^[^:\\s]+:[0-9]{1,5}$");
      return kHostPort.match(rest).hasMatch() ? QString()
                                              : tr("TCP endpoint '%1' is not host:port, e.g. 127.0.0.1:4711").arg(rest);
    }
    case kSerial: return t.isEmpty() ? tr("type the serial device, e.g. /dev/ttyUSB0") : QString();
    case kBluetooth: {
      const QString rest = t.startsWith("rfcomm://") ? t.mid(9) : t;
      static const QRegularExpression kAddress("^([0-9A-Fa-f]{2}:){5}[0-9A-Fa-f]{2}(/[0-9]{1,2})?$");
      return kAddress.match(rest).hasMatch()
                 ? QString()
                 : tr("Bluetooth address '%1' is not six hex pairs and an optional channel, e.g. 00:16:53:01:02:03/1")
                       .arg(rest);
    }
  }
  return {};
}

std::string RobotChooser::Uri() const {
  const std::string t = text_->text().trimmed().toStdString();
  switch (kind_->currentIndex()) {
    case kArena: return "sim:" + arena_->currentText().toStdString();
    case kWorldFile: return "sim:" + t;
    case kTcp: return StartsWith(t, "tcp://") ? t : "tcp://" + t;
    case kSerial: return StartsWith(t, "serial://") ? t : "serial://" + t;
    case kBluetooth: return StartsWith(t, "rfcomm://") ? t : "rfcomm://" + t;
  }
  return t;
}

void RobotChooser::SetUri(const std::string& uri) {
  if (StartsWith(uri, "sim:")) {
    const QString world = QString::fromStdString(uri.substr(4));
    const int arena = arena_->findText(world);
    if (arena >= 0) {
      kind_->setCurrentIndex(kArena);
      arena_->setCurrentIndex(arena);
    } else {
      kind_->setCurrentIndex(kWorldFile);
      text_->setText(world);
    }
  } else if (StartsWith(uri, "serial://")) {
    kind_->setCurrentIndex(kSerial);
    text_->setText(QString::fromStdString(uri.substr(9)));
  } else if (StartsWith(uri, "rfcomm://")) {
    kind_->setCurrentIndex(kBluetooth);
    text_->setText(QString::fromStdString(uri.substr(9)));
  } else {
    kind_->setCurrentIndex(kTcp);
    text_->setText(QString::fromStdString(StartsWith(uri, "tcp://") ? uri.substr(6) : uri));
  }
}

}  // namespace nxtmap::gui
