#include "gui/link_label.h"

#include <algorithm>
#include <cmath>

namespace nxtmap::gui {
namespace {

constexpr int kCountdownTickMs = 250;

}  // namespace

LinkLabel::LinkLabel(QWidget* parent) : QLabel(parent) {
  setObjectName("status_link");
  tick_.setInterval(kCountdownTickMs);
  connect(&tick_, &QTimer::timeout, this, &LinkLabel::Show);
  since_report_.start();
  Show();
}

void LinkLabel::SetPhase(host::HostPhase phase) {
  phase_ = phase;
  Show();
}

void LinkLabel::SetReport(const host::LinkReport& report) {
  report_ = report;
  since_report_.restart();
  Show();
}

int LinkLabel::reconnect_seconds_left() const {
  if (!report_.open || !report_.reconnecting) return 0;
  const double left = report_.reconnect_left_s - static_cast<double>(since_report_.elapsed()) / 1000.0;
  return std::max(0, static_cast<int>(std::ceil(left)));
}

void LinkLabel::Show() {
  using protocol::LinkState;
  QString text;
  QString colour;
  const bool counting = report_.open && report_.reconnecting && !report_.lost_for_good;
  if (!report_.open) {
    const bool connecting = phase_ == host::HostPhase::kConnecting;
    text = connecting ? tr("link: connecting") : tr("link: none");
    colour = connecting ? "darkorange" : "gray";
  } else if (report_.lost_for_good) {
    text = tr("link: lost");
    colour = "red";
  } else if (counting) {
    text = tr("link: reconnecting, %1 s left").arg(reconnect_seconds_left());
    colour = "red";
  } else {
    text = tr("link: %1").arg(protocol::ToString(report_.state));
    colour = report_.state == LinkState::kConnected ? "green"
             : report_.state == LinkState::kLost    ? "red"
                                                    : "darkorange";
  }
  if (counting && !tick_.isActive()) tick_.start();
  if (!counting) tick_.stop();
  setText(text);
  setStyleSheet("QLabel { color: " + colour + "; font-weight: bold; }");
}

}  // namespace nxtmap::gui
