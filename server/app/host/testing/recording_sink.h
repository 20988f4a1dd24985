#pragma once
// Test support (header-only): a HostSink that records what a SessionHost reports, for
// waiting on it from the test's thread, and polling waits on the host.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "server/app/host/host_sink.h"
#include "server/app/host/session_host.h"

namespace nxtmap::host::testing {

inline constexpr auto kTimeout = std::chrono::seconds(60);

class RecordingSink final : public HostSink {
 public:
  void OnPhase(HostPhase phase) override { Record([&] { phases_.push_back(phase); }); }
  void OnLink(const LinkReport& report) override {
    Record([&] {
      link_ = report;
      ++link_reports_;
    });
  }
  void OnLog(const std::string& line, bool) override { Record([&] { log_ += line + "\n"; }); }
  void OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) override {
    Record([&] {
      requests_ = snapshot->session->counters.requests;
      ++snapshots_;
      snapshot_ = std::move(snapshot);
    });
  }
  void OnSummary(const app::RunSummary& summary) override { Record([&] { summary_ = summary; }); }
  void OnReplayProgress(const ReplayProgress& p) override { Record([&] { progress_.push_back(p); }); }
  void OnCheck(const CheckResult& r) override { Record([&] { checks_.push_back(r); }); }

  // Waits until `n` robot checks have ended.
  bool WaitForChecks(std::size_t n) {
    std::unique_lock lock(mu_);
    return cv_.wait_for(lock, kTimeout, [&] { return checks_.size() >= n; });
  }
  std::vector<CheckResult> checks() { return Read([&] { return checks_; }); }

  // Waits for a replay's hold at a step >= `min_step` not seen yet; its step, or -1.
  int WaitForHold(int min_step = 0) {
    std::unique_lock lock(mu_);
    int step = -1;
    cv_.wait_for(lock, kTimeout, [&] {
      for (std::size_t i = seen_; i < progress_.size(); ++i) {
        if (progress_[i].holding && progress_[i].step >= min_step) {
          step = progress_[i].step;
          seen_ = i + 1;
          return true;
        }
      }
      return false;
    });
    return step;
  }
  bool WaitForSummary() {
    std::unique_lock lock(mu_);
    return cv_.wait_for(lock, kTimeout, [&] { return summary_.has_value(); });
  }
  // Waits until the session has made at least `n` robot requests.
  bool WaitForRequests(int n) {
    std::unique_lock lock(mu_);
    return cv_.wait_for(lock, kTimeout, [&] { return requests_ >= n; });
  }

  int last_step() { return Read([&] { return progress_.empty() ? -1 : progress_.back().step; }); }
  int requests() { return Read([&] { return requests_; }); }
  int snapshots() { return Read([&] { return snapshots_; }); }
  int link_reports() { return Read([&] { return link_reports_; }); }
  LinkReport link() { return Read([&] { return link_; }); }
  std::vector<HostPhase> phases() { return Read([&] { return phases_; }); }
  std::string log() { return Read([&] { return log_; }); }
  std::optional<app::RunSummary> summary() { return Read([&] { return summary_; }); }
  std::shared_ptr<const ViewSnapshot> snapshot() { return Read([&] { return snapshot_; }); }

 private:
  void Record(const std::function<void()>& change) {
    std::lock_guard lock(mu_);
    change();
    cv_.notify_all();
  }
  template <typename F>
  std::invoke_result_t<F> Read(F read) {
    std::lock_guard lock(mu_);
    return read();
  }

  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<HostPhase> phases_;
  LinkReport link_;
  int link_reports_ = 0;
  std::vector<ReplayProgress> progress_;
  std::size_t seen_ = 0;
  int requests_ = 0;
  int snapshots_ = 0;
  std::shared_ptr<const ViewSnapshot> snapshot_;
  std::string log_;
  std::optional<app::RunSummary> summary_;
  std::vector<CheckResult> checks_;
};

// Polls `done` until it holds; false after kTimeout.
inline bool WaitUntil(const std::function<bool()>& done) {
  const auto give_up = std::chrono::steady_clock::now() + kTimeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Polls the host until it is in `phase`; false after kTimeout.
inline bool WaitForPhase(const SessionHost& host, HostPhase phase) {
  return WaitUntil([&] { return host.phase() == phase; });
}

}  // namespace nxtmap::host::testing
