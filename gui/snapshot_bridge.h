#pragma once
// The host-to-GUI hop (docs/gui.md 3.1 pattern A, 3.2 "Flooding"): a HostSink
// (server/app/host/host_sink.h) whose reports are stored under a mutex (the latest snapshot,
// link report and phase win; log lines queue, bounded) and one queued call at a time hops to
// the GUI thread, which emits them as Qt signals at most kMaxDeliveriesPerSecond times a
// second. The host's thread never waits for the GUI, however slow painting is, and the GUI
// never waits for the host.

#include <QObject>
#include <QString>
#include <QTimer>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "server/app/host/host_sink.h"

namespace nxtmap::gui {

inline constexpr int kMaxDeliveriesPerSecond = 30;
inline constexpr std::size_t kMaxQueuedLogLines = 2000;

struct LogLine {
  QString text;
  bool error = false;
};

class SnapshotBridge : public QObject, public host::HostSink {
  Q_OBJECT

 public:
  explicit SnapshotBridge(QObject* parent = nullptr);

  // HostSink, from the host's thread.
  void OnPhase(host::HostPhase phase) override;
  void OnLink(const host::LinkReport& report) override;
  void OnLog(const std::string& line, bool error) override;
  void OnSnapshot(std::shared_ptr<const host::ViewSnapshot> snapshot) override;
  void OnSummary(const app::RunSummary& summary) override;
  void OnReplayProgress(const host::ReplayProgress& progress) override;
  void OnCheck(const host::CheckResult& result) override;

  // Deliveries so far (tests and the latency tool).
  int deliveries() const { return deliveries_; }

 signals:
  void SnapshotReady(std::shared_ptr<const nxtmap::host::ViewSnapshot> snapshot);
  void LinkChanged(const nxtmap::host::LinkReport& report);
  void PhaseChanged(nxtmap::host::HostPhase phase);
  void LogLines(const std::vector<nxtmap::gui::LogLine>& lines);
  void SessionEnded(const nxtmap::app::RunSummary& summary);
  void ReplayProgressChanged(const nxtmap::host::ReplayProgress& progress);
  void CheckDone(const nxtmap::host::CheckResult& result);

 private:
  // Host side: makes sure one delivery is queued.
  void Schedule();
  // GUI side.
  void Deliver();

  std::mutex mu_;
  bool queued_ = false;
  std::shared_ptr<const host::ViewSnapshot> snapshot_;
  std::optional<host::LinkReport> link_;
  std::optional<host::HostPhase> phase_;
  std::optional<host::ReplayProgress> progress_;
  std::deque<LogLine> lines_;
  std::size_t dropped_lines_ = 0;
  std::vector<app::RunSummary> summaries_;
  std::vector<host::CheckResult> checks_;

  QTimer timer_;                   // GUI thread: spaces deliveries out
  qint64 last_delivery_ms_ = -1'000'000;
  int deliveries_ = 0;
};

}  // namespace nxtmap::gui

Q_DECLARE_METATYPE(std::shared_ptr<const nxtmap::host::ViewSnapshot>)
Q_DECLARE_METATYPE(nxtmap::host::LinkReport)
Q_DECLARE_METATYPE(nxtmap::host::HostPhase)
Q_DECLARE_METATYPE(nxtmap::host::ReplayProgress)
Q_DECLARE_METATYPE(nxtmap::host::CheckResult)
