#include "gui/gui_settings.h"

#include <QFileInfo>

#include "server/app/host/replay_pacer.h"

namespace nxtmap::gui {
namespace {

const char* FolderKey(FolderKind kind) {
  switch (kind) {
    case FolderKind::kConfig: return "folders/config";
    case FolderKind::kSessionLog: return "folders/session_log";
    case FolderKind::kSave: return "folders/save";
  }
  return "folders/other";
}

}  // namespace

std::unique_ptr<QSettings> OpenGuiSettings() {
  return std::make_unique<QSettings>(kSettingsOrganisation, kSettingsApplication);
}

ViewToggles ReadViewToggles(const QSettings& s) {
  const ViewToggles d;
  ViewToggles t;
  t.seed_palette = s.value("view/seed_palette", d.seed_palette).toBool();
  t.particles = s.value("view/particles", d.particles).toBool();
  t.paths = s.value("view/paths", d.paths).toBool();
  t.follow_robot = s.value("view/follow_robot", d.follow_robot).toBool();
  t.grid = s.value("view/grid", d.grid).toBool();
  return t;
}

void WriteViewToggles(QSettings& s, const ViewToggles& t) {
  s.setValue("view/seed_palette", t.seed_palette);
  s.setValue("view/particles", t.particles);
  s.setValue("view/paths", t.paths);
  s.setValue("view/follow_robot", t.follow_robot);
  s.setValue("view/grid", t.grid);
}

WindowLayout ReadWindowLayout(const QSettings& s) {
  return {s.value("window/geometry").toByteArray(), s.value("window/state").toByteArray()};
}

void WriteWindowLayout(QSettings& s, const WindowLayout& layout) {
  s.setValue("window/geometry", layout.geometry);
  s.setValue("window/state", layout.state);
}

double ReadReplaySpeed(const QSettings& s) {
  bool ok = false;
  const double speed = s.value("replay/speed", host::kAsFastAsPossible).toDouble(&ok);
  return ok && speed > 0.0 ? speed : host::kAsFastAsPossible;
}

void WriteReplaySpeed(QSettings& s, double speed) { s.setValue("replay/speed", speed); }

QString LastFolder(const QSettings& s, FolderKind kind) { return s.value(FolderKey(kind)).toString(); }

void RememberFolder(QSettings& s, FolderKind kind, const QString& file_path) {
  if (file_path.isEmpty()) return;
  s.setValue(FolderKey(kind), QFileInfo(file_path).absolutePath());
}

}  // namespace nxtmap::gui
