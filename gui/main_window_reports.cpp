// MainWindow's side of the host's reports: the phase, the link, the snapshots, log lines and
// the summary, and what the window shows of them (the buttons' states, the status bar, the
// robot panel, the charts). What one connection or replay showed never outlives it.

#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>

#include "gui/filter_charts.h"
#include "gui/link_label.h"
#include "gui/main_window.h"
#include "gui/map_set_panel.h"
#include "gui/map_view.h"
#include "gui/qt_text.h"
#include "gui/replay_bar.h"
#include "gui/robot_chooser.h"
#include "gui/robot_panel.h"
#include "server/app/formats/session_log.h"

namespace nxtmap::gui {
namespace {

// The robot link's warnings (a robot restarted mid-session, a low battery, another message
// set) start so; they are shown in the status bar too, not only in the log.
constexpr const char* kWarningPrefix = "warning:";
constexpr int kWarningShownMs = 30'000;

}  // namespace

void MainWindow::ClearSessionViews() {
  last_summary_.reset();
  view_->SetSnapshot(nullptr);
  map_set_->Refresh();
  robot_panel_->Clear();
  charts_->SetSnapshot(nullptr);
  nodes_label_->setText(tr("nodes -"));
  sweeps_label_->setText(tr("sweeps -"));
  per_sweep_label_->setText(tr("- s/sweep"));
  statusBar()->clearMessage();
  OnLink({});
}

void MainWindow::OnReplayProgress(const host::ReplayProgress& progress) {
  replay_bar_->SetProgress(progress);
  UpdateButtons();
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

void MainWindow::OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot) {
  const SessionCounters& c = snapshot->session->counters;
  nodes_label_->setText(tr("nodes %1/%2").arg(c.nodes_explored).arg(c.nodes_total));
  sweeps_label_->setText(tr("sweeps %1").arg(c.sweeps));
  per_sweep_label_->setText(c.sweeps > 0 ? tr("%1 s/sweep").arg(snapshot->wall_time_s / c.sweeps, 0, 'f', 2)
                                         : tr("- s/sweep"));
  robot_panel_->SetSnapshot(snapshot);
  charts_->SetSnapshot(snapshot);
  view_->SetSnapshot(std::move(snapshot));
  map_set_->Refresh();
}

void MainWindow::OnLink(const host::LinkReport& r) {
  // A replay has no link: the last live link's figures would mislead.
  const bool replaying = phase_ == host::HostPhase::kReplaying;
  const host::LinkReport shown = replaying ? host::LinkReport{} : r;
  link_label_->SetReport(shown);
  robot_panel_->SetLink(shown);
  const bool figures = shown.open || shown.stats.frames_received > 0;
  rtt_label_->setText(figures && shown.stats.smoothed_rtt_s > 0
                          ? tr("RTT %1 ms").arg(shown.stats.smoothed_rtt_s * 1000.0, 0, 'f', 2)
                          : tr("RTT -"));
  lost_label_->setText(figures ? tr("lost %1, retx %2").arg(shown.stats.seq_gaps).arg(shown.stats.retransmits)
                               : tr("lost -, retx -"));
  crc_label_->setText(figures ? tr("CRC errors %1").arg(shown.stats.crc_errors) : tr("CRC errors -"));
}

void MainWindow::OnPhase(host::HostPhase phase) {
  const bool replay_ended = phase_ == host::HostPhase::kReplaying && phase != host::HostPhase::kReplaying;
  phase_ = phase;
  if (phase != host::HostPhase::kReplaying && config_before_replay_) {
    config_label_->setText(config_before_replay_->first);
    parameters_->setPlainText(config_before_replay_->second);
    config_before_replay_.reset();
  }
  link_label_->SetPhase(phase);
  if (phase == host::HostPhase::kReplaying) {
    replay_bar_->SetActive(true);
  } else if (replay_ended || phase != host::HostPhase::kIdle || !last_replay_) {
    replay_bar_->SetActive(false, phase == host::HostPhase::kIdle && last_replay_.has_value());
  }
  UpdateButtons();
}

void MainWindow::UpdateButtons() {
  const host::HostPhase p = phase_;
  connect_->setEnabled(p == host::HostPhase::kIdle);
  disconnect_->setEnabled(p == host::HostPhase::kConnected || p == host::HostPhase::kConnecting);
  start_->setEnabled(p == host::HostPhase::kConnected);
  const bool replay_paused = p == host::HostPhase::kReplaying && host_.replay_paused();
  // The session dock's Pause and Resume are the session's; the replay bar has its own.
  pause_->setEnabled(p == host::HostPhase::kRunning);
  resume_->setEnabled(p == host::HostPhase::kPaused);
  replay_bar_->SetPaused(replay_paused);
  pause_resume_->setEnabled(p == host::HostPhase::kRunning || p == host::HostPhase::kPaused ||
                            p == host::HostPhase::kReplaying);
  pause_resume_->setText(resume_->isEnabled() || replay_paused ? tr("Resume") : tr("Pause"));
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
  for (const auto& [action, button] : session_actions_) action->setEnabled(button->isEnabled());
  if (continue_session_ != nullptr) continue_session_->setEnabled(p == host::HostPhase::kIdle);
  // Checking the robot is for before mapping, one check at a time.
  if (p != host::HostPhase::kConnected) checking_ = false;
  robot_panel_->SetChecksEnabled(p == host::HostPhase::kConnected && !checking_);
}

void MainWindow::OnLogLines(const std::vector<LogLine>& lines) {
  for (const LogLine& l : lines) {
    AppendLog(l.text, l.error);
    if (!l.error && l.text.startsWith(kWarningPrefix)) statusBar()->showMessage(l.text, kWarningShownMs);
  }
}

void MainWindow::AppendLog(const QString& text, bool error) {
  if (error) {
    log_->appendHtml("<span style=\"color:#c0141e\">" + text.toHtmlEscaped() + "</span>");
  } else if (text.startsWith(kWarningPrefix)) {
    log_->appendHtml("<span style=\"color:#b35c00\">" + text.toHtmlEscaped() + "</span>");
  } else {
    log_->appendPlainText(text);
  }
}

void MainWindow::OnEnded(const app::RunSummary& summary) {
  last_summary_ = summary;
  // Short, so the status bar keeps its room; the folder is in the log and the tip.
  statusBar()->showMessage(tr("session %1").arg(app::ToString(summary.end)));
  statusBar()->setToolTip(tr("map: %1").arg(Q(summary.map_yaml)));
}

}  // namespace nxtmap::gui
