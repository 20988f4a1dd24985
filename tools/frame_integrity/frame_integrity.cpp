#include "tools/frame_integrity/frame_integrity.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "common/check.h"
#include "common/rng.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "tools/frame_integrity/random_message.h"

namespace nxtmap::integrity {
namespace {

using protocol::FrameHeader;

// Frames per batch: a delivered frame is looked up among its batch's frames (a damaged
// delimiter can join or split frames, but never across the clean delimiter ending a batch).
constexpr std::size_t kBatch = 512;

// FNV-1a over a frame's header and payload: the key of the batch's lookup, confirmed byte
// for byte.
std::uint64_t Fingerprint(const FrameHeader& h, std::span<const std::uint8_t> payload) {
  std::uint64_t x = 0xcbf29ce484222325ull;
  auto mix = [&x](std::uint8_t b) { x = (x ^ b) * 0x100000001b3ull; };
  for (std::uint8_t b : {h.version, h.type, h.seq, h.ack, h.flags}) mix(b);
  for (std::uint8_t b : payload) mix(b);
  return x;
}

struct SentFrame {
  std::uint64_t fingerprint;
  FrameHeader header;
  std::array<std::uint8_t, protocol::kMaxPayloadSize> payload;
  std::size_t payload_size;
  bool operator<(const SentFrame& o) const { return fingerprint < o.fingerprint; }
};

bool SameFrame(const SentFrame& s, const protocol::Frame& f) {
  return s.header == f.header && s.payload_size == f.payload_size &&
         std::equal(f.payload().begin(), f.payload().end(), s.payload.begin());
}

void Add(protocol::FrameParserCounters& to, const protocol::FrameParserCounters& c) {
  to.ok += c.ok;
  to.crc_errors += c.crc_errors;
  to.framing_errors += c.framing_errors;
  to.overlong += c.overlong;
  to.version_errors += c.version_errors;
}

// One thread's share: `frames` frames from `rng`.
IntegrityCounts Run(std::uint8_t version, std::uint64_t frames, double p, Rng rng) {
  IntegrityCounts counts;
  protocol::FrameParser parser(version);
  std::vector<SentFrame> sent;
  std::vector<std::uint8_t> stream;
  std::vector<std::size_t> frame_end;  // the end of each frame's bytes in `stream`
  std::vector<bool> hit;
  // The distance to the next replaced byte is geometric: floor(log U / log(1 - p)).
  const double log_keep = std::log1p(-p);
  auto next_gap = [&]() -> std::uint64_t {
    if (p <= 0) return UINT64_MAX;
    if (p >= 1) return 0;
    double u = rng.Uniform();
    while (u <= 0) u = rng.Uniform();
    return static_cast<std::uint64_t>(std::floor(std::log(u) / log_keep));
  };
  std::uint64_t gap = next_gap();

  for (std::uint64_t done = 0; done < frames;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatch, frames - done));
    sent.clear();
    stream.clear();
    frame_end.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const protocol::Message m = RandomMessage(rng);
      const protocol::MessageType type = protocol::TypeOf(m);
      SentFrame s{};
      s.header = {version, static_cast<std::uint8_t>(type), static_cast<std::uint8_t>(rng()),
                  static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng() & 0x07)};
      const std::vector<std::uint8_t> payload = protocol::Encode(m);
      s.payload_size = payload.size();
      std::copy(payload.begin(), payload.end(), s.payload.begin());
      s.fingerprint = Fingerprint(s.header, payload);
      sent.push_back(s);
      const std::size_t at = stream.size();
      stream.resize(at + protocol::kMaxEncodedFrameSize);
      const std::size_t size =
          protocol::EncodeFrame(s.header, payload, std::span(stream).subspan(at));
      stream.resize(at + size);
      frame_end.push_back(stream.size());
    }
    // The channel.
    hit.assign(n, false);
    std::size_t frame = 0;
    for (std::uint64_t pos = gap; pos < stream.size(); pos += 1 + next_gap()) {
      stream[pos] ^= static_cast<std::uint8_t>(1 + rng.UniformIndex(255));
      while (frame_end[frame] <= pos) ++frame;
      hit[frame] = true;
    }
    // The rest of the last gap would be distributed as a fresh one (the geometric
    // distribution has no memory), so the next batch draws anew.
    gap = next_gap();
    stream.push_back(protocol::kDelimiter);  // ends the batch cleanly
    counts.damaged += static_cast<std::uint64_t>(std::count(hit.begin(), hit.end(), true));

    std::sort(sent.begin(), sent.end());
    parser.Feed(stream);
    while (std::optional<protocol::Frame> f = parser.Next()) {
      ++counts.delivered;
      SentFrame key{};
      key.fingerprint = Fingerprint(f->header, f->payload());
      bool genuine = false;
      for (auto it = std::lower_bound(sent.begin(), sent.end(), key);
           it != sent.end() && it->fingerprint == key.fingerprint; ++it) {
        genuine = genuine || SameFrame(*it, *f);
      }
      if (genuine) {
        ++counts.genuine;
        continue;
      }
      ++counts.false_accepts;
      if (f->header.version == 1 && version != 1) ++counts.false_version1;
      if (const std::optional<protocol::MessageType> type =
              protocol::ToMessageType(f->header.type)) {
        if (protocol::Decode(*type, f->payload()).ok()) ++counts.false_decoded;
      }
    }
    done += n;
  }
  counts.frames = frames;
  counts.parser = parser.counters();
  return counts;
}

}  // namespace

IntegrityCounts MeasureIntegrity(const IntegrityOptions& options) {
  NXTMAP_CHECK(options.threads >= 1, "MeasureIntegrity needs at least one thread");
  NXTMAP_CHECK(options.byte_error_rate >= 0 && options.byte_error_rate <= 1,
               "byte error rate outside 0..1");
  const auto start = std::chrono::steady_clock::now();
  const auto threads = static_cast<std::uint64_t>(options.threads);
  std::vector<IntegrityCounts> parts(threads);
  std::vector<std::thread> workers;
  for (std::uint64_t t = 0; t < threads; ++t) {
    const std::uint64_t share = options.frames / threads + (t < options.frames % threads ? 1 : 0);
    // Each thread's generator from the seed and its index (splitmix64 spreads the seeds).
    Rng rng(options.seed * 0x9E3779B97F4A7C15ull + t);
    workers.emplace_back([&, t, share, rng] {
      parts[t] = Run(options.version, share, options.byte_error_rate, rng);
    });
  }
  for (std::thread& w : workers) w.join();
  IntegrityCounts total;
  for (const IntegrityCounts& c : parts) {
    total.frames += c.frames;
    total.damaged += c.damaged;
    total.delivered += c.delivered;
    total.genuine += c.genuine;
    total.false_accepts += c.false_accepts;
    total.false_decoded += c.false_decoded;
    total.false_version1 += c.false_version1;
    Add(total.parser, c.parser);
  }
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace nxtmap::integrity
