#pragma once
// The shared token's proofs in HELLO and HELLO_ACK (protocol/README.md, "Shared token"):
// SipHash-2-4 (Aumasson and Bernstein, "SipHash: a fast short-input PRF", 2012) keyed by a
// 128-bit key derived from the token. Pure functions: reading the token file and comparing
// proofs are the connection's business.
//
//   key        = (SipHash24(0, "nxtmap-key-0" || token), SipHash24(0, "nxtmap-key-1" || token))
//   HELLO      proof = SipHash24(key, "nxtmap-hello" || nonce u64 LE || session id u32 LE)
//   HELLO_ACK  proof = SipHash24(key, "nxtmap-ack"   || nonce u64 LE || session id u32 LE)
//
// where token is the token file's bytes without trailing whitespace and the nonce is the
// HELLO's. Without a token both proofs are sent as 0.

#include <cstdint>
#include <span>
#include <string_view>

namespace nxtmap::protocol {

// A SipHash key as its two 64-bit words: k0 is key bytes 0..7 read little-endian, k1 bytes
// 8..15.
struct TokenKey {
  std::uint64_t k0 = 0;
  std::uint64_t k1 = 0;
  friend bool operator==(const TokenKey&, const TokenKey&) = default;
};

// SipHash-2-4 of `message` under `key`.
std::uint64_t SipHash24(TokenKey key, std::span<const std::uint8_t> message);

// `token` without its trailing whitespace (space, tab, CR, LF, VT, FF): the bytes the key
// is derived from.
std::string_view TrimToken(std::string_view token);

// The key of a token file's contents (trailing whitespace is removed here).
TokenKey KeyFromToken(std::string_view token);

// The proof a server puts in its HELLO of `nonce` in session `session_id`.
std::uint64_t HelloProof(const TokenKey& key, std::uint64_t nonce, std::uint32_t session_id);

// The proof a robot puts in its HELLO_ACK to the HELLO of `nonce` in session `session_id`.
std::uint64_t AckProof(const TokenKey& key, std::uint64_t nonce, std::uint32_t session_id);

}  // namespace nxtmap::protocol
