// Tests of librl/rtdp.h: RTDP (online and cycle-batch) solves corridors with known optimal values,
// learns the noise-free model's values when the real steps are noisy, learns expected values with
// noisy lookahead samples, routes states to several nets, gives bit-identical weights for 1, 2
// and 3 OpenMP threads, resumes bit-identically from a checkpoint, and pre-trains optimistically.
#include "librl/rtdp.h"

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

std::string TempPath(const std::string& name) { return testing::TempPath("rtdp", name); }

// Largest |J(pos) - expected(pos)| over the corridor's cells.
double MaxError(const Corridor& mdp, const std::vector<Net>& nets, double p) {
  Lookahead<Corridor> look(&mdp, LookaheadSettings{});
  return testing::MaxCorridorError(
      mdp, [&](int pos) { return look.Value(nets, {pos}); },
      [&](int pos) { return mdp.OptimalCost(pos, p); });
}

// The greedy policy reaches the goal from every cell in the minimal number of steps.
void ExpectOptimalPolicy(const Corridor& mdp, const std::vector<Net>& nets) {
  std::vector<Corridor::State> starts;
  std::vector<uint64_t> seeds;
  for (int pos = 0; pos < mdp.options().length; ++pos) {
    starts.push_back({pos});
    seeds.push_back(1000000 + pos);
  }
  Corridor::Options o = mdp.options();
  o.success_prob = 1.0;
  const Corridor deterministic(o);
  const std::vector<EpisodeResult> r =
      RunGreedyEpisodes(deterministic, nets, starts, seeds, EvalSettings{});
  for (int pos = 0; pos < o.length; ++pos) {
    EXPECT_TRUE(r[pos].success()) << "from cell " << pos;
    EXPECT_EQ(r[pos].steps, o.length - pos) << "from cell " << pos;
  }
}

RtdpSettings CorridorSettings(RtdpUpdate update) {
  RtdpSettings s;
  s.seed = 1;
  s.trials_per_cycle = 100;
  s.update = update;
  s.backprop.learning_rate = 0.1;
  s.rprop_epochs = 100;
  return s;
}

TEST(Rtdp, OnlineSolvesTheCorridor) {
  const ScopedThreads threads(1);
  const Corridor mdp;  // 8 cells, c = 0.05: J*(pos) = 0.05 (7 - pos)
  Rtdp<Corridor> rtdp(&mdp, mdp.MakeNets(1), CorridorSettings(RtdpUpdate::kOnline));
  for (int c = 0; c < 30; ++c) rtdp.RunCycle();
  EXPECT_LT(MaxError(mdp, rtdp.nets(), 1.0), 0.015);  // 30 % of one step's cost
  ExpectOptimalPolicy(mdp, rtdp.nets());
  EXPECT_EQ(rtdp.cycle(), 30);
  EXPECT_EQ(rtdp.trials(), 3000);
  // Every backed-up state is followed by one real step.
  EXPECT_EQ(rtdp.updates(), rtdp.steps());
  EXPECT_EQ(rtdp.model_calls(), 3 * rtdp.updates());
}

TEST(Rtdp, CycleBatchSolvesTheCorridor) {
  const ScopedThreads threads(1);
  const Corridor mdp;
  Rtdp<Corridor> rtdp(&mdp, mdp.MakeNets(1), CorridorSettings(RtdpUpdate::kCycleBatch));
  RtdpCycleStats last;
  for (int c = 0; c < 40; ++c) last = rtdp.RunCycle();
  EXPECT_LT(MaxError(mdp, rtdp.nets(), 1.0), 0.015);
  ExpectOptimalPolicy(mdp, rtdp.nets());
  EXPECT_EQ(last.successes, 100);
  EXPECT_EQ(rtdp.updates(), rtdp.steps());
  EXPECT_GT(last.updates, 0);
  EXPECT_LT(last.train_error, 1e-4);
}

