// MainWindow's menus and actions (File, Session, View and their keys), the replay tool bar
// wired to the host's replay controls, and the status bar's labels.

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>

#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"

namespace nxtmap::gui {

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

  BuildViewMenu();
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
    if (host_.StepReplay()) UpdateButtons();
  });
  connect(replay_bar_, &ReplayBar::SpeedChanged, this, [this](double speed) { host_.SetReplaySpeed(speed); });
  connect(replay_bar_, &ReplayBar::SeekRequested, this, [this](int step) { host_.SeekReplay(step); });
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
  OnPhase(host::HostPhase::kIdle);
}

}  // namespace nxtmap::gui
