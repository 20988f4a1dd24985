// nxtmap-frame-integrity: how many damaged frames each frame check lets through
// (protocol/README.md section 2). Encodes random valid frames, replaces each byte on the
// wire by another with probability --p, feeds the stream to the parser, and counts the
// frames delivered that were never sent (false accepts), those of them that decode as valid
// messages, and the time taken. --version 2 is CRC-32C, --version 1 version 1's CRC-16.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <thread>

#include "tools/frame_integrity/frame_integrity.h"

int main(int argc, char** argv) {
  using namespace nxtmap;
  CLI::App app{"nxtmap-frame-integrity: measured false accepts of the frame checks"};
  integrity::IntegrityOptions options;
  int version = options.version;
  options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("--version", version, "framing: 2 (CRC-32C) or 1 (version 1's CRC-16)")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  app.add_option("--frames", options.frames, "frames to send")->capture_default_str();
  app.add_option("--p", options.byte_error_rate,
                 "probability that a byte on the wire is replaced by another")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "seed of the frames and the damage")
      ->capture_default_str();
  app.add_option("--threads", options.threads, "threads (default: one per core)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  options.version = static_cast<std::uint8_t>(version);

  const integrity::IntegrityCounts c = integrity::MeasureIntegrity(options);
  const auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  std::printf("nxtmap-frame-integrity: version %d framing (%s), %llu frames, byte error rate "
              "%g, seed %llu, %d threads\n",
              version, version == 1 ? "CRC-16" : "CRC-32C", u(c.frames), options.byte_error_rate,
              u(options.seed), options.threads);
  std::printf("damaged %llu (%.1f%%), delivered %llu, genuine %llu\n", u(c.damaged),
              c.frames ? 100.0 * static_cast<double>(c.damaged) / static_cast<double>(c.frames)
                       : 0.0,
              u(c.delivered), u(c.genuine));
  std::printf("false accepts %llu, of which %llu decode as valid messages and %llu came through "
              "a version byte damaged into 1\n",
              u(c.false_accepts), u(c.false_decoded), u(c.false_version1));
  std::printf("parser: check errors %llu, framing errors %llu, overlong %llu, version errors "
              "%llu\n",
              u(c.parser.crc_errors), u(c.parser.framing_errors), u(c.parser.overlong),
              u(c.parser.version_errors));
  std::printf("time %.1f s (%.2f million frames/s)\n", c.seconds,
              c.seconds > 0 ? static_cast<double>(c.frames) / c.seconds / 1e6 : 0.0);
  return 0;
}
