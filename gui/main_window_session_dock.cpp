// MainWindow's session dock: the robot, the session's options, the config and its
// parameters, and the control buttons with the emergency stop, wired to the host.

#include <QCheckBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include "gui/gui_settings.h"
#include "gui/main_window.h"
#include "gui/qt_text.h"
#include "gui/robot_chooser.h"
#include "server/app/run/app_config.h"

namespace nxtmap::gui {
namespace {

constexpr int kMaxParticles = 100000;
constexpr int kMaxSeed = 1'000'000'000;
constexpr int kParametersMinHeight = 120;

}  // namespace

// The robot, the options and the config scroll; the control buttons with the emergency stop
// stay in sight under them, however small the window.
QWidget* MainWindow::BuildSessionDock() {
  auto* dock = new QWidget(this);
  auto* outer = new QVBoxLayout(dock);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* panel = new QWidget(dock);
  auto* layout = new QVBoxLayout(panel);
  auto* robot_box = new QGroupBox(tr("Robot"), panel);
  auto* robot_layout = new QVBoxLayout(robot_box);
  robot_ = new RobotChooser(robot_box);
  robot_->SetUri(defaults_.robot.empty() ? "sim:default" : defaults_.robot);
  robot_layout->addWidget(robot_);
  layout->addWidget(robot_box);
  layout->addWidget(BuildOptionsBox(panel));
  layout->addWidget(BuildConfigBox(panel), 1);
  auto* scroll = new QScrollArea(dock);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(panel);
  outer->addWidget(scroll, 1);
  outer->addWidget(BuildControlBox(dock));
  return dock;
}

QWidget* MainWindow::BuildOptionsBox(QWidget* parent) {
  auto* options_box = new QGroupBox(tr("Options"), parent);
  auto* form = new QFormLayout(options_box);
  particles_ = new QSpinBox(options_box);
  particles_->setObjectName("particles");
  particles_->setRange(0, kMaxParticles);
  particles_->setSpecialValueText(tr("from the config"));
  particles_->setValue(defaults_.particles.value_or(0));
  seed_ = new QSpinBox(options_box);
  seed_->setObjectName("seed");
  seed_->setRange(0, kMaxSeed);
  seed_->setSpecialValueText(tr("from the config"));
  seed_->setValue(defaults_.seed ? static_cast<int>(*defaults_.seed) : 0);
  out_dir_ = new QLineEdit(Q(defaults_.out_dir), options_box);
  out_dir_->setObjectName("out_dir");
  out_dir_->setPlaceholderText("out/session-YYYYmmdd-HHMMSS");
  realtime_ = new QCheckBox(tr("simulated motions take real time"), options_box);
  realtime_->setChecked(defaults_.realtime_sim);
  connect(particles_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { ShowEffectiveConfig(); });
  connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { ShowEffectiveConfig(); });
  form->addRow(tr("Maps"), particles_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Output folder"), out_dir_);
  form->addRow(QString(), realtime_);
  return options_box;
}

QWidget* MainWindow::BuildConfigBox(QWidget* parent) {
  auto* config_box = new QGroupBox(tr("Config"), parent);
  auto* config_layout = new QVBoxLayout(config_box);
  config_label_ = new QLabel(tr("built-in defaults"), config_box);
  config_label_->setWordWrap(true);
  load_config_ = new QPushButton(tr("Load config..."), config_box);
  parameters_ = new QPlainTextEdit(config_box);
  parameters_->setObjectName("parameters");
  parameters_->setReadOnly(true);
  parameters_->setMinimumHeight(kParametersMinHeight);
  config_layout->addWidget(config_label_);
  config_layout->addWidget(load_config_);
  config_layout->addWidget(parameters_, 1);
  connect(load_config_, &QPushButton::clicked, this, [this] {
    AskForFile(false, tr("Load config"), LastFolder(*settings_, FolderKind::kConfig),
               tr("YAML (*.yaml *.yml);;All files (*)"), [this](const QString& path) {
                 RememberFolder(*settings_, FolderKind::kConfig, path);
                 LoadConfig(path);
               });
  });
  return config_box;
}

// What the Config box shows is what the session will run with: the Maps and Seed boxes
// override the file, as they do when the session starts (app::ApplyRunOverrides).
void MainWindow::ShowEffectiveConfig() {
  if (config_before_replay_) return;  // a replay shows its own log's config
  app::AppConfig config;
  try {
    if (!config_path_.empty()) config = app::LoadAppConfigFile(config_path_);
  } catch (const ConfigError& e) {
    parameters_->setPlainText(Q(e.what()));
    return;
  }
  const app::RunOptions o = CurrentOptions();
  if (Status s = app::ApplyRunOverrides(config, o.particles, o.seed); !s.ok()) {
    parameters_->setPlainText(Q(s.error().message));
    return;
  }
  parameters_->setPlainText(Q(app::AppConfigToYaml(config)));
}

QWidget* MainWindow::BuildControlBox(QWidget* parent) {
  auto* buttons = new QGroupBox(tr("Control"), parent);
  auto* grid = new QGridLayout(buttons);
  const auto make = [&](const QString& text, const char* name, int row, int col) {
    auto* b = new QPushButton(text, buttons);
    b->setObjectName(name);
    grid->addWidget(b, row, col);
    return b;
  };
  connect_ = make(tr("Connect"), "connect", 0, 0);
  disconnect_ = make(tr("Disconnect"), "disconnect", 0, 1);
  start_ = make(tr("Start"), "start", 1, 0);
  stop_ = make(tr("Stop"), "stop", 1, 1);
  pause_ = make(tr("Pause"), "pause", 2, 0);
  resume_ = make(tr("Resume"), "resume", 2, 1);
  pause_->setToolTip(
      tr("Pause the session after the robot's current command, or the replay before its next step (Space)"));
  resume_->setToolTip(tr("Resume the paused session or replay (Space)"));
  estop_ = new QPushButton(tr("EMERGENCY STOP"), buttons);
  estop_->setObjectName("emergency_stop");
  estop_->setStyleSheet("QPushButton { background: #c0141e; color: white; font-weight: bold; padding: 8px; }");
  // Esc is caught for the whole application (emergency_key.h), not as this button's
  // shortcut: a shortcut would wait out the button's click animation and not reach dialogs.
  estop_->setToolTip(tr("Always available (Esc): cuts the robot's command short, stops it, saves everything"));
  grid->addWidget(estop_, 3, 0, 1, 2);

  connect(connect_, &QPushButton::clicked, this, &MainWindow::ConnectRobot);
  // Each button shows the host's new phase at once; its reports follow.
  connect(disconnect_, &QPushButton::clicked, this, [this] {
    if (host_.Disconnect()) OnPhase(host_.phase());
  });
  connect(start_, &QPushButton::clicked, this, &MainWindow::StartSession);
  connect(pause_, &QPushButton::clicked, this, [this] {
    if (host_.Pause()) OnPhase(host_.phase());
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    if (host_.Resume()) OnPhase(host_.phase());
  });
  connect(stop_, &QPushButton::clicked, this, [this] {
    if (host_.Stop()) OnPhase(host_.phase());
  });
  connect(estop_, &QPushButton::clicked, this, &MainWindow::EmergencyStop);
  return buttons;
}

}  // namespace nxtmap::gui
