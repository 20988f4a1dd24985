#include "protocol/hello_proof.h"

#include <gtest/gtest.h>

#include <vector>

#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

// The reference vectors of SipHash-2-4 (the authors' vectors.h, also in the paper's
// appendix): key 00 01 .. 0f, message 00 01 .. (n - 1), for n = 0 .. 15.
TEST(SipHash24Test, ReferenceVectors) {
  const TokenKey key{0x0706050403020100ull, 0x0F0E0D0C0B0A0908ull};
  const std::uint64_t expected[] = {
      0x726FDB47DD0E0E31ull, 0x74F839C593DC67FDull, 0x0D6C8009D9A94F5Aull, 0x85676696D7FB7E2Dull,
      0xCF2794E0277187B7ull, 0x18765564CD99A68Dull, 0xCBC9466E58FEE3CEull, 0xAB0200F58B01D137ull,
      0x93F5F5799A932462ull, 0x9E0082DF0BA9E4B0ull, 0x7A5DBBC594DDB9F3ull, 0xF4B32F46226BADA7ull,
      0x751E8FBC860EE5FBull, 0x14EA5627C0843D90ull, 0xF723CA908E7AF2EEull, 0xA129CA6149BE45E5ull,
  };
  std::vector<std::uint8_t> message;
  for (const std::uint64_t out : expected) {
    EXPECT_EQ(SipHash24(key, message), out) << message.size() << " bytes";
    message.push_back(static_cast<std::uint8_t>(message.size()));
  }
}

TEST(HelloProofTest, TrailingWhitespaceOfTheTokenFileIsNotPartOfTheKey) {
  EXPECT_EQ(TrimToken("secret \t\r\n"), "secret");
  EXPECT_EQ(TrimToken("  two words\n"), "  two words");  // leading and inner spaces count
  EXPECT_EQ(KeyFromToken("secret\n"), KeyFromToken("secret"));
  EXPECT_EQ(KeyFromToken("secret\r\n\n"), KeyFromToken("secret"));
  EXPECT_NE(KeyFromToken(" secret"), KeyFromToken("secret"));
  EXPECT_NE(KeyFromToken("secret"), KeyFromToken("Secret"));
}

// The vectors of protocol/README.md, "Shared token".
TEST(HelloProofTest, ReadmeVectors) {
  const TokenKey key = KeyFromToken(testing::kSampleToken);
  EXPECT_EQ(key.k0, 0xBD71469EC62C1C64ull);
  EXPECT_EQ(key.k1, 0x745BD2BD2134E5C6ull);
  EXPECT_EQ(HelloProof(key, testing::kSampleNonce, testing::kSampleSessionId),
            0xAEFC33FF3765BDA6ull);
  EXPECT_EQ(AckProof(key, testing::kSampleNonce, testing::kSampleSessionId),
            0xC821CD797E5D77B3ull);
}

TEST(HelloProofTest, ProofsDependOnEverythingTheyCover) {
  const TokenKey key = KeyFromToken("secret");
  const std::uint64_t proof = HelloProof(key, 1, 2);
  EXPECT_NE(HelloProof(KeyFromToken("secreT"), 1, 2), proof);
  EXPECT_NE(HelloProof(key, 3, 2), proof);
  EXPECT_NE(HelloProof(key, 1, 4), proof);
  // A HELLO's proof is never a valid HELLO_ACK proof of the same nonce and session.
  EXPECT_NE(AckProof(key, 1, 2), proof);
}

}  // namespace
}  // namespace nxtmap::protocol
