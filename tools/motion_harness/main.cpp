// nxtmap-motion-harness: samples the motion model (seed Algorithm 2, with the default
// MotionNoise) for the seed's two test movements, a 0.3 m straight move and a 90 degree
// turn followed by 0.3 m, draws both clouds of end positions to a PNG like the seed's
// Figure 3.4, and prints each cloud's spread (seed 3.2: tight for the straight line,
// spread out after the turn).
//
//   nxtmap-motion-harness [--out FILE.png] [--seed N] [--samples 100]
//
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 written; 2 bad command line; 5 the
// picture could not be written.

#include <CLI/CLI.hpp>
#include <QByteArray>
#include <QGuiApplication>
#include <QString>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "common/exit_codes.h"
#include "common/rng.h"
#include "server/mapping/motion_model.h"
#include "tools/motion_harness/draw_clouds.h"
#include "tools/motion_harness/motion_clouds.h"

int main(int argc, char** argv) {
  using namespace nxtmap;
  std::string out = "motion_harness.png";
  std::uint64_t seed = 1;
  int samples = tools::kSeedSamples;
  int size_px = 800;
  CLI::App cli{"Samples the nxtmap motion model and plots the end positions (seed Figure 3.4)\n\n" +
               exit_code::ExitCodesHelp({{"0", "the picture is written"},
                                         {"2", "bad command line"},
                                         {"5", "the picture could not be written"}})};
  cli.add_option("--out", out, "PNG file to write")->capture_default_str();
  cli.add_option("--seed", seed, "seed of the random generator")->capture_default_str();
  cli.add_option("--samples", samples, "samples per movement")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cli.add_option("--size", size_px, "picture width and height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(200, 8000));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-motion-harness: " << e.what() << "\n(see nxtmap-motion-harness --help)\n";
    return nxtmap::exit_code::kBadInput;
  }

  // QPainter's text needs a QGuiApplication; no display is needed for a QImage.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  int qt_argc = 1;
  char* qt_argv[] = {argv[0], nullptr};
  QGuiApplication app(qt_argc, qt_argv);

  const MotionNoise noise;  // the defaults: ~5 degrees on a 90 degree turn (3 sigma)
  Rng rng(seed);
  std::vector<tools::Cloud> clouds;
  for (const tools::Movement& m : tools::SeedMovements()) {
    clouds.push_back(tools::SampleCloud(m, samples, noise, rng));
  }
  std::printf("motion noise: a %.4g rad/rad, b %.4g rad/m, c %.4g m/m, d %.4g m/rad; seed %llu\n",
              noise.a, noise.b, noise.c, noise.d, static_cast<unsigned long long>(seed));
  for (const tools::Cloud& c : clouds) std::printf("%s\n", tools::FormatSpread(c).c_str());

  const std::string title = "Motion model, " + std::to_string(samples) +
                            " samples per movement (seed " + std::to_string(seed) + ")";
  const QImage image = tools::DrawClouds(clouds, title, size_px);
  if (!image.save(QString::fromStdString(out), "PNG")) {
    std::fprintf(stderr, "nxtmap-motion-harness: cannot write %s\n", out.c_str());
    return exit_code::kFailed;
  }
  std::printf("wrote %s (%dx%d)\n", out.c_str(), image.width(), image.height());
  return 0;
}
