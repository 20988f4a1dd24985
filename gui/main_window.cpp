// MainWindow: the session's control (connect, start, pause, stop, replay) through the host,
// the settings, and quitting; the docks, menus and bars are built in
// main_window_menus.cpp and main_window_session_dock.cpp, the reports shown in
// main_window_reports.cpp, the files in main_window_files.cpp.

#include "gui/main_window.h"

#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>

#include "gui/emergency_key.h"
#include "gui/gui_settings.h"
#include "gui/map_view.h"
#include "gui/qt_text.h"
#include "gui/replay_bar.h"
#include "gui/robot_chooser.h"
#include "gui/robot_panel.h"
#include "gui/window_fit.h"
#include "server/app/run/app_config.h"
#include "server/app/run/output_folder.h"
#include "server/app/run/session_outputs.h"

namespace nxtmap::gui {
namespace {

// The window's size on first start: the laptop screen's room (window_fit.h).
constexpr QSize kFirstSize = kLaptopWindowRoom;

// A fresh folder for a replay's outputs under the system's temporary folder, named after
// the log's folder: a replay never writes into the working folder.
QString FreshReplayFolder(const QString& log_path) {
  const QString stem = QFileInfo(log_path).absoluteDir().dirName();
  const QString base = QDir(QDir::tempPath()).filePath(
      "nxtmap-replays/" + stem + "-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
  std::vector<std::string> created;
  const Result<std::string> dir = app::CreateFreshFolder(base.toStdString(), created);
  return dir.ok() ? Q(*dir) : base;
}

}  // namespace

MainWindow::MainWindow(const app::RunOptions& defaults, QWidget* parent)
    : QMainWindow(parent), host_(bridge_), defaults_(defaults), settings_(OpenGuiSettings()) {
  setWindowTitle(tr("nxtmap: sonar mapping with a LEGO NXT"));
  view_ = new MapView(this);
  view_->setObjectName("map_view");
  setCentralWidget(view_);
  BuildDocks();
  BuildReplayBar();
  BuildMenus();
  BuildStatusBar();
  emergency_key_ = std::make_unique<EmergencyKey>([this] { return EmergencyStopIfRunning(); });

  connect(&bridge_, &SnapshotBridge::SnapshotReady, this, &MainWindow::OnSnapshot);
  connect(&bridge_, &SnapshotBridge::LinkChanged, this, &MainWindow::OnLink);
  connect(&bridge_, &SnapshotBridge::PhaseChanged, this, &MainWindow::OnPhase);
  connect(&bridge_, &SnapshotBridge::LogLines, this, &MainWindow::OnLogLines);
  connect(&bridge_, &SnapshotBridge::SessionEnded, this, &MainWindow::OnEnded);
  connect(&bridge_, &SnapshotBridge::ReplayProgressChanged, this, &MainWindow::OnReplayProgress);
  connect(&bridge_, &SnapshotBridge::CheckDone, this, [this](const host::CheckResult& r) {
    checking_ = false;
    robot_panel_->SetCheckResult(r);
    UpdateButtons();
  });
  connect(robot_panel_, &RobotPanel::CheckRequested, this, [this](host::RobotCheck c) {
    checking_ = host_.CheckRobot(c);
    if (!checking_) AppendLog(tr("the robot can be checked while connected, before Start"), true);
    UpdateButtons();
  });
  connect(view_, &MapView::CursorMoved, this, [this](QPointF w) {
    cursor_label_->setText(tr("x %1 m, y %2 m").arg(w.x(), 0, 'f', 3).arg(w.y(), 0, 'f', 3));
  });

  if (!defaults.config_path.empty()) LoadConfig(Q(defaults.config_path));
  ShowEffectiveConfig();
  resize(kFirstSize);
  RestoreSettings();
  UpdateButtons();
}

MainWindow::~MainWindow() = default;

void MainWindow::RestoreSettings() {
  const WindowLayout layout = ReadWindowLayout(*settings_);
  if (!layout.geometry.isEmpty()) restoreGeometry(layout.geometry);
  if (!layout.state.isEmpty()) restoreState(layout.state);
  // A geometry saved on a larger screen comes back inside this one.
  if (const QScreen* s = screen() != nullptr ? screen() : QGuiApplication::primaryScreen(); s != nullptr) {
    setGeometry(ClampToScreen(geometry(), s->availableGeometry(), minimumSizeHint()));
  }
  const ViewToggles t = ReadViewToggles(*settings_);
  seed_palette_->setChecked(t.seed_palette);
  show_particles_->setChecked(t.particles);
  show_paths_->setChecked(t.paths);
  follow_robot_->setChecked(t.follow_robot);
  show_grid_->setChecked(t.grid);
  const double speed = ReadReplaySpeed(*settings_);
  replay_bar_->SetSpeed(speed);
  host_.SetReplaySpeed(replay_bar_->speed());
}

void MainWindow::SaveSettings() {
  WriteWindowLayout(*settings_, {saveGeometry(), saveState()});
  WriteViewToggles(*settings_, {seed_palette_->isChecked(), show_particles_->isChecked(), show_paths_->isChecked(),
                                follow_robot_->isChecked(), show_grid_->isChecked()});
  WriteReplaySpeed(*settings_, replay_bar_->speed());
  settings_->sync();
}

bool MainWindow::TogglePause() {
  bool done = false;
  switch (phase_) {
    case host::HostPhase::kRunning: done = host_.Pause(); break;
    case host::HostPhase::kPaused: done = host_.Resume(); break;
    case host::HostPhase::kReplaying: done = host_.replay_paused() ? host_.Resume() : host_.Pause(); break;
    default: break;
  }
  if (done) OnPhase(host_.phase());
  return done;
}

app::RunOptions MainWindow::CurrentOptions() const {
  app::RunOptions o = defaults_;
  o.robot = robot_->Uri();
  o.config_path = config_path_;
  o.particles = particles_->value() > 0 ? std::optional<int>(particles_->value()) : std::nullopt;
  o.seed = seed_->value() > 0 ? std::optional<std::uint64_t>(seed_->value()) : std::nullopt;
  o.out_dir = out_dir_->text().trimmed().toStdString();
  o.realtime_sim = realtime_->isChecked();
  o.continue_log.clear();  // ContinueSession's alone
  return o;
}

std::optional<app::RunOptions> MainWindow::NewSessionOptions(const QString& refusal) {
  if (const QString problem = robot_->Problem(); !problem.isEmpty()) {
    AppendLog(tr("%1: %2").arg(refusal, problem), true);
    return std::nullopt;
  }
  app::RunOptions o = CurrentOptions();
  if (o.out_dir.empty()) o.out_dir = app::DefaultOutDir();
  // The command line's --overwrite was for its own folder, once: a later session in this
  // window never replaces an earlier one's outputs.
  if (const std::vector<std::string> earlier = app::EarlierSessionFiles(o.out_dir);
      !earlier.empty() && !o.overwrite) {
    AppendLog(tr("%1: the output folder %2 holds an earlier session (%3); clear the Output folder box "
                 "for a fresh folder or type another")
                  .arg(refusal, Q(o.out_dir), Q(earlier.front())),
              true);
    return std::nullopt;
  }
  return o;
}

bool MainWindow::ConnectRobot() {
  if (phase_ != host::HostPhase::kIdle) return false;
  const std::optional<app::RunOptions> o = NewSessionOptions(tr("cannot connect"));
  if (!o || !host_.Connect(*o)) return false;
  defaults_.overwrite = false;
  ClearSessionViews();
  last_out_dir_ = o->out_dir;
  last_replay_.reset();
  OnPhase(host_.phase());
  return true;
}

bool MainWindow::StartSession() {
  if (!host_.Start()) return false;
  OnPhase(host::HostPhase::kRunning);  // the host leaves kConnected at its next poll
  return true;
}

void MainWindow::EmergencyStop() {
  host_.EmergencyStop();
  OnPhase(host_.phase());
}

bool MainWindow::EmergencyStopIfRunning() {
  if (host_.phase() == host::HostPhase::kIdle) return false;
  EmergencyStop();
  return true;
}

bool MainWindow::ReplayLog(const QString& log_path, const QString& out_dir, std::optional<int> paused_at) {
  const QString out = out_dir.isEmpty() ? FreshReplayFolder(log_path) : out_dir;
  if (!host_.Replay(log_path.toStdString(), out.toStdString(), paused_at)) return false;
  ClearSessionViews();
  last_out_dir_ = out.toStdString();
  last_replay_ = {log_path, out};
  ShowReplayedConfig(log_path);
  OnPhase(host_.phase());
  return true;
}

void MainWindow::SeekReplay(int step) {
  if (phase_ == host::HostPhase::kReplaying) {
    host_.SeekReplay(step);
    return;
  }
  // After the end: the same log into the same folder (an earlier replay's outputs are the
  // replay's to replace), paused at the step sought.
  if (phase_ != host::HostPhase::kIdle || !last_replay_) return;
  const auto [log, out] = *last_replay_;
  if (!ReplayLog(log, out, step)) return;
  OnPhase(host_.phase());
}

bool MainWindow::LoadConfig(const QString& path) {
  try {
    (void)app::LoadAppConfigFile(path.toStdString());
    config_path_ = path.toStdString();
    config_label_->setText(path);
    ShowEffectiveConfig();
    AppendLog(tr("config %1 loaded").arg(path), false);
    return true;
  } catch (const ConfigError& e) {
    AppendLog(Q(e.what()), true);
    if (isVisible()) {
      auto* box = new QMessageBox(QMessageBox::Warning, tr("Bad config"), Q(e.what()), QMessageBox::Ok, this);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->setWindowModality(Qt::NonModal);
      box->show();
    }
    return false;
  }
}

QString MainWindow::log_text() const { return log_->toPlainText(); }

// Quitting while a robot is driven asks first (docs/gui.md 4.6 item 9: a long run is never
// ended silently); the answer stops and saves the session, then closes.
void MainWindow::closeEvent(QCloseEvent* event) {
  const host::HostPhase p = host_.phase();
  const bool live = p == host::HostPhase::kConnecting || p == host::HostPhase::kConnected ||
                    p == host::HostPhase::kRunning || p == host::HostPhase::kPaused;
  if (live && !quit_confirmed_) {
    event->ignore();
    if (findChild<QMessageBox*>("quit_question") != nullptr) return;
    auto* box = new QMessageBox(QMessageBox::Question, tr("Quit nxtmap?"),
                                tr("A session is %1. Quitting stops the robot and saves what was mapped so far. "
                                   "Quit?")
                                    .arg(host::ToString(p)),
                                QMessageBox::Yes | QMessageBox::No, this);
    box->setObjectName("quit_question");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::NonModal);
    box->setDefaultButton(QMessageBox::No);
    connect(box, &QMessageBox::finished, this, [this, box](int) {
      if (box->clickedButton() != box->button(QMessageBox::Yes)) return;
      quit_confirmed_ = true;
      close();
    });
    box->show();
    return;
  }
  host_.EmergencyStop();
  SaveSettings();
  event->accept();
}

}  // namespace nxtmap::gui
