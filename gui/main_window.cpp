#include "gui/main_window.h"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QVBoxLayout>
#include <filesystem>

#include "gui/gui_settings.h"
#include "gui/map_files.h"
#include "gui/map_set_panel.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"
#include "gui/robot_chooser.h"
#include "server/app/app_config.h"
#include "server/app/session_log.h"
#include "server/app/session_outputs.h"

namespace nxtmap::gui {
namespace {

constexpr int kMaxLogBlocks = 10000;
constexpr int kMaxParticles = 100000;

QString Q(const std::string& s) { return QString::fromStdString(s); }

// Where a save dialog opens: `name` in the folder last saved to (or the working folder).
QString SaveDialogStart(const QSettings& settings, const QString& name) {
  const QString folder = LastFolder(settings, FolderKind::kSave);
  return folder.isEmpty() ? name : QDir(folder).filePath(name);
}

}  // namespace

MainWindow::MainWindow(const app::RunOptions& defaults, QWidget* parent)
    : QMainWindow(parent), worker_(bridge_), defaults_(defaults), settings_(OpenGuiSettings()) {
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

QWidget* MainWindow::BuildSessionDock() {
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);

  auto* robot_box = new QGroupBox(tr("Robot"), panel);
  auto* robot_layout = new QVBoxLayout(robot_box);
  robot_ = new RobotChooser(robot_box);
  robot_->SetUri(defaults_.robot.empty() ? "sim:default" : defaults_.robot);
  robot_layout->addWidget(robot_);
  layout->addWidget(robot_box);

  auto* options_box = new QGroupBox(tr("Options"), panel);
  auto* form = new QFormLayout(options_box);
  particles_ = new QSpinBox(options_box);
  particles_->setObjectName("particles");
  particles_->setRange(0, kMaxParticles);
  particles_->setSpecialValueText(tr("from the config"));
  particles_->setValue(defaults_.particles.value_or(0));
  seed_ = new QSpinBox(options_box);
  seed_->setObjectName("seed");
  seed_->setRange(0, 1'000'000'000);
  seed_->setSpecialValueText(tr("from the config"));
  seed_->setValue(defaults_.seed ? static_cast<int>(*defaults_.seed) : 0);
  out_dir_ = new QLineEdit(Q(defaults_.out_dir), options_box);
  out_dir_->setObjectName("out_dir");
  out_dir_->setPlaceholderText("out/session-YYYYmmdd-HHMMSS");
  realtime_ = new QCheckBox(tr("simulated motions take real time"), options_box);
  realtime_->setChecked(defaults_.realtime_sim);
  form->addRow(tr("Maps"), particles_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Output folder"), out_dir_);
  form->addRow(QString(), realtime_);
  layout->addWidget(options_box);

  auto* config_box = new QGroupBox(tr("Config"), panel);
  auto* config_layout = new QVBoxLayout(config_box);
  config_label_ = new QLabel(tr("built-in defaults"), config_box);
  config_label_->setWordWrap(true);
  load_config_ = new QPushButton(tr("Load config..."), config_box);
  parameters_ = new QPlainTextEdit(config_box);
  parameters_->setObjectName("parameters");
  parameters_->setReadOnly(true);
  parameters_->setPlainText(Q(app::AppConfigToYaml(app::AppConfig{})));
  config_layout->addWidget(config_label_);
  config_layout->addWidget(load_config_);
  config_layout->addWidget(parameters_, 1);
  layout->addWidget(config_box, 1);
  connect(load_config_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load config"), LastFolder(*settings_, FolderKind::kConfig),
                                     tr("YAML (*.yaml *.yml);;All files (*)"));
    if (path.isEmpty()) return;
    RememberFolder(*settings_, FolderKind::kConfig, path);
    LoadConfig(path);
  });

  auto* buttons = new QGroupBox(tr("Control"), panel);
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
  estop_->setShortcut(QKeySequence(Qt::Key_Escape));
  estop_->setToolTip(tr("Always available (Esc): cuts the robot's command short, stops it, saves everything"));
  grid->addWidget(estop_, 3, 0, 1, 2);
  layout->addWidget(buttons);

  connect(connect_, &QPushButton::clicked, this, &MainWindow::ConnectRobot);
  // Each button shows the worker's new phase at once; its reports follow.
  connect(disconnect_, &QPushButton::clicked, this, [this] {
    if (worker_.Disconnect()) OnPhase(worker_.phase());
  });
  connect(start_, &QPushButton::clicked, this, &MainWindow::StartSession);
  connect(pause_, &QPushButton::clicked, this, [this] {
    if (worker_.Pause()) OnPhase(worker_.phase());
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    if (worker_.Resume()) OnPhase(worker_.phase());
  });
  connect(stop_, &QPushButton::clicked, this, [this] {
    if (worker_.Stop()) OnPhase(worker_.phase());
  });
  connect(estop_, &QPushButton::clicked, this, &MainWindow::EmergencyStop);
  return panel;
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Load &config..."), this, [this] { load_config_->click(); });
  file->addAction(tr("&Open session log (replay)..."), this, &MainWindow::OpenSessionLog, QKeySequence::Open);
  file->addSeparator();
  file->addAction(tr("&Save map as (PGM + YAML)..."), this, &MainWindow::SaveMapAs, QKeySequence::SaveAs);
  file->addAction(tr("Save map &picture as (PNG)..."), this, &MainWindow::SaveMapPictureAs);
  file->addAction(tr("Save session &log as..."), this, &MainWindow::SaveSessionLogAs);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* session = menuBar()->addMenu(tr("&Session"));
  session->addAction(pause_resume_);
  session->addAction(replay_bar_->step_action());
  session->addAction(replay_bar_->slower_action());
  session->addAction(replay_bar_->faster_action());

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to window"), this, [this] { view_->FitToWindow(); }, QKeySequence(Qt::Key_F))
      ->setObjectName("fit");
  QAction* zoom_in = view->addAction(tr("Zoom &in"), this, [this] { view_->ZoomIn(); });
  zoom_in->setObjectName("zoom_in");
  zoom_in->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal), QKeySequence::ZoomIn});
  QAction* zoom_out = view->addAction(tr("Zoom &out"), this, [this] { view_->ZoomOut(); });
  zoom_out->setObjectName("zoom_out");
  zoom_out->setShortcuts({QKeySequence(Qt::Key_Minus), QKeySequence::ZoomOut});
  const auto toggle = [&](const QString& text, const char* name, Qt::Key key, bool on) {
    QAction* a = view->addAction(text);
    a->setObjectName(name);
    a->setCheckable(true);
    a->setChecked(on);
    if (key != Qt::Key_unknown) a->setShortcut(QKeySequence(key));
    return a;
  };
  follow_robot_ = toggle(tr("Follow &robot"), "follow_robot", Qt::Key_R, view_->follow_robot());
  follow_robot_->setToolTip(tr("Keep the robot at the centre (R); dragging the map turns it off"));
  connect(follow_robot_, &QAction::toggled, view_, &MapView::SetFollowRobot);
  connect(view_, &MapView::FollowRobotChanged, follow_robot_, &QAction::setChecked);
  show_particles_ = toggle(tr("Show the maps' &poses"), "show_particles", Qt::Key_P, view_->show_particles());
  connect(show_particles_, &QAction::toggled, view_, &MapView::SetShowParticles);
  show_paths_ = toggle(tr("Show the pa&ths"), "show_paths", Qt::Key_T, view_->show_paths());
  connect(show_paths_, &QAction::toggled, view_, &MapView::SetShowPaths);
  seed_palette_ = toggle(tr("Seed &palette (orange/white)"), "seed_palette", Qt::Key_unknown, false);
  connect(seed_palette_, &QAction::toggled, this, [this](bool on) {
    view_->SetPalette(on ? CellPalette::kSeed : CellPalette::kRvizMap);
  });
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
  view->addAction(replay_bar_->toggleViewAction());
}