TEST(Rtdp, TimeoutTargetBacksUpTheStateATrialIsCutIn) {
  const ScopedThreads threads(1);
  // Trials of 2 steps: from cells 0..5 (3 or more steps from the goal) every trial times out.
  Corridor::Options o;
  o.max_steps = 2;
  const Corridor mdp(o);
  for (RtdpUpdate update : {RtdpUpdate::kOnline, RtdpUpdate::kCycleBatch}) {
    RtdpSettings cut = CorridorSettings(update);
    RtdpSettings failing = cut;
    failing.timeout_target = 1.0;
    EXPECT_NE(SettingsHash(cut), SettingsHash(failing));
    Rtdp<Corridor> plain(&mdp, mdp.MakeNets(1), cut);
    Rtdp<Corridor> timed(&mdp, mdp.MakeNets(1), failing);
    RtdpCycleStats plain_stats, timed_stats;
    int64_t timeouts = 0;
    for (int c = 0; c < 30; ++c) {
      plain_stats = plain.RunCycle();
      timed_stats = timed.RunCycle();
      timeouts += timed_stats.timeouts;
    }
    EXPECT_GT(timeouts, 0);
    // Without it every backed-up state is followed by a real step; with it each timeout adds one.
    EXPECT_EQ(plain.updates(), plain.steps());
    EXPECT_EQ(timed.updates(), timed.steps() + timeouts);
    // Cell 2 is the cut state of every trial from cell 0: plain RTDP learns its model
    // value, the timeout target pulls it towards the failure value.
    Lookahead<Corridor> look(&mdp, LookaheadSettings{});
    EXPECT_LT(std::abs(look.Value(plain.nets(), {2}) - mdp.ModelCost(2)), 0.05);
    EXPECT_GT(look.Value(timed.nets(), {2}), mdp.ModelCost(2) + 0.3);
  }
}

TEST(Rtdp, NoisyStepsStillLearnTheModelValues) {
  const ScopedThreads threads(1);
  // Real moves succeed with probability 0.7, but targets use the noise-free model, so J converges
  // to the model's values (7 - pos) c, not to the expected costs (d - p) c / p.
  Corridor::Options o;
  o.success_prob = 0.7;
  const Corridor mdp(o);
  Rtdp<Corridor> rtdp(&mdp, mdp.MakeNets(1), CorridorSettings(RtdpUpdate::kOnline));
  for (int c = 0; c < 30; ++c) rtdp.RunCycle();
  EXPECT_LT(MaxError(mdp, rtdp.nets(), 1.0), 0.015);
  EXPECT_GT(MaxError(mdp, rtdp.nets(), 0.7), 0.1);
  EXPECT_GT(rtdp.steps(), 3000 * 4);  // the noisy walks take longer than the model says
}

TEST(Rtdp, NoisyLookaheadSamplesLearnExpectedValues) {
  const ScopedThreads threads(1);
  Corridor::Options o;
  o.success_prob = 0.7;
  const Corridor mdp(o);
  RtdpSettings s = CorridorSettings(RtdpUpdate::kOnline);
  s.lookahead.noisy_samples = 8;
  Rtdp<Corridor> rtdp(&mdp, mdp.MakeNets(1), s);
  for (int c = 0; c < 30; ++c) rtdp.RunCycle();
  // Targets are sample means over 8 draws, so J only approaches the expected costs (spread
  // c / p = 0.071 per cell) up to the noise of online updates.
  EXPECT_LT(MaxError(mdp, rtdp.nets(), 0.7), 0.04);
  EXPECT_GT(MaxError(mdp, rtdp.nets(), 1.0), 0.1);
  EXPECT_EQ(rtdp.model_calls(), 24 * rtdp.updates());
}

TEST(Rtdp, SeveralNetsSelectedByState) {
  const ScopedThreads threads(1);
  Corridor::Options o;
  o.num_nets = 2;  // even and odd cells have their own nets
  const Corridor mdp(o);
  Rtdp<Corridor> rtdp(&mdp, mdp.MakeNets(1), CorridorSettings(RtdpUpdate::kOnline));
  for (int c = 0; c < 30; ++c) rtdp.RunCycle();
  EXPECT_LT(MaxError(mdp, rtdp.nets(), 1.0), 0.015);
  ExpectOptimalPolicy(mdp, rtdp.nets());
}

TEST(Rtdp, RejectsBadConstruction) {
  const PointNav mdp;
  std::vector<Net> nets = mdp.MakeNets(1);
  nets.pop_back();
  EXPECT_THROW(Rtdp<PointNav>(&mdp, nets, RtdpSettings{}), std::invalid_argument);
  RtdpSettings s;
  s.trials_per_cycle = 0;
  EXPECT_THROW(Rtdp<PointNav>(&mdp, mdp.MakeNets(1), s), std::invalid_argument);
}

// Settings exercising momentum, persistent Rprop state, exploration and pre-training. With
// *parallel_lookahead* the 96 actions are evaluated by a thread team at every step.
RtdpSettings PointSettings(RtdpUpdate update, bool parallel_lookahead = false) {
  RtdpSettings s;
  s.seed = 5;
  s.trials_per_cycle = parallel_lookahead ? 20 : 60;
  s.update = update;
  s.backprop.learning_rate = 0.2;
  s.backprop.momentum = 0.5;
  s.rprop_epochs = 20;
  s.reset_rprop_each_cycle = false;
  s.epsilon = 0.1;
  s.lookahead.min_parallel_candidates = parallel_lookahead ? 64 : 1 << 30;
  s.pretrain_epochs = 10;
  s.pretrain_states = 200;
  return s;
}

