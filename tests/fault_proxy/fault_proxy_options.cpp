#include "tests/fault_proxy/fault_proxy_options.h"

#include <sstream>
#include <string>

#include "common/duration_text.h"
#include "tests/fault_proxy/chunk_splitter.h"
#include "tests/fault_proxy/cut_schedule.h"

namespace nxtmap::fault_proxy {
namespace {

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }  // false for NaN

// "1.5", "-0.1", "nan": as short as the value allows.
std::string Number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

Status ValidateFaultProxyOptions(const FaultProxyOptions& options) {
  const FaultRates& faults = options.faults;
  if (!IsProbability(faults.corrupt_byte_probability)) {
    return InvalidArgument("corrupt_byte_probability must be in [0, 1], got " +
                           Number(faults.corrupt_byte_probability));
  }
  if (!IsProbability(faults.drop_frame_probability)) {
    return InvalidArgument("drop_frame_probability must be in [0, 1], got " +
                           Number(faults.drop_frame_probability));
  }
  if (faults.jitter < Duration::zero()) {
    return InvalidArgument("jitter must be >= 0, got " + MillisText(faults.jitter));
  }
  if (options.upstream_host.empty()) return InvalidArgument("upstream_host must not be empty");
  if (options.upstream_port == 0) return InvalidArgument("upstream_port must be 1..65535, got 0");
  if (Status cuts = ValidateCuts(options.cuts); !cuts) {
    return InvalidArgument("cuts: " + cuts.error().message);
  }
  if (options.max_connections == 0) return InvalidArgument("max_connections must be >= 1, got 0");
  if (options.max_buffered_bytes < kMaxChunkBytes) {
    return InvalidArgument("max_buffered_bytes must be >= " + std::to_string(kMaxChunkBytes) +
                           ", got " + std::to_string(options.max_buffered_bytes));
  }
  if (options.upstream_connect_timeout <= Duration::zero()) {
    return InvalidArgument("upstream_connect_timeout must be > 0, got " +
                           MillisText(options.upstream_connect_timeout));
  }
  return Status::Ok();
}

}  // namespace nxtmap::fault_proxy
