// MainWindow: its docks, the session's control (connect, start, pause, stop, replay) through
// the host, and what the window shows of the host's reports; the other parts are in
// main_window_session_dock.cpp, main_window_menus.cpp and main_window_files.cpp.

#include "gui/main_window.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>

#include "gui/gui_settings.h"
#include "gui/map_set_panel.h"
#include "gui/map_view.h"
#include "gui/qt_text.h"
#include "gui/replay_bar.h"
#include "gui/robot_chooser.h"
#include "server/app/formats/session_log.h"
#include "server/app/run/app_config.h"
#include "server/app/run/session_outputs.h"

namespace nxtmap::gui {
namespace {

constexpr int kMaxLogBlocks = 10000;

}  // namespace

MainWindow::MainWindow(const app::RunOptions& defaults, QWidget* parent)
    : QMainWindow(parent), host_(bridge_), defaults_(defaults), settings_(OpenGuiSettings()) {
  setWindowTitle(tr("nxtmap: sonar mapping with a LEGO NXT"));
  view_ = new MapView(this);
  view_->setObjectName("map_view");
  setCentralWidget(view_);

  auto* session_dock = new QDockWidget(tr("Session"), this);
  session_dock->setObjectName("session_dock");
  session_dock->setWidget(BuildSessionDock());
  addDockWidget(Qt::RightDockWidgetArea, session_dock);

  auto* maps_dock = new QDockWidget(tr("Map set"), this);
  maps_dock->setObjectName("maps_dock");
  map_set_ = new MapSetPanel(*view_, maps_dock);
  maps_dock->setWidget(map_set_);
  addDockWidget(Qt::RightDockWidgetArea, maps_dock);

  auto* log_dock = new QDockWidget(tr("Log"), this);
  log_dock->setObjectName("log_dock");
  log_ = new QPlainTextEdit(log_dock);
  log_->setObjectName("log");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(kMaxLogBlocks);
  log_dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock);

  BuildReplayBar();
  BuildMenus();
  BuildStatusBar();

  connect(&bridge_, &SnapshotBridge::SnapshotReady, this, &MainWindow::OnSnapshot);
  connect(&bridge_, &SnapshotBridge::LinkChanged, this, &MainWindow::OnLink);
  connect(&bridge_, &SnapshotBridge::PhaseChanged, this, &MainWindow::OnPhase);
  connect(&bridge_, &SnapshotBridge::LogLines, this, &MainWindow::OnLogLines);
  connect(&bridge_, &SnapshotBridge::SessionEnded, this, &MainWindow::OnEnded);
  connect(&bridge_, &SnapshotBridge::ReplayProgressChanged, this, &MainWindow::OnReplayProgress);
  connect(view_, &MapView::CursorMoved, this, [this](QPointF w) {
    cursor_label_->setText(tr("x %1 m, y %2 m").arg(w.x(), 0, 'f', 3).arg(w.y(), 0, 'f', 3));
  });

  if (!defaults.config_path.empty()) LoadConfig(Q(defaults.config_path));
  resize(1280, 800);
  RestoreSettings();
  UpdateButtons();
}

MainWindow::~MainWindow() = default;

void MainWindow::RestoreSettings() {
  const WindowLayout layout = ReadWindowLayout(*settings_);
  if (!layout.geometry.isEmpty()) restoreGeometry(layout.geometry);
  if (!layout.state.isEmpty()) restoreState(layout.state);
  const ViewToggles t = ReadViewToggles(*settings_);
  seed_palette_->setChecked(t.seed_palette);
  show_particles_->setChecked(t.particles);
  show_paths_->setChecked(t.paths);
  follow_robot_->setChecked(t.follow_robot);
  const double speed = ReadReplaySpeed(*settings_);
  replay_bar_->SetSpeed(speed);
  host_.SetReplaySpeed(replay_bar_->speed());
}

