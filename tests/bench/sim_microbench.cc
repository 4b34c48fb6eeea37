// Catch2 micro-benchmarks of the simulator's hot paths (run by hand: build/bin/microbench).
// They print timings; they assert nothing about speed.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#include <vector>

#include "libsim/scenario.h"
#include "libsim/step.h"

namespace {

using stormer::sim::Command;
using stormer::sim::Params;
using stormer::sim::WorldState;

TEST_CASE("Step") {
  const Params p;
  const std::vector<Command> dash4(4, Command::Dash(100));
  const std::vector<Command> none4(4, Command::None());
  const std::vector<Command> turn_kick = {Command::Kick(80, 30), Command::Turn(20),
                                          Command::Dash(100, 45), Command::Dash(60)};
  const WorldState start2 = stormer::sim::Make2v2World(p, 1);
  const WorldState start1 = stormer::sim::Make1v0World(p, 1);

  BENCHMARK_ADVANCED("1v0 dash, noise")(Catch::Benchmark::Chronometer meter) {
    WorldState s = start1;
    const Command c = Command::Dash(100);
    meter.measure([&] { return stormer::sim::Step(p, &s, std::span<const Command>(&c, 1)).kicks; });
  };
  BENCHMARK_ADVANCED("2v2 all dash, noise")(Catch::Benchmark::Chronometer meter) {
    WorldState s = start2;
    meter.measure([&] { return stormer::sim::Step(p, &s, dash4).kicks; });
  };
  BENCHMARK_ADVANCED("2v2 no commands, noise")(Catch::Benchmark::Chronometer meter) {
    WorldState s = start2;
    meter.measure([&] { return stormer::sim::Step(p, &s, none4).kicks; });
  };
  BENCHMARK_ADVANCED("2v2 kick/turn/dash mix, noise")(Catch::Benchmark::Chronometer meter) {
    WorldState s = start2;
    meter.measure([&] { return stormer::sim::Step(p, &s, turn_kick).kicks; });
  };
  BENCHMARK_ADVANCED("2v2 all dash, noise off")(Catch::Benchmark::Chronometer meter) {
    WorldState s = start2;
    meter.measure(
        [&] { return stormer::sim::Step(p, &s, dash4, {.noise = false, .referee = false}).kicks; });
  };
  BENCHMARK_ADVANCED("WorldState copy (2v2)")(Catch::Benchmark::Chronometer meter) {
    WorldState s;
    meter.measure([&] {
      s = start2;
      return s.num_players;
    });
  };
}

}  // namespace
