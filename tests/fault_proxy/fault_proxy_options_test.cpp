#include "tests/fault_proxy/fault_proxy_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace nxtmap::fault_proxy {
namespace {

using namespace std::chrono_literals;

FaultProxyOptions Valid() {
  FaultProxyOptions options;
  options.upstream_port = 4711;
  return options;
}

// The message of the error ValidateFaultProxyOptions gives once `change` is applied.
std::string Refusal(const std::function<void(FaultProxyOptions&)>& change) {
  FaultProxyOptions options = Valid();
  change(options);
  const Status status = ValidateFaultProxyOptions(options);
  if (status.ok()) return "accepted";
  EXPECT_EQ(status.error().code, ErrorCode::kInvalidArgument);
  return status.error().message;
}

TEST(FaultProxyOptionsTest, DefaultsWithAnUpstreamPortAreValid) {
  EXPECT_TRUE(ValidateFaultProxyOptions(Valid()).ok());
  EXPECT_FALSE(ValidateFaultProxyOptions(FaultProxyOptions{}).ok());  // no upstream port
}

TEST(FaultProxyOptionsTest, RefusalsNameTheField) {
  EXPECT_EQ(Refusal([](auto& o) { o.faults.corrupt_byte_probability = 1.5; }),
            "corrupt_byte_probability must be in [0, 1], got 1.5");
  EXPECT_EQ(Refusal([](auto& o) { o.faults.drop_frame_probability = -0.1; }),
            "drop_frame_probability must be in [0, 1], got -0.1");
  EXPECT_EQ(Refusal([](auto& o) { o.faults.jitter = -5ms; }), "jitter must be >= 0, got -5 ms");
  EXPECT_EQ(Refusal([](auto& o) { o.upstream_host.clear(); }), "upstream_host must not be empty");
  const std::vector<std::uint64_t> decreasing = {4, 2};
  EXPECT_EQ(Refusal([&](auto& o) { o.cuts = decreasing; }),
            "cuts: cut counts must increase, got 2 after 4");
  EXPECT_EQ(Refusal([](auto& o) { o.max_connections = 0; }), "max_connections must be >= 1, got 0");
  EXPECT_EQ(Refusal([](auto& o) { o.max_buffered_bytes = 100; }),
            "max_buffered_bytes must be >= 256, got 100");
  EXPECT_EQ(Refusal([](auto& o) { o.upstream_connect_timeout = 0ms; }),
            "upstream_connect_timeout must be > 0, got 0 ms");
}

TEST(FaultProxyOptionsTest, NotANumberIsNoProbability) {
  EXPECT_NE(Refusal([](auto& o) { o.faults.drop_frame_probability = std::nan(""); }), "accepted");
}

}  // namespace
}  // namespace nxtmap::fault_proxy
