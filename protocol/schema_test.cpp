#include "protocol/schema.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <span>
#include <sstream>
#include <string>

#include "protocol/codec.h"
#include "protocol/crc32c.h"
#include "protocol/testing/readme.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

std::optional<std::string> SchemaBlock() {
  return testing::FencedBlock(testing::ReadProtocolReadme(), "schema");
}

TEST(SchemaTest, TheConstantIsTheCrc32cOfTheReadmeBlock) {
  const std::optional<std::string> block = SchemaBlock();
  ASSERT_TRUE(block.has_value()) << "no ```schema block in protocol/README.md";
  ASSERT_EQ(block->find('\r'), std::string::npos) << "the schema block must have LF line ends";
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(block->data()),
                                            block->size());
  EXPECT_EQ(Crc32c(bytes), kSchemaHash) << "update kSchemaHash (protocol/schema.h) with the block";
}

// The block names every message type of this version by its id and name, and its version.
TEST(SchemaTest, TheBlockListsEveryTypeAndThisVersion) {
  const std::optional<std::string> block = SchemaBlock();
  ASSERT_TRUE(block.has_value());
  std::istringstream lines(*block);
  std::string first;
  std::getline(lines, first);
  EXPECT_EQ(first, "schema nxtmap " + std::to_string(kProtocolMajor) + "." +
                       std::to_string(kProtocolMinor));
  for (const Message& m : testing::SampleMessages()) {
    const MessageType type = TypeOf(m);
    char id[8];
    std::snprintf(id, sizeof id, "0x%02X ", static_cast<unsigned>(type));
    const std::string entry = std::string("\n") + id + ToString(type) + " " +
                              (IsReliable(type) ? "reliable" : "best_effort") + " = ";
    EXPECT_NE(block->find(entry), std::string::npos) << "no schema line for " << ToString(type);
  }
}

TEST(SchemaTest, HelloAndHelloAckCarryTheHashByDefault) {
  EXPECT_EQ(Hello{}.schema_hash, kSchemaHash);
  EXPECT_EQ(HelloAck{}.schema_hash, kSchemaHash);
}

}  // namespace
}  // namespace nxtmap::protocol
