// Encode and parse throughput of the nxtmap link (frames/s and bytes/s), over the sample
// messages of every type (protocol/test_messages.h), and the cost of each frame check.
// Run from a Release build:
//   build/release/tools/bench_protocol/bench_protocol

#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "protocol/crc32c.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

std::vector<std::uint8_t> SampleStream(std::size_t repeats) {
  std::vector<std::uint8_t> stream;
  std::uint8_t seq = 0;
  for (std::size_t r = 0; r < repeats; ++r) {
    for (const Message& m : testing::SampleMessages()) {
      const FrameHeader h{kProtocolMajor, static_cast<std::uint8_t>(TypeOf(m)), seq++, 0,
                          kFlagAckRequested};
      const std::vector<std::uint8_t> f = EncodeFrame(h, Encode(m));
      stream.insert(stream.end(), f.begin(), f.end());
    }
  }
  return stream;
}

// Message -> payload -> complete frame into a fixed buffer.
void BM_EncodeMessageAndFrame(benchmark::State& state) {
  const std::vector<Message> messages = testing::SampleMessages();
  std::array<std::uint8_t, kMaxEncodedFrameSize> out{};
  std::size_t i = 0, bytes = 0;
  for (auto _ : state) {
    const Message& m = messages[i++ % messages.size()];
    const std::vector<std::uint8_t> payload = Encode(m);
    const FrameHeader h{kProtocolMajor, static_cast<std::uint8_t>(TypeOf(m)), 1, 0, 0};
    bytes += EncodeFrame(h, payload, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_EncodeMessageAndFrame);

// Framing only: header + 40-byte payload (a SweepReadings frame of two readings) -> frame,
// with the check of version state.range(0): 2 is CRC-32C, 1 version 1's CRC-16.
void BM_EncodeFrameOnly(benchmark::State& state) {
  const std::vector<std::uint8_t> payload = Encode(testing::SampleMessages()[11]);
  const auto version = static_cast<std::uint8_t>(state.range(0));
  std::array<std::uint8_t, kMaxEncodedFrameSize> out{};
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes += EncodeFrame(FrameHeader{version, 0x16, 1, 0, 1}, payload, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_EncodeFrameOnly)->Arg(2)->Arg(1);

// The two checks alone over a largest raw frame's 53 covered bytes.
void BM_Crc32c(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes(kHeaderSize + kMaxPayloadSize, 0x5A);
  for (auto _ : state) benchmark::DoNotOptimize(Crc32c(bytes));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc32c);

void BM_Crc16(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes(kHeaderSize + kMaxPayloadSize, 0x5A);
  for (auto _ : state) benchmark::DoNotOptimize(Crc16(bytes));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc16);

// Parse a stream of frames of every type, fed in chunks of state.range(0) bytes.
void BM_ParseStream(benchmark::State& state) {
  const std::vector<std::uint8_t> stream = SampleStream(100);
  const auto chunk = static_cast<std::size_t>(state.range(0));
  std::size_t frames = 0;
  for (auto _ : state) {
    FrameParser parser;
    for (std::size_t pos = 0; pos < stream.size(); pos += chunk) {
      parser.Feed(std::span(stream).subspan(pos, std::min(chunk, stream.size() - pos)));
      while (std::optional<Frame> f = parser.Next()) {
        benchmark::DoNotOptimize(f->header.seq);
        ++frames;
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_ParseStream)->Arg(1)->Arg(64)->Arg(4096);

// Parse and decode every frame into a Message.
void BM_ParseAndDecode(benchmark::State& state) {
  const std::vector<std::uint8_t> stream = SampleStream(100);
  std::size_t frames = 0;
  for (auto _ : state) {
    FrameParser parser;
    parser.Feed(stream);
    while (std::optional<Frame> f = parser.Next()) {
      Result<Message> m = Decode(*ToMessageType(f->header.type), f->payload());
      benchmark::DoNotOptimize(m.ok());
      ++frames;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_ParseAndDecode);

}  // namespace
}  // namespace nxtmap::protocol

BENCHMARK_MAIN();
