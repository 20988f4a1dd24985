#pragma once
// Esc as the emergency stop from anywhere in the application (docs/gui.md 4.6 item 7):
// an application-wide event filter, so a dialog with the focus (a file dialog, a question)
// cannot swallow it. While there is something to stop, Esc stops it and goes no further;
// otherwise it does what it always did (closes the dialog).

#include <QObject>
#include <functional>

namespace nxtmap::gui {

class EmergencyKey : public QObject {
  Q_OBJECT

 public:
  // `stop` is called on Esc and returns true when it stopped something. Installs itself on
  // the application and removes itself when destroyed.
  explicit EmergencyKey(std::function<bool()> stop, QObject* parent = nullptr);
  ~EmergencyKey() override;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::function<bool()> stop_;
};

}  // namespace nxtmap::gui