void MainWindow::BuildReplayBar() {
  pause_resume_ = new QAction(tr("Pause"), this);
  pause_resume_->setObjectName("pause_resume");
  pause_resume_->setShortcut(QKeySequence(Qt::Key_Space));
  pause_resume_->setToolTip(tr("Pause or resume the session or the replay (Space)"));
  connect(pause_resume_, &QAction::triggered, this, &MainWindow::TogglePause);
  replay_bar_ = new ReplayBar(pause_resume_, this);
  addToolBar(Qt::BottomToolBarArea, replay_bar_);
  connect(replay_bar_, &ReplayBar::StepRequested, this, [this] {
    if (worker_.StepReplay()) UpdateButtons();
  });
  connect(replay_bar_, &ReplayBar::SpeedChanged, this, [this](double speed) { worker_.SetReplaySpeed(speed); });
  connect(replay_bar_, &ReplayBar::SeekRequested, this, [this](int step) { worker_.SeekReplay(step); });
}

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
  worker_.SetReplaySpeed(replay_bar_->speed());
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
    case WorkerPhase::kRunning: done = worker_.Pause(); break;
    case WorkerPhase::kPaused: done = worker_.Resume(); break;
    case WorkerPhase::kReplaying: done = worker_.replay_paused() ? worker_.Resume() : worker_.Pause(); break;
    default: break;
  }
  if (done) OnPhase(worker_.phase());
  return done;
}