void MainWindow::SaveSettings() {
  WriteWindowLayout(*settings_, {saveGeometry(), saveState()});
  WriteViewToggles(*settings_, {seed_palette_->isChecked(), show_particles_->isChecked(), show_paths_->isChecked(),
                                follow_robot_->isChecked()});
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

void MainWindow::OnReplayProgress(const host::ReplayProgress& progress) {
  replay_bar_->SetProgress(progress);
  UpdateButtons();
}

app::RunOptions MainWindow::CurrentOptions() const {
  app::RunOptions o = defaults_;
  o.robot = robot_->Uri();
  o.config_path = config_path_;
  o.particles = particles_->value() > 0 ? std::optional<int>(particles_->value()) : std::nullopt;
  o.seed = seed_->value() > 0 ? std::optional<std::uint64_t>(seed_->value()) : std::nullopt;
  o.out_dir = out_dir_->text().trimmed().toStdString();
  o.realtime_sim = realtime_->isChecked();
  return o;
}

bool MainWindow::ConnectRobot() {
  app::RunOptions o = CurrentOptions();
  if (o.out_dir.empty()) o.out_dir = app::DefaultOutDir();
  if (!host_.Connect(o)) return false;
  last_out_dir_ = o.out_dir;
  last_summary_.reset();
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

bool MainWindow::ReplayLog(const QString& log_path, const QString& out_dir) {
  if (!host_.Replay(log_path.toStdString(), out_dir.toStdString())) return false;
  last_out_dir_ = out_dir.toStdString();
  last_summary_.reset();
  ShowReplayedConfig(log_path);
  OnPhase(host_.phase());
  return true;
}

// While a log replays, the Config box shows the config that session ran with (its maps,
// grid, seed...), not the one a new session would use; OnPhase puts that back after.
void MainWindow::ShowReplayedConfig(const QString& log_path) {
  const Result<app::SessionLog> log = app::ReadSessionLog(log_path.toStdString());
  if (!log.ok() || log->config_yaml.empty()) return;  // the host reports a bad log
  if (!config_before_replay_) {
    config_before_replay_ = {config_label_->text(), parameters_->toPlainText()};
  }
  config_label_->setText(tr("replaying %1: the config it ran with").arg(log_path));
  parameters_->setPlainText(Q(log->config_yaml));
}

bool MainWindow::LoadConfig(const QString& path) {
  try {
    const app::AppConfig config = app::LoadAppConfigFile(path.toStdString());
    config_path_ = path.toStdString();
    config_label_->setText(path);
    parameters_->setPlainText(Q(app::AppConfigToYaml(config)));
    AppendLog(tr("config %1 loaded").arg(path), false);
    return true;
  } catch (const ConfigError& e) {
    AppendLog(Q(e.what()), true);
    if (isVisible()) QMessageBox::warning(this, tr("Bad config"), Q(e.what()));
    return false;
  }
}

QString MainWindow::log_text() const { return log_->toPlainText(); }

void MainWindow::closeEvent(QCloseEvent* event) {
  host_.EmergencyStop();
  SaveSettings();
  event->accept();
}

void MainWindow::OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot) {
  const SessionCounters& c = snapshot->session->counters;
  nodes_label_->setText(tr("nodes %1/%2").arg(c.nodes_explored).arg(c.nodes_total));
  sweeps_label_->setText(tr("sweeps %1").arg(c.sweeps));
  per_sweep_label_->setText(c.sweeps > 0 ? tr("%1 s/sweep").arg(snapshot->wall_time_s / c.sweeps, 0, 'f', 2)
                                         : tr("- s/sweep"));
  view_->SetSnapshot(std::move(snapshot));
  map_set_->Refresh();
}

void MainWindow::OnLink(const host::LinkReport& r) {
  if (!r.open) {
    link_label_->setText(tr("link: none"));
  } else {
    link_label_->setText(tr("link: %1").arg(protocol::ToString(r.state)));
  }
  const QString colour = !r.open ? "gray"
                         : r.state == protocol::LinkState::kConnected ? "green"
                         : r.state == protocol::LinkState::kStale ? "darkorange"
                                                                   : "red";
  link_label_->setStyleSheet("QLabel { color: " + colour + "; font-weight: bold; }");
  rtt_label_->setText(r.stats.smoothed_rtt_s > 0 ? tr("RTT %1 ms").arg(r.stats.smoothed_rtt_s * 1000.0, 0, 'f', 2)
                                                 : tr("RTT -"));
  lost_label_->setText(tr("lost %1, retx %2").arg(r.stats.seq_gaps).arg(r.stats.retransmits));
  crc_label_->setText(tr("CRC errors %1").arg(r.stats.crc_errors));
}

void MainWindow::OnPhase(host::HostPhase phase) {
  phase_ = phase;
  if (phase != host::HostPhase::kReplaying && config_before_replay_) {
    config_label_->setText(config_before_replay_->first);
    parameters_->setPlainText(config_before_replay_->second);
    config_before_replay_.reset();
  }
  replay_bar_->SetActive(phase == host::HostPhase::kReplaying);
  UpdateButtons();
}

void MainWindow::UpdateButtons() {
  const host::HostPhase p = phase_;
  connect_->setEnabled(p == host::HostPhase::kIdle);
  disconnect_->setEnabled(p == host::HostPhase::kConnected || p == host::HostPhase::kConnecting);
  start_->setEnabled(p == host::HostPhase::kConnected);
  const bool replay_paused = p == host::HostPhase::kReplaying && host_.replay_paused();
  pause_->setEnabled(p == host::HostPhase::kRunning || (p == host::HostPhase::kReplaying && !replay_paused));
  resume_->setEnabled(p == host::HostPhase::kPaused || replay_paused);
  pause_resume_->setEnabled(pause_->isEnabled() || resume_->isEnabled());
  pause_resume_->setText(resume_->isEnabled() ? tr("Resume") : tr("Pause"));
  phase_label_->setText(replay_paused ? tr("session: replaying (paused)") : tr("session: %1").arg(ToString(p)));
  stop_->setEnabled(p == host::HostPhase::kRunning || p == host::HostPhase::kPaused || p == host::HostPhase::kReplaying);
  estop_->setEnabled(true);  // always
  const bool editable = p == host::HostPhase::kIdle;
  robot_->setEnabled(editable);
  particles_->setEnabled(editable);
  seed_->setEnabled(editable);
  out_dir_->setEnabled(editable);
  realtime_->setEnabled(editable);
  load_config_->setEnabled(editable);
}

void MainWindow::OnLogLines(const std::vector<LogLine>& lines) {
  for (const LogLine& l : lines) AppendLog(l.text, l.error);
}

void MainWindow::AppendLog(const QString& text, bool error) {
  if (error) {
    log_->appendHtml("<span style=\"color:#c0141e\">" + text.toHtmlEscaped() + "</span>");
  } else {
    log_->appendPlainText(text);
  }
}

void MainWindow::OnEnded(const app::RunSummary& summary) {
  last_summary_ = summary;
  statusBar()->showMessage(tr("session %1; map: %2").arg(app::ToString(summary.end)).arg(Q(summary.map_yaml)));
}

}  // namespace nxtmap::gui
