#include "robot-client/virtual_nxt/virtual_ultrasonic.h"

#include <gtest/gtest.h>

#include <string>

#include "robot-client/nxt/nxt_ultrasonic.h"

namespace nxtmap::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

class VirtualUltrasonicTest : public ::testing::Test {
 protected:
  VirtualUltrasonic sensor_{[this] {
    ++pings_;
    Bytes echoes{next_cm_};
    echoes.insert(echoes.end(), later_cm_.begin(), later_cm_.end());
    return echoes;
  }};
  TimePoint now_{};
  int pings_ = 0;
  std::uint8_t next_cm_ = 42;
  Bytes later_cm_;  // the ping's echoes after the first
};

TEST_F(VirtualUltrasonicTest, IdentityRegistersAnswerByStartAddress) {
  auto version = sensor_.Transact(Bytes{0x02, 0x00}, 8, now_);
  ASSERT_TRUE(version.has_value());
  EXPECT_EQ(std::string(version->begin(), version->begin() + 4), "V1.0");
  EXPECT_EQ((*version)[4], 0x00);
  auto product = sensor_.Transact(Bytes{0x02, 0x08}, 8, now_);
  EXPECT_EQ(std::string(product->begin(), product->begin() + 4), "LEGO");
  auto type = sensor_.Transact(Bytes{0x02, 0x10}, 5, now_);
  EXPECT_EQ(std::string(type->begin(), type->end()), "Sonar");
  auto units = sensor_.Transact(Bytes{0x02, 0x14}, 7, now_);
  EXPECT_EQ(std::string(units->begin(), units->begin() + 6), "10E-2m");
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x13}, 1, now_), Bytes{0x0E});
  // Not the start of an item: the bus reads 0xFF (pybricks/support#8).
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x02}, 3, now_), (Bytes{0xFF, 0xFF, 0xFF}));
}

TEST_F(VirtualUltrasonicTest, WrongAddressIsNotAcknowledged) {
  EXPECT_FALSE(sensor_.Transact(Bytes{0x01, 0x42}, 1, now_).has_value());
  EXPECT_FALSE(sensor_.Transact(Bytes{}, 1, now_).has_value());
}

TEST_F(VirtualUltrasonicTest, ContinuousModeMeasuresOnItsPeriod) {
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x41}, 1, now_), Bytes{kUltrasonicCommandContinuous});
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 1, now_), Bytes{42});
  next_cm_ = 43;
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 1, now_ + std::chrono::milliseconds(10)),
            Bytes{42});  // within the period: the same echo
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 1, now_ + std::chrono::milliseconds(40)),
            Bytes{43});
  EXPECT_EQ(pings_, 2);
}

TEST_F(VirtualUltrasonicTest, SingleShotPingsOncePerCommand) {
  EXPECT_EQ(sensor_.Transact(Bytes{0x02, 0x41, 0x01}, 0, now_)->size(), 0u);
  EXPECT_EQ(pings_, 1);
  auto echoes = sensor_.Transact(Bytes{0x02, 0x42}, 8, now_ + std::chrono::seconds(1));
  ASSERT_TRUE(echoes.has_value());
  EXPECT_EQ((*echoes)[0], 42);
  EXPECT_EQ((*echoes)[1], kUltrasonicNoEcho);
  EXPECT_EQ(pings_, 1);  // reading does not ping in single-shot mode
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x43}, 1, now_), Bytes{kUltrasonicNoEcho});
  // Warm reset: back to continuous.
  sensor_.Transact(Bytes{0x02, 0x41, 0x04}, 0, now_);
  EXPECT_EQ(sensor_.command(), kUltrasonicCommandContinuous);
}

TEST_F(VirtualUltrasonicTest, SingleShotStoresUpToEightEchoesContinuousModeTheFirst) {
  later_cm_ = {60, 75, 90, 100, 120, 140, 160, 180, 200};  // ten echoes: eight are kept
  sensor_.Transact(Bytes{0x02, 0x41, 0x01}, 0, now_);
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 8, now_),
            (Bytes{42, 60, 75, 90, 100, 120, 140, 160}));
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x45}, 1, now_), Bytes{90});  // byte 3 alone
  later_cm_ = {60};
  sensor_.Transact(Bytes{0x02, 0x41, 0x01}, 0, now_);
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 8, now_),
            (Bytes{42, 60, 255, 255, 255, 255, 255, 255}));
  // Continuous mode keeps the first echo of each ping.
  sensor_.Transact(Bytes{0x02, 0x41, 0x02}, 0, now_);
  EXPECT_EQ(*sensor_.Transact(Bytes{0x02, 0x42}, 8, now_ + std::chrono::seconds(1)),
            (Bytes{42, 255, 255, 255, 255, 255, 255, 255}));
  // No echo at all: 255 everywhere.
  VirtualUltrasonic silent([] { return Bytes{}; });
  silent.Transact(Bytes{0x02, 0x41, 0x01}, 0, now_);
  EXPECT_EQ(*silent.Transact(Bytes{0x02, 0x42}, 8, now_), Bytes(8, 255));
}

}  // namespace
}  // namespace nxtmap::nxt
