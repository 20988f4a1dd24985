#pragma once
// The main window: the map view in the centre; docks for the session (robot, options,
// config and the parameters the session will run with, the session buttons and an
// emergency stop that is always enabled), the robot's health (robot_panel.h), the map set,
// the filter's charts (filter_charts.h) and the log pane; a status bar with the link's
// state (link_label.h), round-trip time, frames lost and CRC errors, the session's progress
// and the cursor's position. It fits a 1366 x 768 screen with every dock shown (each dock
// scrolls; window_fit.h). The session runs on a host::SessionHost thread
// (server/app/host/session_host.h); its reports arrive through a SnapshotBridge at most 30
// times a second. A replay has its controls in a tool bar under the map (replay_bar.h).
// No dialog is modal, and Esc stops the robot from any of them (emergency_key.h). The
// layout, the view toggles, the replay speed and the folders last used are remembered
// between runs (gui_settings.h). Its parts, one file each: the session dock
// (main_window_session_dock.cpp), the menus, tool bar and status bar
// (main_window_menus.cpp), the file actions and dialogs (main_window_files.cpp), the
// host's reports (main_window_reports.cpp), and the session's control (main_window.cpp).

#include <QMainWindow>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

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
class QDockWidget;

namespace nxtmap::gui {

class MapView;
class MapSetPanel;
class RobotChooser;
class ReplayBar;
class RobotPanel;
class FilterCharts;
class LinkLabel;
class EmergencyKey;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `defaults` fill the session dock (the command line's --robot, --config, --seed, ...).
  explicit MainWindow(const app::RunOptions& defaults, QWidget* parent = nullptr);
  ~MainWindow() override;

  // What the session dock says now.
  app::RunOptions CurrentOptions() const;

  // The buttons' actions, for tests and tools too; false when the host is in no phase
  // for it (or, for Connect, the robot or the folder is refused, with a log line).
  bool ConnectRobot();
  bool StartSession();
  void EmergencyStop();
  // Continues the session recorded in `log_path` (File > Continue session...) with the robot
  // the chooser names, into the Output folder box's folder (or a fresh one): the earlier
  // session's config and seed, its log replayed to its end, then the robot goes on. False
  // when a session or replay runs, or the robot or the folder is refused (with a log line).
  bool ContinueSession(const QString& log_path);
  // Replays `log_path` into `out_dir`, or when that is empty into a fresh folder under the
  // system's temporary folder (never the working folder).
  // With `paused_at`, the replay starts paused and seeking that step.
  bool ReplayLog(const QString& log_path, const QString& out_dir = QString(), std::optional<int> paused_at = std::nullopt);
  // Space: pauses or resumes the running session or replay; false when there is none.
  bool TogglePause();
  // Loads a config file and shows its parameters; false (and a message) when it is bad.
  bool LoadConfig(const QString& path);

  // Writes the layout, the view toggles and the replay speed to the settings (also done
  // when the window closes).
  void SaveSettings();

  MapView& map_view() { return *view_; }
  ReplayBar& replay_bar() { return *replay_bar_; }
  RobotPanel& robot_panel() { return *robot_panel_; }
  FilterCharts& charts() { return *charts_; }
  QSettings& settings() { return *settings_; }
  MapSetPanel& map_set() { return *map_set_; }
  host::SessionHost& host() { return host_; }
  SnapshotBridge& bridge() { return bridge_; }
  host::HostPhase phase() const { return phase_; }
  const std::optional<app::RunSummary>& last_summary() const { return last_summary_; }
  QString log_text() const;
  // Where the last connection or replay writes its outputs.
  const std::string& out_dir() const { return last_out_dir_; }

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  // main_window_session_dock.cpp: the session dock and its buttons' wiring.
  QWidget* BuildSessionDock();
  QWidget* BuildOptionsBox(QWidget* parent);
  QWidget* BuildConfigBox(QWidget* parent);
  QWidget* BuildControlBox(QWidget* parent);
  // Shows the config the next session runs with: the loaded file (or the defaults) with
  // the Maps and Seed boxes on top.
  void ShowEffectiveConfig();
  // main_window_menus.cpp: the docks, the menus, the replay tool bar and the status bar.
  // A dock of `content`, inside a scroll area unless `scroll` is false (it scrolls itself).
  QDockWidget* AddDock(const QString& title, const char* name, QWidget* content, Qt::DockWidgetArea area,
                       bool scroll);
  void BuildDocks();
  void BuildMenus();
  void BuildSessionMenu();
  void BuildViewMenu();
  void BuildReplayBar();
  void BuildStatusBar();
  // main_window_files.cpp: opening a log to replay and saving maps, pictures and the log,
  // each through a non-modal dialog. "Save as" never overwrites silently: `then` runs when
  // none of `paths` exists or the user agreed to replace them.
  void AskToReplace(const std::vector<std::string>& paths, std::function<void()> then);
  void AskForFile(bool save, const QString& title, const QString& start, const QString& filter,
                  std::function<void(const QString&)> then);
  void SaveMapAs();
  void SaveMapPictureAs();
  void SaveSessionLogAs();
  void OpenSessionLog();
  void ChooseSessionToContinue();
  // main_window.cpp: the dock's options for a session into a new folder (the default
  // folder when the box is empty), or none when the robot or the folder is refused, with a
  // log line starting `refusal`.
  std::optional<app::RunOptions> NewSessionOptions(const QString& refusal);
  // main_window_reports.cpp: the host's reports and what the window shows of them.
  void OnReplayProgress(const host::ReplayProgress& progress);
  void OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot);
  void OnLink(const host::LinkReport& report);
  void OnPhase(host::HostPhase phase);
  void ShowReplayedConfig(const QString& log_path);
  void OnLogLines(const std::vector<LogLine>& lines);
  void OnEnded(const app::RunSummary& summary);
  void AppendLog(const QString& text, bool error);
  void UpdateButtons();
  // Forgets what the last connection or replay showed (map, counters, link figures).
  void ClearSessionViews();
  // main_window.cpp: applies the stored layout (inside the screen), toggles and speed.
  void RestoreSettings();
  // Esc or the button: true when there was something to stop.
  bool EmergencyStopIfRunning();
  // The replay bar's seek: within a replay, or after one ended, replays it again there.
  void SeekReplay(int step);

