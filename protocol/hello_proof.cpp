#include "protocol/hello_proof.h"

#include <vector>

namespace nxtmap::protocol {
namespace {

constexpr std::uint64_t Rotl(std::uint64_t x, int b) { return (x << b) | (x >> (64 - b)); }

struct SipState {
  std::uint64_t v0, v1, v2, v3;

  void Round() {
    v0 += v1;
    v1 = Rotl(v1, 13);
    v1 ^= v0;
    v0 = Rotl(v0, 32);
    v2 += v3;
    v3 = Rotl(v3, 16);
    v3 ^= v2;
    v0 += v3;
    v3 = Rotl(v3, 21);
    v3 ^= v0;
    v2 += v1;
    v1 = Rotl(v1, 17);
    v1 ^= v2;
    v2 = Rotl(v2, 32);
  }
  // c = 2 rounds per message word.
  void Compress(std::uint64_t m) {
    v3 ^= m;
    Round();
    Round();
    v0 ^= m;
  }
};

std::uint64_t LoadLe(std::span<const std::uint8_t> bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    v |= static_cast<std::uint64_t>(bytes[i]) << (8 * i);
  }
  return v;
}

bool IsTokenSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// SipHash24(key, prefix || suffix), the suffix given as bytes.
std::uint64_t Keyed(TokenKey key, std::string_view prefix, std::span<const std::uint8_t> suffix) {
  std::vector<std::uint8_t> message(prefix.begin(), prefix.end());
  message.insert(message.end(), suffix.begin(), suffix.end());
  return SipHash24(key, message);
}

std::uint64_t Proof(const TokenKey& key, std::string_view label, std::uint64_t nonce,
                    std::uint32_t session_id) {
  std::uint8_t tail[12];
  for (int i = 0; i < 8; ++i) tail[i] = static_cast<std::uint8_t>(nonce >> (8 * i));
  for (int i = 0; i < 4; ++i) tail[8 + i] = static_cast<std::uint8_t>(session_id >> (8 * i));
  return Keyed(key, label, tail);
}

}  // namespace

std::uint64_t SipHash24(TokenKey key, std::span<const std::uint8_t> message) {
  SipState s{key.k0 ^ 0x736f6d6570736575ull, key.k1 ^ 0x646f72616e646f6dull,
             key.k0 ^ 0x6c7967656e657261ull, key.k1 ^ 0x7465646279746573ull};
  const std::size_t whole = message.size() / 8 * 8;
  for (std::size_t i = 0; i < whole; i += 8) s.Compress(LoadLe(message.subspan(i, 8)));
  // The last word: the remaining bytes, and the message length mod 256 in the top byte.
  const std::uint64_t last =
      LoadLe(message.subspan(whole)) | (static_cast<std::uint64_t>(message.size() & 0xFF) << 56);
  s.Compress(last);
  // d = 4 finalisation rounds.
  s.v2 ^= 0xFF;
  for (int i = 0; i < 4; ++i) s.Round();
  return s.v0 ^ s.v1 ^ s.v2 ^ s.v3;
}

std::string_view TrimToken(std::string_view token) {
  while (!token.empty() && IsTokenSpace(token.back())) token.remove_suffix(1);
  return token;
}

TokenKey KeyFromToken(std::string_view token) {
  const std::string_view trimmed = TrimToken(token);
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(trimmed.data()),
                                            trimmed.size());
  return {Keyed(TokenKey{}, "nxtmap-key-0", bytes), Keyed(TokenKey{}, "nxtmap-key-1", bytes)};
}

std::uint64_t HelloProof(const TokenKey& key, std::uint64_t nonce, std::uint32_t session_id) {
  return Proof(key, "nxtmap-hello", nonce, session_id);
}

std::uint64_t AckProof(const TokenKey& key, std::uint64_t nonce, std::uint32_t session_id) {
  return Proof(key, "nxtmap-ack", nonce, session_id);
}

}  // namespace nxtmap::protocol
