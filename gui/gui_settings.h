#pragma once
// What the GUI remembers between runs (docs/gui.md 4.6 item 13), in QSettings under the
// organisation "nxtmap" and the application "nxtmap-server": the window's geometry and
// dock and tool bar layout, the view toggles, the replay speed, and the folders last used
// to open and save files. Tests point QSettings at a temporary folder
// (testing/qt_test_main.cpp).

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <memory>

namespace nxtmap::gui {

inline constexpr const char* kSettingsOrganisation = "nxtmap";
inline constexpr const char* kSettingsApplication = "nxtmap-server";

// QSettings(kSettingsOrganisation, kSettingsApplication), in the platform's place.
std::unique_ptr<QSettings> OpenGuiSettings();

struct ViewToggles {
  bool seed_palette = false;  // else the RViz map palette
  bool particles = true;      // every map's pose arrow
  bool paths = true;          // the estimated and odometry paths
  bool follow_robot = false;
  bool grid = false;          // the metric grid
};
ViewToggles ReadViewToggles(const QSettings& settings);
void WriteViewToggles(QSettings& settings, const ViewToggles& toggles);

struct WindowLayout {
  QByteArray geometry;  // QMainWindow::saveGeometry
  QByteArray state;     // QMainWindow::saveState: docks and tool bars
};
WindowLayout ReadWindowLayout(const QSettings& settings);
void WriteWindowLayout(QSettings& settings, const WindowLayout& layout);

// The replay speed (server/app/host/replay_pacer.h), host::kAsFastAsPossible when none is
// stored.
double ReadReplaySpeed(const QSettings& settings);
void WriteReplaySpeed(QSettings& settings, double speed);

// The folders last used by the file dialogs, one per kind of file.
enum class FolderKind { kConfig, kSessionLog, kSave };
// Empty when none is stored.
QString LastFolder(const QSettings& settings, FolderKind kind);
// Remembers the folder of `file_path` (a file chosen in a dialog).
void RememberFolder(QSettings& settings, FolderKind kind, const QString& file_path);

}  // namespace nxtmap::gui
