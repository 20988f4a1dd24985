#include "server/app/host/reporting_stream.h"

namespace nxtmap::host {

Result<std::size_t> ReportingStream::ReadSome(std::span<std::uint8_t> out, Duration timeout) {
  Result<std::size_t> r = inner().ReadSome(out, timeout);
  const auto now = std::chrono::steady_clock::now();
  if (report_ && now - last_report_ >= kLinkReportInterval) {
    last_report_ = now;
    report_();
  }
  return r;
}

}  // namespace nxtmap::host
