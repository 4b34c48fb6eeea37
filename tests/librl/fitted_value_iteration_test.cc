// Tests of librl/fitted_value_iteration.h: the corridor's optimal values are found, the horizon
// cap and the terminal-cost convention act as documented, fixed state lists work, and results are
// bit-identical for 1 and 2 threads and after resuming from a checkpoint.
#include "librl/fitted_value_iteration.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "librl/eval.h"
#include "tests/librl/temp_path.h"
#include "tests/librl/toy_mdps.h"

namespace stormer::rl {
namespace {

using testing::Corridor;
using testing::PointNav;
using testing::ScopedThreads;

std::string TempPath(const std::string& name) { return testing::TempPath("fvi", name); }

// Corridor nets with all weights 0, so J_old = 0 in loop 1 (value iteration from below).
std::vector<Net> ZeroNets(const Corridor& mdp) {
  std::vector<Net> nets = mdp.MakeNets(1);
  for (Net& net : nets) net.mutable_params().setZero();
  return nets;
}

FviSettings CorridorSettings() {
  FviSettings s;
  s.num_states = 64;
  s.epochs = 300;
  return s;
}

double MaxError(const Corridor& mdp, const std::vector<Net>& nets, double offset) {
  Lookahead<Corridor> look(&mdp, LookaheadSettings{});
  return testing::MaxCorridorError(
      mdp, [&](int pos) { return look.Value(nets, {pos}); },
      [&](int pos) { return mdp.ModelCost(pos) + offset; });
}

TEST(FittedValueIteration, SolvesTheCorridor) {
  const ScopedThreads threads(1);
  const Corridor mdp;
  FittedValueIteration<Corridor> fvi(&mdp, ZeroNets(mdp), CorridorSettings());
  FviLoopStats stats;
  for (int l = 0; l < 14; ++l) stats = fvi.RunLoop();
  EXPECT_EQ(stats.loop, 14);
  EXPECT_EQ(stats.patterns, 64);
  EXPECT_LT(MaxError(mdp, fvi.nets(), 0.0), 0.01);
  // Greedy policy: the minimal number of steps from every cell.
  std::vector<Corridor::State> starts;
  std::vector<uint64_t> seeds;
  for (int pos = 0; pos < 8; ++pos) {
    starts.push_back({pos});
    seeds.push_back(pos);
  }
  const std::vector<EpisodeResult> r =
      RunGreedyEpisodes(mdp, fvi.nets(), starts, seeds, EvalSettings{});
  for (int pos = 0; pos < 8; ++pos) EXPECT_EQ(r[pos].steps, 8 - pos);
  // Each loop evaluates 3 model successors per state.
  EXPECT_EQ(fvi.model_calls(), 14 * 64 * 3);
}

TEST(FittedValueIteration, ChargingTheStepOnTerminalsShiftsValuesByOneStep) {
  const ScopedThreads threads(1);
  const Corridor mdp;
  FviSettings s = CorridorSettings();
  s.lookahead.charge_step_on_terminal = true;  // y = c_step + min_a J_old(M(s, a)) literally
  FittedValueIteration<Corridor> fvi(&mdp, ZeroNets(mdp), s);
  for (int l = 0; l < 14; ++l) fvi.RunLoop();
  EXPECT_LT(MaxError(mdp, fvi.nets(), mdp.StepCost()), 0.01);
}

// Corridor nets whose output is 0.5 everywhere.
std::vector<Net> HalfNets(const Corridor& mdp) {
  std::vector<Net> nets = ZeroNets(mdp);
  nets[0].mutable_bias(1)[0] = 0.5;
  return nets;
}

TEST(FittedValueIteration, HorizonCapBoundsTheTargets) {
  const Corridor mdp;
  // J_old = 0.5: uncapped targets of loop 1 are c + 0.5 away from the goal.
  FviSettings s = CorridorSettings();
  s.epochs = 1;
  FittedValueIteration<Corridor> uncapped(&mdp, HalfNets(mdp), s);
  uncapped.RunLoop();
  EXPECT_EQ(uncapped.last_dataset(0).targets.maxCoeff(), mdp.StepCost() + 0.5);
  s.horizon_cap = true;
  FittedValueIteration<Corridor> capped(&mdp, HalfNets(mdp), s);
  capped.RunLoop();  // loop 1: cap (1 + 1) c_step
  EXPECT_EQ(capped.last_dataset(0).targets.maxCoeff(), 2.0 * mdp.StepCost());
  capped.RunLoop();  // loop 2: cap 3 c_step
  EXPECT_LE(capped.last_dataset(0).targets.maxCoeff(), 3.0 * mdp.StepCost());
  s.horizon_cap = false;
  s.target_max = 0.1;
  FittedValueIteration<Corridor> clipped(&mdp, HalfNets(mdp), s);
  clipped.RunLoop();
  EXPECT_EQ(clipped.last_dataset(0).targets.maxCoeff(), 0.1);
}

TEST(FittedValueIteration, FixedStates) {
  const ScopedThreads threads(1);
  const Corridor mdp;
  FittedValueIteration<Corridor> fvi(&mdp, ZeroNets(mdp), CorridorSettings());
  std::vector<Corridor::State> grid;
  for (int pos = 0; pos < 8; ++pos) grid.push_back({pos});
  fvi.SetStates(grid);
  FviLoopStats stats;
  for (int l = 0; l < 12; ++l) stats = fvi.RunLoop();
  EXPECT_EQ(stats.patterns, 8);
  EXPECT_EQ(stats.terminal_states, 0);
  EXPECT_LT(MaxError(mdp, fvi.nets(), 0.0), 0.01);
  for (int pos = 0; pos < 8; ++pos) {
    EXPECT_NEAR(fvi.last_dataset(0).targets(0, pos), mdp.ModelCost(pos), 0.01);
  }
}

TEST(FittedValueIteration, TerminalStatesKeepTheirFixedValues) {
  const Corridor mdp;
  std::vector<Corridor::State> grid;
  for (int pos = -1; pos <= 8; ++pos) grid.push_back({pos});  // S-, cells 0..7, S+
  FittedValueIteration<Corridor> fvi(&mdp, HalfNets(mdp), CorridorSettings());
  fvi.SetStates(grid);
  const FviLoopStats stats = fvi.RunLoop();
  EXPECT_EQ(stats.patterns, 10);
  EXPECT_EQ(stats.terminal_states, 2);
  const Dataset& d = fvi.last_dataset(0);
  EXPECT_EQ(d.targets(0, 0), 1.0);  // S-
  EXPECT_EQ(d.targets(0, 8), 0.0);  // cell 7: the goal is one step away
  EXPECT_EQ(d.targets(0, 9), 0.0);  // S+
  EXPECT_EQ(d.targets(0, 4), mdp.StepCost() + 0.5);
  FviSettings skip = CorridorSettings();
  skip.include_terminal_states = false;
  FittedValueIteration<Corridor> without(&mdp, HalfNets(mdp), skip);
  without.SetStates(grid);
  const FviLoopStats skipped = without.RunLoop();
  EXPECT_EQ(skipped.patterns, 8);
  EXPECT_EQ(skipped.terminal_states, 2);
}

std::vector<Net> TrainPoint(int threads, int loops) {
  const PointNav mdp;
  FviSettings s;
  s.num_states = 600;
  s.epochs = 20;
  s.resample_each_loop = true;
  const ScopedThreads scoped(threads);
  FittedValueIteration<PointNav> fvi(&mdp, mdp.MakeNets(1), s);
  for (int l = 0; l < loops; ++l) fvi.RunLoop();
  return fvi.nets();
}

TEST(FittedValueIteration, BitIdenticalForOneAndTwoThreads) {
  const std::vector<Net> one = TrainPoint(1, 2);
  const std::vector<Net> two = TrainPoint(2, 2);
  for (size_t k = 0; k < one.size(); ++k) {
    for (int i = 0; i < one[k].num_params(); ++i) {
      ASSERT_EQ(one[k].params()[i], two[k].params()[i]) << "net " << k << " weight " << i;
    }
  }
}

TEST(FittedValueIteration, ResumesBitIdenticallyFromACheckpoint) {
  const PointNav mdp;
  FviSettings s;
  s.num_states = 300;
  s.epochs = 20;
  s.resample_each_loop = true;
  s.reinit_each_loop = false;  // warm start: the nets carry over between loops
  FittedValueIteration<PointNav> straight(&mdp, mdp.MakeNets(1), s);
  for (int l = 0; l < 4; ++l) straight.RunLoop();
  const std::string path = TempPath("fvi.ckpt");
  {
    FittedValueIteration<PointNav> first(&mdp, mdp.MakeNets(1), s);
    for (int l = 0; l < 2; ++l) first.RunLoop();
    first.SaveCheckpointFile(path);
  }
  FittedValueIteration<PointNav> resumed(&mdp, mdp.MakeNets(9), s);
  resumed.LoadCheckpointFile(path);
  EXPECT_EQ(resumed.loop(), 2);
  for (int l = 0; l < 2; ++l) resumed.RunLoop();
  for (size_t k = 0; k < straight.nets().size(); ++k) {
    EXPECT_TRUE(straight.nets()[k] == resumed.nets()[k]) << k;
  }
  EXPECT_EQ(straight.model_calls(), resumed.model_calls());
  // An RTDP trainer or other settings cannot use this checkpoint.
  FviSettings other = s;
  other.epochs = 21;
  FittedValueIteration<PointNav> wrong(&mdp, mdp.MakeNets(1), other);
  EXPECT_THROW(wrong.LoadCheckpointFile(path), FileError);
  std::filesystem::remove(path);
}

TEST(FittedValueIteration, ResumeNeedsTheSameFixedStates) {
  const Corridor mdp;
  FittedValueIteration<Corridor> a(&mdp, ZeroNets(mdp), CorridorSettings());
  a.SetStates({{0}, {3}, {5}});
  a.RunLoop();
  const TrainerCheckpoint checkpoint = a.MakeCheckpoint();
  FittedValueIteration<Corridor> same(&mdp, ZeroNets(mdp), CorridorSettings());
  same.SetStates({{0}, {3}, {5}});
  EXPECT_NO_THROW(same.RestoreCheckpoint(checkpoint));
  FittedValueIteration<Corridor> other(&mdp, ZeroNets(mdp), CorridorSettings());
  other.SetStates({{0}, {3}, {6}});
  EXPECT_THROW(other.RestoreCheckpoint(checkpoint), FileError);
  FittedValueIteration<Corridor> sampled(&mdp, ZeroNets(mdp), CorridorSettings());
  EXPECT_THROW(sampled.RestoreCheckpoint(checkpoint), FileError);
}

}  // namespace
}  // namespace stormer::rl
