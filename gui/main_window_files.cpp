// MainWindow's file actions: opening a session log to replay, and saving the shown map (ROS
// map or picture) and the session log, each through a dialog that never overwrites
// silently. The files are written by the host's writers (server/app/host/map_files.h).

#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QSettings>
#include <filesystem>

#include "gui/gui_settings.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/qt_text.h"
#include "server/app/host/map_files.h"
#include "server/app/run/session_outputs.h"

namespace nxtmap::gui {
namespace {

// Where a save dialog opens: `name` in the folder last saved to (or the working folder).
QString SaveDialogStart(const QSettings& settings, const QString& name) {
  const QString folder = LastFolder(settings, FolderKind::kSave);
  return folder.isEmpty() ? name : QDir(folder).filePath(name);
}

}  // namespace

bool MainWindow::MayWrite(const std::vector<std::string>& paths) {
  const std::vector<std::string> existing = host::ExistingFiles(paths);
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
  const std::string stem = host::RosMapStem(path.toStdString());
  if (!MayWrite(host::RosMapFiles(stem))) return;
  const Status s = host::SaveRosMap(*view_->snapshot(), view_->shown_map(), stem);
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
  const Status s = host::SaveMapPicture(*view_->snapshot(), view_->shown_map(), path.toStdString());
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
  const Status s = host::CopyWholeFile(from, path.toStdString());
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
