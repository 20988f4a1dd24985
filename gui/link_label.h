#pragma once
// The status bar's link state (docs/gui.md 4.6 item 6), the truth at every moment: "none"
// without a link, "connecting" while the host opens one, "connected", "stale", "lost", and
// "reconnecting, N s left" while a lost link is reopened, counting down by itself between
// the link's reports (a reconnect attempt may block the host for seconds). It is fed by
// the host's phase and the link's own reports (host::LinkReport), never by polling.

#include <QElapsedTimer>
#include <QLabel>
#include <QTimer>

#include "server/app/host/host_sink.h"

namespace nxtmap::gui {

class LinkLabel : public QLabel {
  Q_OBJECT

 public:
  explicit LinkLabel(QWidget* parent = nullptr);

  void SetPhase(host::HostPhase phase);
  void SetReport(const host::LinkReport& report);
  // The whole seconds of reconnect time left (rounded up); 0 when not reconnecting.
  int reconnect_seconds_left() const;

 private:
  void Show();

  host::HostPhase phase_ = host::HostPhase::kIdle;
  host::LinkReport report_;
  QElapsedTimer since_report_;  // since report_ came, for the countdown
  QTimer tick_;
};

}  // namespace nxtmap::gui
