#include "tests/fault_proxy/chunk_splitter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace nxtmap::fault_proxy {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> FeedInPieces(const Bytes& bytes, const std::vector<std::size_t>& pieces) {
  ChunkSplitter splitter;
  std::vector<Bytes> chunks;
  std::size_t at = 0;
  for (std::size_t i = 0; at < bytes.size(); ++i) {
    const std::size_t n = std::min(pieces[i % pieces.size()], bytes.size() - at);
    splitter.Feed(std::span<const std::uint8_t>(bytes.data() + at, n), chunks);
    at += n;
  }
  if (auto tail = splitter.Flush()) chunks.push_back(*tail);
  return chunks;
}

TEST(ChunkSplitterTest, ProtocolFramesAreOneChunkEach) {
  ChunkSplitter splitter;
  std::vector<Bytes> chunks;
  splitter.Feed(Bytes{0x00, 0x03, 0x11, 0x22, 0x00, 0x00, 0x02, 0x33, 0x00}, chunks);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0], (Bytes{0x00, 0x03, 0x11, 0x22, 0x00}));
  EXPECT_EQ(chunks[1], (Bytes{0x00, 0x02, 0x33, 0x00}));
  EXPECT_EQ(splitter.held(), 0u);
}

TEST(ChunkSplitterTest, LeadingDelimitersWaitForTheFrameTheyOpen) {
  ChunkSplitter splitter;
  std::vector<Bytes> chunks;
  splitter.Feed(Bytes{0x00, 0x00, 0x00}, chunks);
  EXPECT_TRUE(chunks.empty());
  EXPECT_EQ(splitter.held(), 3u);
  splitter.Feed(Bytes{0x05, 0x00, 0x07}, chunks);
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0], (Bytes{0x00, 0x00, 0x00, 0x05, 0x00}));
  EXPECT_EQ(splitter.held(), 1u);
}

TEST(ChunkSplitterTest, RunWithoutDelimiterIsCutAtTheLimitAndFlushedAtTheEnd) {
  ChunkSplitter splitter;
  std::vector<Bytes> chunks;
  splitter.Feed(Bytes(600, 0x5A), chunks);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].size(), kMaxChunkBytes);
  EXPECT_EQ(chunks[1].size(), kMaxChunkBytes);
  EXPECT_EQ(splitter.held(), 600 - 2 * kMaxChunkBytes);
  const auto tail = splitter.Flush();
  ASSERT_TRUE(tail.has_value());
  EXPECT_EQ(tail->size(), 600 - 2 * kMaxChunkBytes);
  EXPECT_EQ(splitter.held(), 0u);
  EXPECT_FALSE(splitter.Flush().has_value());
}

TEST(ChunkSplitterTest, ChunksDoNotDependOnHowTheBytesWereFed) {
  std::mt19937_64 rng(7);
  Bytes bytes(20000);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() % 64 == 0 ? 0 : rng());
  const std::vector<Bytes> whole = FeedInPieces(bytes, {bytes.size()});
  EXPECT_EQ(FeedInPieces(bytes, {1}), whole);
  EXPECT_EQ(FeedInPieces(bytes, {3, 700, 1, 56, 4096, 2}), whole);

  Bytes joined;
  for (const Bytes& chunk : whole) {
    EXPECT_LE(chunk.size(), kMaxChunkBytes);
    joined.insert(joined.end(), chunk.begin(), chunk.end());
  }
  EXPECT_EQ(joined, bytes);
  EXPECT_GT(whole.size(), 200u);  // about one chunk per 64 bytes
}

}  // namespace
}  // namespace nxtmap::fault_proxy
