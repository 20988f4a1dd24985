#pragma once
// The NxtDrive tests' fixture: a drive on the virtual brick over a pseudo-terminal
// (virtual_nxt_fixture.h), and its motions run to their end as a command loop would, 50 ms
// of driver time a poll. Test-only.

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt::testing {

class NxtDriveFixture : public VirtualNxtTest {
 protected:
  static constexpr int kMaxUpdates = 2000;

  std::unique_ptr<NxtDrive> MakeDrive(NxtDriveConfig config = {}) {
    auto drive = NxtDrive::Create(brick(), driver_clock_, config);
    EXPECT_TRUE(drive.ok()) << drive.error().ToString();
    return drive.ok() ? std::move(*drive) : nullptr;
  }
  void RunToEnd(NxtDrive& drive) {
    for (int i = 0; i < kMaxUpdates; ++i) {
      auto moving = drive.Update();
      ASSERT_TRUE(moving.ok()) << moving.error().ToString();
      if (!*moving) return;
      driver_clock_.Advance(std::chrono::milliseconds(50));
    }
    FAIL() << "motion did not end";
  }
};

}  // namespace nxtmap::nxt::testing