void MainWindow::OnReplayProgress(const ReplayProgress& progress) {
  replay_bar_->SetProgress(progress);
  UpdateButtons();
}

void MainWindow::BuildStatusBar() {
  const auto label = [this](const char* name) {
    auto* l = new QLabel(this);
    l->setObjectName(name);
    statusBar()->addPermanentWidget(l);
    return l;
  };
  phase_label_ = label("status_phase");
  link_label_ = label("status_link");
  rtt_label_ = label("status_rtt");
  lost_label_ = label("status_lost");
  crc_label_ = label("status_crc");
  nodes_label_ = label("status_nodes");
  sweeps_label_ = label("status_sweeps");
  per_sweep_label_ = label("status_per_sweep");
  cursor_label_ = label("status_cursor");
  OnLink({});
  OnPhase(WorkerPhase::kIdle);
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
  if (!worker_.Connect(o)) return false;
  last_out_dir_ = o.out_dir;
  last_summary_.reset();
  OnPhase(worker_.phase());
  return true;
}

bool MainWindow::StartSession() {
  if (!worker_.Start()) return false;
  OnPhase(WorkerPhase::kRunning);  // the worker leaves kConnected at its next poll
  return true;
}

void MainWindow::EmergencyStop() {
  worker_.EmergencyStop();
  OnPhase(worker_.phase());
}

bool MainWindow::ReplayLog(const QString& log_path, const QString& out_dir) {
  if (!worker_.Replay(log_path.toStdString(), out_dir.toStdString())) return false;
  last_out_dir_ = out_dir.toStdString();
  last_summary_.reset();
  ShowReplayedConfig(log_path);
  OnPhase(worker_.phase());
  return true;
}

// While a log replays, the Config box shows the config that session ran with (its maps,
// grid, seed...), not the one a new session would use; OnPhase puts that back after.
void MainWindow::ShowReplayedConfig(const QString& log_path) {
  const Result<app::SessionLog> log = app::ReadSessionLog(log_path.toStdString());
  if (!log.ok() || log->config_yaml.empty()) return;  // the worker reports a bad log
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
  worker_.EmergencyStop();
  SaveSettings();
  event->accept();
}

void MainWindow::OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) {
  const SessionCounters& c = snapshot->session->counters;
  nodes_label_->setText(tr("nodes %1/%2").arg(c.nodes_explored).arg(c.nodes_total));
  sweeps_label_->setText(tr("sweeps %1").arg(c.sweeps));
  per_sweep_label_->setText(c.sweeps > 0 ? tr("%1 s/sweep").arg(snapshot->wall_time_s / c.sweeps, 0, 'f', 2)
                                         : tr("- s/sweep"));
  view_->SetSnapshot(std::move(snapshot));
  map_set_->Refresh();
}

