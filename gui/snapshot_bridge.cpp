#include "gui/snapshot_bridge.h"

#include <QDateTime>
#include <QMetaObject>

namespace nxtmap::gui {
namespace {
constexpr int kMinIntervalMs = 1000 / kMaxDeliveriesPerSecond;
}

SnapshotBridge::SnapshotBridge(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const host::ViewSnapshot>>();
  qRegisterMetaType<host::LinkReport>();
  qRegisterMetaType<host::HostPhase>();
  qRegisterMetaType<host::ReplayProgress>();
  qRegisterMetaType<host::CheckResult>();
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &SnapshotBridge::Deliver);
}

void SnapshotBridge::Schedule() {
  // Called with mu_ held.
  if (queued_) return;
  queued_ = true;
  QMetaObject::invokeMethod(
      this,
      [this] {
        const qint64 now = QDateTime::currentMSecsSinceEpoch();
        const qint64 wait = last_delivery_ms_ + kMinIntervalMs - now;
        if (wait > 0) {
          timer_.start(static_cast<int>(wait));
        } else {
          Deliver();
        }
      },
      Qt::QueuedConnection);
}

void SnapshotBridge::OnPhase(host::HostPhase phase) {
  std::lock_guard lock(mu_);
  phase_ = phase;
  Schedule();
}

void SnapshotBridge::OnLink(const host::LinkReport& report) {
  std::lock_guard lock(mu_);
  link_ = report;
  Schedule();
}

void SnapshotBridge::OnLog(const std::string& line, bool error) {
  std::lock_guard lock(mu_);
  lines_.push_back({QString::fromStdString(line), error});
  if (lines_.size() > kMaxQueuedLogLines) {
    lines_.pop_front();
    ++dropped_lines_;
  }
  Schedule();
}

void SnapshotBridge::OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot) {
  std::shared_ptr<const host::ViewSnapshot> replaced;  // released outside the lock
  std::lock_guard lock(mu_);
  replaced = std::exchange(snapshot_, std::move(snapshot));
  Schedule();
}

void SnapshotBridge::OnSummary(const app::RunSummary& summary) {
  std::lock_guard lock(mu_);
  summaries_.push_back(summary);
  Schedule();
}

void SnapshotBridge::OnReplayProgress(const host::ReplayProgress& progress) {
  std::lock_guard lock(mu_);
  progress_ = progress;
  Schedule();
}

void SnapshotBridge::OnCheck(const host::CheckResult& result) {
  std::lock_guard lock(mu_);
  checks_.push_back(result);
  Schedule();
}

void SnapshotBridge::Deliver() {
  std::shared_ptr<const host::ViewSnapshot> snapshot;
  std::optional<host::LinkReport> link;
  std::optional<host::HostPhase> phase;
  std::optional<host::ReplayProgress> progress;
  std::vector<LogLine> lines;
  std::vector<app::RunSummary> summaries;
  std::vector<host::CheckResult> checks;
  {
    std::lock_guard lock(mu_);
    queued_ = false;
    snapshot = std::move(snapshot_);
    snapshot_.reset();
    link = std::exchange(link_, std::nullopt);
    phase = std::exchange(phase_, std::nullopt);
    progress = std::exchange(progress_, std::nullopt);
    if (dropped_lines_ > 0) {
      lines.push_back({QString("(%1 log lines dropped)").arg(dropped_lines_), true});
      dropped_lines_ = 0;
    }
    lines.insert(lines.end(), lines_.begin(), lines_.end());
    lines_.clear();
    summaries.swap(summaries_);
    checks.swap(checks_);
  }
  last_delivery_ms_ = QDateTime::currentMSecsSinceEpoch();
  ++deliveries_;
  if (!lines.empty()) emit LogLines(lines);
  if (snapshot) emit SnapshotReady(std::move(snapshot));
  if (link) emit LinkChanged(*link);
  if (progress) emit ReplayProgressChanged(*progress);
  if (phase) emit PhaseChanged(*phase);
  for (const host::CheckResult& c : checks) emit CheckDone(c);
  for (const app::RunSummary& s : summaries) emit SessionEnded(s);
}

}  // namespace nxtmap::gui