// Runs *cycles* cycles with *threads* OpenMP threads and returns the nets.
std::vector<Net> TrainPoint(RtdpUpdate update, int threads, int cycles) {
  const PointNav mdp;
  const ScopedThreads scoped(threads);
  // Online RTDP is parallel inside the lookahead only; cycle-batch runs trials in parallel.
  Rtdp<PointNav> rtdp(&mdp, mdp.MakeNets(2), PointSettings(update, update == RtdpUpdate::kOnline));
  for (int c = 0; c < cycles; ++c) rtdp.RunCycle();
  return rtdp.nets();
}

void ExpectIdenticalWeights(const std::vector<Net>& a, const std::vector<Net>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].num_params(), b[k].num_params());
    for (int i = 0; i < a[k].num_params(); ++i) {
      ASSERT_EQ(a[k].params()[i], b[k].params()[i]) << "net " << k << " weight " << i;
    }
  }
}

TEST(Rtdp, OnlineIsBitIdenticalForOneAndTwoThreads) {
  const std::vector<Net> one = TrainPoint(RtdpUpdate::kOnline, 1, 2);
  const std::vector<Net> two = TrainPoint(RtdpUpdate::kOnline, 2, 2);
  ExpectIdenticalWeights(one, two);
  // Training changed the weights at all.
  EXPECT_FALSE(one[0] == PointNav().MakeNets(2)[0]);
}

TEST(Rtdp, CycleBatchIsBitIdenticalForOneTwoAndThreeThreads) {
  const std::vector<Net> one = TrainPoint(RtdpUpdate::kCycleBatch, 1, 2);
  ExpectIdenticalWeights(one, TrainPoint(RtdpUpdate::kCycleBatch, 2, 2));
  ExpectIdenticalWeights(one, TrainPoint(RtdpUpdate::kCycleBatch, 3, 2));
  EXPECT_FALSE(one[1] == PointNav().MakeNets(2)[1]);
}

void CheckResume(RtdpUpdate update) {
  const PointNav mdp;
  const RtdpSettings s = PointSettings(update);
  Rtdp<PointNav> straight(&mdp, mdp.MakeNets(2), s);
  for (int c = 0; c < 4; ++c) straight.RunCycle();

  const std::string path = TempPath(update == RtdpUpdate::kOnline ? "online.ckpt" : "batch.ckpt");
  {
    Rtdp<PointNav> first(&mdp, mdp.MakeNets(2), s);
    for (int c = 0; c < 2; ++c) first.RunCycle();
    first.SaveCheckpointFile(path, 0xABCD, {{"note", "half way"}});
  }
  // A new trainer, started from other weights, resumes from the file.
  Rtdp<PointNav> resumed(&mdp, mdp.MakeNets(77), s);
  const TrainerCheckpoint loaded = resumed.LoadCheckpointFile(path);
  EXPECT_EQ(loaded.params_hash, 0xABCDu);
  EXPECT_EQ(loaded.metadata.at(0).second, "half way");
  EXPECT_EQ(resumed.cycle(), 2);
  for (int c = 0; c < 2; ++c) resumed.RunCycle();
  ExpectIdenticalWeights(straight.nets(), resumed.nets());
  EXPECT_EQ(straight.updates(), resumed.updates());
  EXPECT_EQ(straight.steps(), resumed.steps());
  EXPECT_EQ(straight.model_calls(), resumed.model_calls());
  EXPECT_EQ(straight.cycle(), resumed.cycle());
  std::filesystem::remove(path);
}

TEST(Rtdp, OnlineResumesBitIdenticallyFromACheckpoint) { CheckResume(RtdpUpdate::kOnline); }
TEST(Rtdp, CycleBatchResumesBitIdenticallyFromACheckpoint) { CheckResume(RtdpUpdate::kCycleBatch); }

TEST(Rtdp, OptimizerStateMattersForResuming) {
  // Restoring only the nets (dropping momentum / Rprop state) would not reproduce the run: this
  // guards the checkpoint test against a trainer whose optimiser state happened not to matter.
  const PointNav mdp;
  const RtdpSettings s = PointSettings(RtdpUpdate::kCycleBatch);
  Rtdp<PointNav> straight(&mdp, mdp.MakeNets(2), s);
  for (int c = 0; c < 3; ++c) straight.RunCycle();
  Rtdp<PointNav> first(&mdp, mdp.MakeNets(2), s);
  for (int c = 0; c < 2; ++c) first.RunCycle();
  TrainerCheckpoint checkpoint = first.MakeCheckpoint();
  Rtdp<PointNav> fresh(&mdp, mdp.MakeNets(2), s);
  TrainerCheckpoint fresh_state = fresh.MakeCheckpoint();
  // Counters: 2 cycles done, pre-training done; optimiser state: fresh.
  ByteWriter w;
  w.I64(2);
  w.I64(first.updates());
  w.I64(first.trials());
  w.I64(first.steps());
  w.I64(first.model_calls());
  w.U8(1);
  const std::string fresh_optimizers = fresh_state.state.substr(5 * 8 + 1);
  checkpoint.state = w.bytes() + fresh_optimizers;
  fresh.RestoreCheckpoint(checkpoint);
  fresh.RunCycle();
  bool any_difference = false;
  for (size_t k = 0; k < straight.nets().size(); ++k) {
    any_difference |= !(straight.nets()[k] == fresh.nets()[k]);
  }
  EXPECT_TRUE(any_difference);
}

