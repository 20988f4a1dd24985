#pragma once
// A ByteStream decorator for a live link: it delegates to the real stream and, from its
// reads, calls `report` at most every kLinkReportInterval, so the link's state reaches the
// front end during the connection's waits and long robot commands too.

#include <chrono>
#include <functional>
#include <memory>

#include "common/forwarding_stream.h"

namespace nxtmap::host {

inline constexpr auto kLinkReportInterval = std::chrono::milliseconds(200);

class ReportingStream final : public ForwardingStream {
 public:
  // `report` must outlive the stream; while it is empty nothing is reported.
  ReportingStream(std::unique_ptr<ByteStream> inner, const std::function<void()>& report)
      : ForwardingStream(std::move(inner)), report_(report) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override;

 private:
  const std::function<void()>& report_;
  std::chrono::steady_clock::time_point last_report_{};
};

}  // namespace nxtmap::host
