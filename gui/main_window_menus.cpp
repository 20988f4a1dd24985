// MainWindow's docks (each scrolls, so the window fits a laptop's screen with all of them
// shown: window_fit.h), its menus and actions (File, Session, View and their keys), the
// replay tool bar wired to the host's replay controls, and the status bar's labels.

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>

#include "gui/filter_charts.h"
#include "gui/link_label.h"
#include "gui/main_window.h"
#include "gui/map_set_panel.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"
#include "gui/robot_panel.h"

namespace nxtmap::gui {
namespace {

constexpr int kMaxLogBlocks = 10000;
constexpr int kRightDockWidth = 360;
// The right column's heights on a 768-pixel screen: the session's controls, the robot panel
// with its check buttons, the map set.
constexpr int kSessionDockHeight = 390;
constexpr int kRobotDockHeight = 180;
constexpr int kMapsDockHeight = 120;
constexpr int kBottomDockHeight = 190;
// The charts get twice the log's width: their curves need it more than the log's lines.
constexpr int kLogWidth = 330;
constexpr int kChartsWidth = 660;

}  // namespace

QDockWidget* MainWindow::AddDock(const QString& title, const char* name, QWidget* content,
                                 Qt::DockWidgetArea area, bool scroll) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  if (scroll) {
    auto* area_widget = new QScrollArea(dock);
    area_widget->setWidgetResizable(true);
    area_widget->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    area_widget->setFrameShape(QFrame::NoFrame);
    area_widget->setWidget(content);
    dock->setWidget(area_widget);
  } else {
    dock->setWidget(content);
  }
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::BuildDocks() {
  // The right column runs the window's whole height beside the log and the charts, so the
  // window's minimum height is the taller of the two, not their sum.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  QDockWidget* session =
      AddDock(tr("Session"), "session_dock", BuildSessionDock(), Qt::RightDockWidgetArea, false);  // scrolls inside
  robot_panel_ = new RobotPanel(this);
  QDockWidget* robot = AddDock(tr("Robot"), "robot_dock", robot_panel_, Qt::RightDockWidgetArea, true);
  map_set_ = new MapSetPanel(*view_, this);
  QDockWidget* maps = AddDock(tr("Map set"), "maps_dock", map_set_, Qt::RightDockWidgetArea, true);
  log_ = new QPlainTextEdit(this);
  log_->setObjectName("log");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(kMaxLogBlocks);
  QDockWidget* log_dock = AddDock(tr("Log"), "log_dock", log_, Qt::BottomDockWidgetArea, false);  // scrolls itself
  charts_ = new FilterCharts(this);
  QDockWidget* charts = AddDock(tr("Charts"), "charts_dock", charts_, Qt::BottomDockWidgetArea, false);
  splitDockWidget(log_dock, charts, Qt::Horizontal);
  resizeDocks({session, robot, maps}, {kRightDockWidth, kRightDockWidth, kRightDockWidth}, Qt::Horizontal);
  resizeDocks({session, robot, maps}, {kSessionDockHeight, kRobotDockHeight, kMapsDockHeight}, Qt::Vertical);
  resizeDocks({log_dock, charts}, {kBottomDockHeight, kBottomDockHeight}, Qt::Vertical);
  resizeDocks({log_dock, charts}, {kLogWidth, kChartsWidth}, Qt::Horizontal);
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Load &config..."), this, [this] { load_config_->click(); });
  file->addAction(tr("&Open session log (replay)..."), this, &MainWindow::OpenSessionLog, QKeySequence::Open)
      ->setObjectName("open_session_log");
  continue_session_ = file->addAction(tr("Con&tinue session..."), this, &MainWindow::ChooseSessionToContinue);
  continue_session_->setObjectName("continue_session");
  continue_session_->setToolTip(
      tr("Replay a saved session.log to its end, then go on mapping with the robot chosen in the Session dock"));
  file->addSeparator();
  file->addAction(tr("&Save map as (PGM + YAML)..."), this, &MainWindow::SaveMapAs, QKeySequence::SaveAs)
      ->setObjectName("save_map_as");
  file->addAction(tr("Save map &picture as (PNG, as shown)..."), this, &MainWindow::SaveMapPictureAs)
      ->setObjectName("save_map_picture");
  file->addAction(tr("Save session &log as..."), this, &MainWindow::SaveSessionLogAs)
      ->setObjectName("save_session_log");
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  BuildSessionMenu();
  BuildViewMenu();
}

// Every session button, as a menu action that mirrors it (UpdateButtons).
void MainWindow::BuildSessionMenu() {
  QMenu* session = menuBar()->addMenu(tr("&Session"));
  const auto mirror = [&](QPushButton* button, const QString& text, const char* name) {
    QAction* a = session->addAction(text, button, &QPushButton::click);
    a->setObjectName(name);
    session_actions_.emplace_back(a, button);
  };
  mirror(connect_, tr("&Connect"), "session_connect");
  mirror(disconnect_, tr("&Disconnect"), "session_disconnect");
  session->addSeparator();
  mirror(start_, tr("&Start"), "session_start");
  mirror(pause_, tr("&Pause"), "session_pause");
  mirror(resume_, tr("&Resume"), "session_resume");
  mirror(stop_, tr("S&top"), "session_stop");
  // No shortcut: Esc is caught for the whole application (emergency_key.h).
  mirror(estop_, tr("&EMERGENCY STOP (Esc)"), "session_emergency_stop");
  session->addSeparator();
  session->addAction(pause_resume_);
  session->addAction(replay_bar_->step_action());
  session->addAction(replay_bar_->slower_action());
  session->addAction(replay_bar_->faster_action());
}

void MainWindow::BuildViewMenu() {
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
  show_grid_ = toggle(tr("Metric &grid"), "show_grid", Qt::Key_G, view_->show_grid());
  connect(show_grid_, &QAction::toggled, view_, &MapView::SetShowGrid);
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
  replay_bar_ = new ReplayBar(this);
  addToolBar(Qt::BottomToolBarArea, replay_bar_);
  // The bar's Pause is the replay's alone.
  connect(replay_bar_, &ReplayBar::PauseRequested, this, [this] {
    if (phase_ == host::HostPhase::kReplaying) TogglePause();
  });
  connect(replay_bar_, &ReplayBar::StepRequested, this, [this] {
    if (host_.StepReplay()) UpdateButtons();
  });
  connect(replay_bar_, &ReplayBar::SpeedChanged, this, [this](double speed) { host_.SetReplaySpeed(speed); });
  connect(replay_bar_, &ReplayBar::SeekRequested, this, &MainWindow::SeekReplay);
}

void MainWindow::BuildStatusBar() {
  const auto label = [this](const char* name) {
    auto* l = new QLabel(this);
    l->setObjectName(name);
    statusBar()->addPermanentWidget(l);
    return l;
  };
  phase_label_ = label("status_phase");
  link_label_ = new LinkLabel(this);
  statusBar()->addPermanentWidget(link_label_);
  rtt_label_ = label("status_rtt");
  lost_label_ = label("status_lost");
  crc_label_ = label("status_crc");
  nodes_label_ = label("status_nodes");
  sweeps_label_ = label("status_sweeps");
  per_sweep_label_ = label("status_per_sweep");
  cursor_label_ = label("status_cursor");
  OnLink({});
  OnPhase(host::HostPhase::kIdle);
}

}  // namespace nxtmap::gui
