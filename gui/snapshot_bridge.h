#pragma once
// The worker-to-GUI hop (gui.md 3.1 pattern A, 3.2 "Flooding"): the worker's reports are
// stored under a mutex (the latest snapshot, link report and phase win; log lines queue,
// bounded) and one queued call at a time hops to the GUI thread, which emits them as Qt
// signals at most kMaxDeliveriesPerSecond times a second. The worker never waits for the
// GUI, however slow painting is, and the GUI never waits for the worker.

#include <QObject>
#include <QString>
#include <QTimer>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "gui/session_worker.h"

namespace nxtmap::gui {

inline constexpr int kMaxDeliveriesPerSecond = 30;
inline constexpr std::size_t kMaxQueuedLogLines = 2000;

struct LogLine {
  QString text;
  bool error = false;
};

class SnapshotBridge : public QObject, public WorkerSink {
  Q_OBJECT

 public:
  explicit SnapshotBridge(QObject* parent = nullptr);

  // WorkerSink, from the worker thread.
  void OnPhase(WorkerPhase phase) override;
  void OnLink(const LinkReport& report) override;
  void OnLog(const std::string& line, bool error) override;
  void OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) override;
  void OnSummary(const app::RunSummary& summary) override;
  void OnReplayProgress(const ReplayProgress& progress) override;

  // Deliveries so far (tests and the latency tool).
  int deliveries() const { return deliveries_; }

 signals:
  void SnapshotReady(std::shared_ptr<const nxtmap::gui::ViewSnapshot> snapshot);
  void LinkChanged(const nxtmap::gui::LinkReport& report);
  void PhaseChanged(nxtmap::gui::WorkerPhase phase);
  void LogLines(const std::vector<nxtmap::gui::LogLine>& lines);
  void SessionEnded(const nxtmap::app::RunSummary& summary);
  void ReplayProgressChanged(const nxtmap::gui::ReplayProgress& progress);

 private:
  // Worker side: makes sure one delivery is queued.
  void Schedule();
  // GUI side.
  void Deliver();

  std::mutex mu_;
  bool queued_ = false;
  std::shared_ptr<const ViewSnapshot> snapshot_;
  std::optional<LinkReport> link_;
  std::optional<WorkerPhase> phase_;
  std::optional<ReplayProgress> progress_;
  std::deque<LogLine> lines_;
  std::size_t dropped_lines_ = 0;
  std::vector<app::RunSummary> summaries_;

  QTimer timer_;                   // GUI thread: spaces deliveries out
  qint64 last_delivery_ms_ = -1'000'000;
  int deliveries_ = 0;
};

}  // namespace nxtmap::gui

Q_DECLARE_METATYPE(std::shared_ptr<const nxtmap::gui::ViewSnapshot>)
Q_DECLARE_METATYPE(nxtmap::gui::LinkReport)
Q_DECLARE_METATYPE(nxtmap::gui::WorkerPhase)
Q_DECLARE_METATYPE(nxtmap::gui::ReplayProgress)