TEST(Rtdp, RestoreRefusesOtherSettingsAndBrokenFilesAndChangesNothing) {
  const PointNav mdp;
  RtdpSettings s = PointSettings(RtdpUpdate::kOnline);
  s.pretrain_epochs = 0;
  Rtdp<PointNav> a(&mdp, mdp.MakeNets(2), s);
  a.RunCycle();
  const std::string path = TempPath("refuse.ckpt");
  a.SaveCheckpointFile(path);
  RtdpSettings other = s;
  other.seed = 6;
  Rtdp<PointNav> b(&mdp, mdp.MakeNets(3), other);
  const std::vector<Net> before = b.nets();
  EXPECT_THROW(b.LoadCheckpointFile(path), FileError);
  ExpectIdenticalWeights(before, b.nets());
  EXPECT_EQ(b.cycle(), 0);
  // A truncated checkpoint file.
  const std::string bytes = ReadFileBytes(path);
  WriteFileAtomic(path, bytes.substr(0, bytes.size() / 2));
  Rtdp<PointNav> c(&mdp, mdp.MakeNets(3), s);
  EXPECT_THROW(c.LoadCheckpointFile(path), FileError);
  EXPECT_EQ(c.cycle(), 0);
  ExpectIdenticalWeights(before, c.nets());
  // A checkpoint whose trainer state blob is cut short (valid container).
  TrainerCheckpoint broken = a.MakeCheckpoint();
  broken.state.resize(broken.state.size() - 3);
  EXPECT_THROW(c.RestoreCheckpoint(broken), FileError);
  EXPECT_EQ(c.cycle(), 0);
  ExpectIdenticalWeights(before, c.nets());
  std::filesystem::remove(path);
}

TEST(Rtdp, OptimisticPretrainingFitsTheStepCost) {
  const ScopedThreads threads(1);
  const PointNav mdp;
  RtdpSettings s;
  s.pretrain_epochs = 200;
  s.pretrain_states = 400;
  Rtdp<PointNav> rtdp(&mdp, mdp.MakeNets(4), s);
  rtdp.PretrainIfNeeded();
  Lookahead<PointNav> look(&mdp, LookaheadSettings{});
  double worst = 0.0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const PointNav::State st = mdp.Reset(DeriveSeed(99, seed));
    if (mdp.Classify(st) != Terminal::kNone) continue;
    worst = std::max(worst, std::abs(look.Value(rtdp.nets(), st) - mdp.StepCost()));
  }
  EXPECT_LT(worst, 0.005);
  EXPECT_EQ(rtdp.updates(), 0);  // pre-training is not counted as updates
  // Only once.
  const std::vector<Net> after = rtdp.nets();
  rtdp.PretrainIfNeeded();
  ExpectIdenticalWeights(after, rtdp.nets());
}

// The corridor with a start sampler that gives up (as the moves' samplers do at hopeless
// parameters): a throw inside the trials' parallel loop used to end the program (std::terminate);
// it is rethrown after the loop, the same for any thread count.
class GivingUpCorridor : public Corridor {
 public:
  State Reset(uint64_t seed) const {
    throw std::runtime_error("no start state for seed " + std::to_string(seed % 1000));
  }
};

TEST(Rtdp, AStartSamplerThatGivesUpIsRethrownFromAParallelCycle) {
  const GivingUpCorridor mdp;
  for (int threads : {1, 2, 3}) {
    ScopedThreads scoped(threads);
    RtdpSettings s;
    s.update = RtdpUpdate::kCycleBatch;
    s.trials_per_cycle = 8;
    Rtdp<GivingUpCorridor> rtdp(&mdp, mdp.MakeNets(1), s);
    std::string first;
    try {
      rtdp.RunCycle();
      ADD_FAILURE() << "no error with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      first = e.what();
    }
    // The error of the lowest trial, whatever the threads.
    const uint64_t seed0 = DeriveSeed(s.seed, 0, 0);
    EXPECT_EQ(first, "no start state for seed " + std::to_string(seed0 % 1000)) << threads;
  }
}

}  // namespace
}  // namespace stormer::rl