  SnapshotBridge bridge_;   // before host_: the host reports into it until its thread is joined
  host::SessionHost host_;
  host::HostPhase phase_ = host::HostPhase::kIdle;
  std::optional<app::RunSummary> last_summary_;
  // The Config box's label and text while a replay shows its log's config.
  std::optional<std::pair<QString, QString>> config_before_replay_;
  std::string config_path_;
  std::string last_out_dir_;
  // The last replay's log and folder, for a seek after it ended.
  std::optional<std::pair<QString, QString>> last_replay_;
  app::RunOptions defaults_;
  std::unique_ptr<QSettings> settings_;
  bool quit_confirmed_ = false;
  bool checking_ = false;  // a robot check asked for has not reported yet

  MapView* view_ = nullptr;
  MapSetPanel* map_set_ = nullptr;
  RobotPanel* robot_panel_ = nullptr;
  FilterCharts* charts_ = nullptr;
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
  QAction* continue_session_ = nullptr;  // File > Continue session..., only while idle
  QAction *pause_resume_ = nullptr, *seed_palette_ = nullptr, *show_particles_ = nullptr, *show_paths_ = nullptr,
          *follow_robot_ = nullptr, *show_grid_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  LinkLabel* link_label_ = nullptr;
  QLabel *phase_label_ = nullptr, *rtt_label_ = nullptr, *lost_label_ = nullptr, *crc_label_ = nullptr,
         *nodes_label_ = nullptr, *sweeps_label_ = nullptr, *per_sweep_label_ = nullptr, *cursor_label_ = nullptr;
  std::unique_ptr<EmergencyKey> emergency_key_;
  // The Session menu's actions and the buttons they mirror.
  std::vector<std::pair<QAction*, QPushButton*>> session_actions_;
};

}  // namespace nxtmap::gui