void MainWindow::OnLink(const LinkReport& r) {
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

void MainWindow::OnPhase(WorkerPhase phase) {
  phase_ = phase;
  if (phase != WorkerPhase::kReplaying && config_before_replay_) {
    config_label_->setText(config_before_replay_->first);
    parameters_->setPlainText(config_before_replay_->second);
    config_before_replay_.reset();
  }
  replay_bar_->SetActive(phase == WorkerPhase::kReplaying);
  UpdateButtons();
}

void MainWindow::UpdateButtons() {
  const WorkerPhase p = phase_;
  connect_->setEnabled(p == WorkerPhase::kIdle);
  disconnect_->setEnabled(p == WorkerPhase::kConnected || p == WorkerPhase::kConnecting);
  start_->setEnabled(p == WorkerPhase::kConnected);
  const bool replay_paused = p == WorkerPhase::kReplaying && worker_.replay_paused();
  pause_->setEnabled(p == WorkerPhase::kRunning || (p == WorkerPhase::kReplaying && !replay_paused));
  resume_->setEnabled(p == WorkerPhase::kPaused || replay_paused);
  pause_resume_->setEnabled(pause_->isEnabled() || resume_->isEnabled());
  pause_resume_->setText(resume_->isEnabled() ? tr("Resume") : tr("Pause"));
  phase_label_->setText(replay_paused ? tr("session: replaying (paused)") : tr("session: %1").arg(ToString(p)));
  stop_->setEnabled(p == WorkerPhase::kRunning || p == WorkerPhase::kPaused || p == WorkerPhase::kReplaying);
  estop_->setEnabled(true);  // always
  const bool editable = p == WorkerPhase::kIdle;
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

bool MainWindow::MayWrite(const std::vector<std::string>& paths) {
  const std::vector<std::string> existing = ExistingFiles(paths);
  if (existing.empty()) return true;
  QString list;
  for (const std::string& p : existing) list += "\n" + Q(p);
  return QMessageBox::question(this, tr("Replace files?"), tr("These files exist already:%1\nReplace them?").arg(list),
                               QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
}

void MainWindow::SaveMapAs() {
  if (!view_->snapshot()) return AppendLog(tr("no map to save yet"), true);
  const QString path = QFileDialog::getSaveFileName(this, tr("Save map as"), SaveDialogStart(*settings_, "map.yaml"),
                                                    tr("ROS map (*.yaml)"), nullptr, QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return;
  RememberFolder(*settings_, FolderKind::kSave, path);
  const std::string stem = RosMapStem(path.toStdString());
  if (!MayWrite(RosMapFiles(stem))) return;
  const Status s = SaveRosMap(*view_->snapshot(), view_->shown_map(), stem);
  AppendLog(s.ok() ? tr("map saved: %1.pgm, %1.yaml").arg(Q(stem)) : Q(s.error().ToString()), !s.ok());
}

void MainWindow::SaveMapPictureAs() {
  if (!view_->snapshot()) return AppendLog(tr("no map to save yet"), true);
  QString path = QFileDialog::getSaveFileName(this, tr("Save map picture as"), SaveDialogStart(*settings_, "map.png"),
                                              tr("PNG (*.png)"), nullptr, QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return;
  RememberFolder(*settings_, FolderKind::kSave, path);
  if (!path.endsWith(".png")) path += ".png";
  if (!MayWrite({path.toStdString()})) return;
  const Status s = SaveMapPicture(*view_->snapshot(), view_->shown_map(), path.toStdString());
  AppendLog(s.ok() ? tr("picture saved: %1").arg(path) : Q(s.error().ToString()), !s.ok());
}

void MainWindow::SaveSessionLogAs() {
  const std::string from = app::OutputPaths::In(last_out_dir_).session_log;
  if (last_out_dir_.empty() || !std::filesystem::exists(from)) return AppendLog(tr("no session log yet"), true);
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save session log as"), SaveDialogStart(*settings_, "session.log"),
                                   tr("Session logs (*.log);;All files (*)"), nullptr, QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return;
  RememberFolder(*settings_, FolderKind::kSave, path);
  if (!MayWrite({path.toStdString()})) return;
  const Status s = CopyWholeFile(from, path.toStdString());
  AppendLog(s.ok() ? tr("session log saved: %1").arg(path) : Q(s.error().ToString()), !s.ok());
}

void MainWindow::OpenSessionLog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open session log"),
                                                    LastFolder(*settings_, FolderKind::kSessionLog),
                                                    tr("Session logs (*.log);;All files (*)"));
  if (path.isEmpty()) return;
  RememberFolder(*settings_, FolderKind::kSessionLog, path);
  if (!ReplayLog(path, Q(app::DefaultOutDir() + "-replay"))) {
    AppendLog(tr("a session is running: stop it before replaying"), true);
  }
}

}  // namespace nxtmap::gui
