#include "gui/emergency_key.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace nxtmap::gui {

EmergencyKey::EmergencyKey(std::function<bool()> stop, QObject* parent) : QObject(parent), stop_(std::move(stop)) {
  QCoreApplication::instance()->installEventFilter(this);
}

EmergencyKey::~EmergencyKey() {
  if (QCoreApplication::instance() != nullptr) QCoreApplication::instance()->removeEventFilter(this);
}

bool EmergencyKey::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress) return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  if (key->key() != Qt::Key_Escape || key->modifiers() != Qt::NoModifier) return false;
  // Consumed when it stopped something, so it reaches no other widget.
  return stop_();
}

}  // namespace nxtmap::gui
