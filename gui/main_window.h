#pragma once
// The main window: the map view in the centre; docks for the session (robot, options,
// config and its parameters, the session buttons and an emergency stop that is always
// enabled), the map set, and the log pane; a status bar with the link's state, round-trip
// time, frames lost and CRC errors, the session's progress and the cursor's position. The
// session runs on a host::SessionHost thread (server/app/host/session_host.h); its reports
// arrive through a SnapshotBridge at most 30 times a second. A replay has its controls in a
// tool bar under the map (replay_bar.h). The layout, the view toggles, the replay speed and
// the folders last used are remembered between runs (gui_settings.h). Its parts, one file
// each: the session dock (main_window_session_dock.cpp), the menus, tool bar and status bar
// (main_window_menus.cpp), the file actions (main_window_files.cpp), and the session's
// control and reports (main_window.cpp).

#include <QMainWindow>
#include <memory>
#include <optional>
#include <utility>

#include "gui/snapshot_bridge.h"
#include "server/app/host/session_host.h"
#include "server/app/run/session_runner.h"

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QCheckBox;
class QAction;
class QSettings;

namespace nxtmap::gui {

class MapView;
class MapSetPanel;
class RobotChooser;
class ReplayBar;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `defaults` fill the session dock (the command line's --robot, --config, --seed, ...).
  explicit MainWindow(const app::RunOptions& defaults, QWidget* parent = nullptr);
  ~MainWindow() override;

  // What the session dock says now.
  app::RunOptions CurrentOptions() const;

  // The buttons' actions, for tests and tools too; false when the host is in no phase
  // for it.
  bool ConnectRobot();
  bool StartSession();
  void EmergencyStop();
  bool ReplayLog(const QString& log_path, const QString& out_dir);
  // Space: pauses or resumes the running session or replay; false when there is none.
  bool TogglePause();
  // Loads a config file and shows its parameters; false (and a message) when it is bad.
  bool LoadConfig(const QString& path);

  // Writes the layout, the view toggles and the replay speed to the settings (also done
  // when the window closes).
  void SaveSettings();

  MapView& map_view() { return *view_; }
  ReplayBar& replay_bar() { return *replay_bar_; }
  QSettings& settings() { return *settings_; }
  MapSetPanel& map_set() { return *map_set_; }
  host::SessionHost& host() { return host_; }
  SnapshotBridge& bridge() { return bridge_; }
  host::HostPhase phase() const { return phase_; }
  const std::optional<app::RunSummary>& last_summary() const { return last_summary_; }
  QString log_text() const;

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  // main_window_session_dock.cpp: the session dock and its buttons' wiring.
  QWidget* BuildSessionDock();
  QWidget* BuildOptionsBox(QWidget* parent);
  QWidget* BuildConfigBox(QWidget* parent);
  QWidget* BuildControlBox(QWidget* parent);
  // main_window_menus.cpp: the menus, the replay tool bar and the status bar.
  void BuildMenus();
  void BuildViewMenu();
  void BuildReplayBar();
  void BuildStatusBar();
  // main_window_files.cpp: opening a log to replay and saving maps, pictures and the log.
  // "Save as" never overwrites silently: MayWrite is true when none of `paths` exists or
  // the user agreed to replace them.
  bool MayWrite(const std::vector<std::string>& paths);
  void SaveMapAs();
  void SaveMapPictureAs();
  void SaveSessionLogAs();
  void OpenSessionLog();
  // main_window.cpp: the host's reports and what the window shows of them.
  // Applies the stored layout, view toggles and replay speed.
  void RestoreSettings();
  void OnReplayProgress(const host::ReplayProgress& progress);
  void OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot);
  void OnLink(const host::LinkReport& report);
  void OnPhase(host::HostPhase phase);
  void ShowReplayedConfig(const QString& log_path);
  void OnLogLines(const std::vector<LogLine>& lines);
  void OnEnded(const app::RunSummary& summary);
  void AppendLog(const QString& text, bool error);
  void UpdateButtons();

  SnapshotBridge bridge_;   // before host_: the host reports into it until its thread is joined
  host::SessionHost host_;
  host::HostPhase phase_ = host::HostPhase::kIdle;
  std::optional<app::RunSummary> last_summary_;
  // The Config box's label and text while a replay shows its log's config.
  std::optional<std::pair<QString, QString>> config_before_replay_;
  std::string config_path_;
  std::string last_out_dir_;
  app::RunOptions defaults_;
  std::unique_ptr<QSettings> settings_;

  MapView* view_ = nullptr;
  MapSetPanel* map_set_ = nullptr;
  RobotChooser* robot_ = nullptr;
  QSpinBox* particles_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QLineEdit* out_dir_ = nullptr;
  QCheckBox* realtime_ = nullptr;
  QLabel* config_label_ = nullptr;
  QPlainTextEdit* parameters_ = nullptr;
  QPushButton *connect_ = nullptr, *disconnect_ = nullptr, *start_ = nullptr, *pause_ = nullptr,
              *resume_ = nullptr, *stop_ = nullptr, *estop_ = nullptr, *load_config_ = nullptr;
  ReplayBar* replay_bar_ = nullptr;
  QAction *pause_resume_ = nullptr, *seed_palette_ = nullptr, *show_particles_ = nullptr, *show_paths_ = nullptr,
          *follow_robot_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QLabel *phase_label_ = nullptr, *link_label_ = nullptr, *rtt_label_ = nullptr, *lost_label_ = nullptr,
         *crc_label_ = nullptr, *nodes_label_ = nullptr, *sweeps_label_ = nullptr,
         *per_sweep_label_ = nullptr, *cursor_label_ = nullptr;
};

}  // namespace nxtmap::gui
