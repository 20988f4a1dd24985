// nxtmap-nxt-timing: what a sweep costs the NXT driver in robot time at a link's latency.
// The driver (NxtDrive, NxtUltrasonic, the sweep of robot-client/app) runs against the
// virtual brick in-process on one fake clock, each telegram costing --telegram-ms of brick
// time and a reply-required one --reply-penalty-ms more (docs/nxt.md §1.8), so the figure is
// the brick's time, the same on any machine, and the telegrams are counted by command.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 timed; 2 bad command line or
// world; 5 a sweep failed.

#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/exit_codes.h"
#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/sweep_spec.h"
#include "common/world/arenas.h"
#include "robot-client/app/sonar_reader.h"
#include "robot-client/app/sweep_executor.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/virtual_nxt/loopback_brick_stream.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace {

using namespace nxtmap;

struct SweepTiming {
  double robot_s = 0.0;
  int readings = 0, echoes = 0, failed = 0;
  int telegrams = 0;
  std::vector<std::pair<std::string, int>> by_command;
};

Result<SweepTiming> TimeSweep(const world::World& world, int telegram_ms, int penalty_ms,
                              int readings, const robot::SonarReaderOptions& sonar_options,
                              double i2c_error_rate, std::uint64_t seed) {
  Rng body_rng(seed), sonar_rng(seed + 1);
  FakeClock clock;
  sim::SimRobot body(world, sim::SimRobotOptions{}, body_rng);
  nxt::VirtualBrickOptions brick_options;
  brick_options.telegram_duration = std::chrono::milliseconds(telegram_ms);
  brick_options.reply_penalty = std::chrono::milliseconds(penalty_ms);
  brick_options.i2c_error_rate = i2c_error_rate;
  nxt::VirtualBrick virtual_brick(body, clock, sonar_rng, brick_options);
  nxt::LoopbackBrickStream stream(virtual_brick);
  nxt::NxtBrick brick(stream);
  Result<std::unique_ptr<nxt::NxtDrive>> drive = nxt::NxtDrive::Create(brick, clock);
  if (!drive) return drive.error();
  Result<std::unique_ptr<nxt::NxtUltrasonic>> sonar = nxt::NxtUltrasonic::Create(brick, clock);
  if (!sonar) return sonar.error();
  robot::SonarReader reader(**sonar, **drive, sonar_options);
  robot::SweepExecutor sweep(**drive, reader);

  const int before = stream.telegrams();
  std::array<int, 256> before_by{};
  for (int op = 0; op < 256; ++op) before_by[op] = stream.telegrams(static_cast<std::uint8_t>(op));
  const TimePoint start = clock.Now();
  if (Status s = sweep.Start({readings, kSweepStepRad}); !s) return s.error();
  while (sweep.active()) {
    Result<bool> going = sweep.Step();
    if (!going) return going.error();
  }
  SweepTiming t;
  t.robot_s = std::chrono::duration<double>(clock.Now() - start).count();
  t.readings = static_cast<int>(sweep.readings().size());
  for (const SonarReading& r : sweep.readings()) {
    t.echoes += r.range_m ? 1 : 0;
    t.failed += r.failed ? 1 : 0;
  }
  t.telegrams = stream.telegrams() - before;
  for (int op = 0; op < 256; ++op) {
    const int n = stream.telegrams(static_cast<std::uint8_t>(op)) - before_by[op];
    if (n > 0) t.by_command.emplace_back(nxt::OpcodeName(static_cast<std::uint8_t>(op)), n);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "nxtmap-nxt-timing: the robot time of a sweep on the NXT driver at a link's latency, "
      "on the virtual brick in-process (brick time, the same on any machine)\n\n" +
      exit_code::ExitCodesHelp({{"0", "every sweep timed"},
                                {"2", "bad command line, sonar options or world"},
                                {"5", "a sweep failed"}})};
  std::vector<int> telegram_ms{10, 60, 150};
  int penalty_ms = 30;
  int readings = kSweepReadings;
  std::string world_spec = "default";
  std::uint64_t seed = 1;
  double i2c_error_rate = 0.0;
  robot::SonarReaderOptions sonar;
  sonar.filter.agreeing_pings = 3;
  app.add_option("--telegram-ms", telegram_ms, "brick time a telegram costs (one or more)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--reply-penalty-ms", penalty_ms, "brick time a reply costs on top")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--readings", readings, "readings in the sweep")
      ->check(CLI::Range(1, 48))
      ->capture_default_str();
  app.add_option("--pings", sonar.filter.pings, "pings per filtered reading")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  app.add_option("--agreeing-pings", sonar.filter.agreeing_pings,
                 "end a reading once this many first pings agree (0: never)")
      ->capture_default_str();
  app.add_option("--i2c-error-rate", i2c_error_rate, "injected I2C errors per query")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--world", world_spec, "a world file or a built-in arena")->capture_default_str();
  app.add_option("--seed", seed, "seed of the body's and the sonar's noise")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-nxt-timing: " << e.what() << "\n(see nxtmap-nxt-timing --help)\n";
    return exit_code::kBadInput;
  }
  if (Status valid = robot::Validate(sonar); !valid) {
    std::cerr << "nxtmap-nxt-timing: " << valid.error().message << "\n";
    return exit_code::kBadInput;
  }
  Result<world::World> world = world::LoadWorld(world_spec);
  if (!world) {
    std::cerr << "nxtmap-nxt-timing: " << world.error().ToString() << "\n";
    return exit_code::kBadInput;
  }
  for (const int ms : telegram_ms) {
    Result<SweepTiming> t =
        TimeSweep(*world, ms, penalty_ms, readings, sonar, i2c_error_rate, seed);
    if (!t) {
      std::cerr << "nxtmap-nxt-timing: at " << ms << " ms: " << t.error().ToString() << "\n";
      return exit_code::kFailed;
    }
    char line[160];
    std::snprintf(line, sizeof line, "%.1f s robot time (%.2f s a reading)", t->robot_s,
                  t->robot_s / t->readings);
    std::cout << ms << " ms a telegram (+" << penalty_ms << " ms a reply): sweep of "
              << t->readings << " readings: " << line << ", " << t->echoes << " echoes, "
              << t->failed << " failed; " << t->telegrams << " telegrams (";
    for (std::size_t i = 0; i < t->by_command.size(); ++i) {
      std::cout << (i ? ", " : "") << t->by_command[i].first << " " << t->by_command[i].second;
    }
    std::cout << ")" << std::endl;
  }
  return exit_code::kOk;
}
