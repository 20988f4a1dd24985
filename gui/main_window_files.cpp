// MainWindow's file actions: opening a session log to replay or to continue, and saving the
// shown map (ROS map, or the picture as the view shows it) and the session log. Every dialog is non-modal
// (docs/gui.md 4.6 item 7: nothing may stand between the user and the emergency stop) and
// never overwrites silently. The ROS map and the log are written by the host's writers
// (server/app/host/map_files.h).

#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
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

void MainWindow::AskForFile(bool save, const QString& title, const QString& start, const QString& filter,
                            std::function<void(const QString&)> then) {
  auto* dialog = new QFileDialog(this, title, start, filter);
  dialog->setObjectName("file_dialog");
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::NonModal);
  dialog->setAcceptMode(save ? QFileDialog::AcceptSave : QFileDialog::AcceptOpen);
  dialog->setFileMode(save ? QFileDialog::AnyFile : QFileDialog::ExistingFile);
  // Replacing is asked by AskToReplace, for every file a save writes.
  dialog->setOption(QFileDialog::DontConfirmOverwrite);
  // A platform's native dialog may run its own modal loop.
  dialog->setOption(QFileDialog::DontUseNativeDialog);
  if (!save) dialog->setDirectory(start);
  connect(dialog, &QFileDialog::fileSelected, this, [then = std::move(then)](const QString& path) {
    if (!path.isEmpty()) then(path);
  });
  dialog->show();
}

void MainWindow::AskToReplace(const std::vector<std::string>& paths, std::function<void()> then) {
  const std::vector<std::string> existing = host::ExistingFiles(paths);
  if (existing.empty()) return then();
  QString list;
  for (const std::string& p : existing) list += "\n" + Q(p);
  auto* box = new QMessageBox(QMessageBox::Question, tr("Replace files?"),
                              tr("These files exist already:%1\nReplace them?").arg(list),
                              QMessageBox::Yes | QMessageBox::No, this);
  box->setObjectName("replace_question");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::NonModal);
  box->setDefaultButton(QMessageBox::No);
  connect(box, &QMessageBox::finished, this, [box, then = std::move(then)](int) {
    if (box->clickedButton() == box->button(QMessageBox::Yes)) then();
  });
  box->show();
}

void MainWindow::SaveMapAs() {
  if (!view_->snapshot()) return AppendLog(tr("no map to save yet"), true);
  AskForFile(true, tr("Save map as"), SaveDialogStart(*settings_, "map.yaml"), tr("ROS map (*.yaml)"),
             [this](const QString& path) {
               RememberFolder(*settings_, FolderKind::kSave, path);
               const std::string stem = host::RosMapStem(path.toStdString());
               AskToReplace(host::RosMapFiles(stem), [this, stem] {
                 if (!view_->snapshot()) return;
                 const Status s = host::SaveRosMap(*view_->snapshot(), view_->shown_map(), stem);
                 AppendLog(s.ok() ? tr("map saved: %1.pgm, %1.yaml").arg(Q(stem)) : Q(s.error().ToString()), !s.ok());
               });
             });
}

// The picture is what the view shows (palette, zoom, paths, poses, grid), as its name says;
// map.png in the session's folder is the session's own picture.
void MainWindow::SaveMapPictureAs() {
  if (!view_->snapshot()) return AppendLog(tr("no map to save yet"), true);
  AskForFile(true, tr("Save map picture as"), SaveDialogStart(*settings_, "map-view.png"), tr("PNG (*.png)"),
             [this](QString path) {
               RememberFolder(*settings_, FolderKind::kSave, path);
               if (!path.endsWith(".png")) path += ".png";
               AskToReplace({path.toStdString()}, [this, path] {
                 const bool saved = view_->grab().save(path, "PNG");
                 AppendLog(saved ? tr("picture saved: %1").arg(path) : tr("cannot write the picture %1").arg(path),
                           !saved);
               });
             });
}

void MainWindow::SaveSessionLogAs() {
  const std::string from = app::OutputPaths::In(last_out_dir_).session_log;
  if (last_out_dir_.empty() || !std::filesystem::exists(from)) return AppendLog(tr("no session log yet"), true);
  AskForFile(true, tr("Save session log as"), SaveDialogStart(*settings_, "session.log"),
             tr("Session logs (*.log);;All files (*)"), [this, from](const QString& path) {
               RememberFolder(*settings_, FolderKind::kSave, path);
               AskToReplace({path.toStdString()}, [this, from, path] {
                 const Status s = host::CopyWholeFile(from, path.toStdString());
                 AppendLog(s.ok() ? tr("session log saved: %1").arg(path) : Q(s.error().ToString()), !s.ok());
               });
             });
}

void MainWindow::OpenSessionLog() {
  AskForFile(false, tr("Open session log"), LastFolder(*settings_, FolderKind::kSessionLog),
             tr("Session logs (*.log);;All files (*)"), [this](const QString& path) {
               RememberFolder(*settings_, FolderKind::kSessionLog, path);
               if (!ReplayLog(path)) AppendLog(tr("a session is running: stop it before replaying"), true);
             });
}

void MainWindow::ChooseSessionToContinue() {
  AskForFile(false, tr("Continue session from its log"), LastFolder(*settings_, FolderKind::kSessionLog),
             tr("Session logs (*.log);;All files (*)"), [this](const QString& path) {
               RememberFolder(*settings_, FolderKind::kSessionLog, path);
               if (phase_ != host::HostPhase::kIdle) {
                 AppendLog(tr("a session is running: stop it before continuing another"), true);
                 return;
               }
               ContinueSession(path);
             });
}

bool MainWindow::ContinueSession(const QString& log_path) {
  if (phase_ != host::HostPhase::kIdle) return false;
  std::optional<app::RunOptions> o = NewSessionOptions(tr("cannot continue %1").arg(log_path));
  if (!o) return false;
  // The earlier session's config and seed, as its log records them, or its replay diverges.
  o->config_path.clear();
  o->particles.reset();
  o->seed.reset();
  o->continue_log = log_path.toStdString();
  if (!host_.Continue(*o)) return false;
  defaults_.overwrite = false;
  ClearSessionViews();
  last_out_dir_ = o->out_dir;
  last_replay_.reset();
  AppendLog(tr("continuing %1 with its own config and seed: it is replayed, then %2 goes on; writing to %3")
                .arg(log_path, Q(o->robot), Q(o->out_dir)),
            false);
  OnPhase(host_.phase());
  return true;
}

}  // namespace nxtmap::gui
