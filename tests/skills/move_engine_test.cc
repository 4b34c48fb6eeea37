// skills/common/move_engine.h: a move's episode through an engine is the episode Apply plays. A
// test engine that steps each cycle in libsim with RunMoveEpisode's noise draws (one per cycle,
// from the episode's seed) must give the same outcome and cycle count in every episode,
// noise on, for a one-player move (intercept, kick) and a two-player one (hold-ball: the
// chaser's command comes from the move's cycle).
#include "skills/common/move_engine.h"

#include <gtest/gtest.h>

#include "librl/eval.h"
#include "librl/rng.h"
#include "libsim/params.h"
#include "skills/hold_ball/hold_ball_baseline.h"
#include "skills/hold_ball/hold_ball_mdp.h"
#include "skills/intercept/intercept_baseline.h"
#include "skills/intercept/intercept_mdp.h"
#include "skills/kick/kick_def.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_policy.h"

namespace stormer::skills {
namespace {

// libsim as an engine, drawing the noise as RunMoveEpisode does.
class LibsimEngine : public MoveEngine {
 public:
  LibsimEngine(const sim::Params& params, uint64_t seed) : params_(params), noise_(seed) {}
  void Begin(const MoveCycle&) override { ++begins_; }
  void Step(const MoveCycle& cycle, sim::WorldState* after, sim::StepEvents* events) override {
    sim::WorldState& w =
        MoveScratchWorld(*cycle.player, cycle.second, cycle.ball, cycle.t, true, noise_.NextU64());
    *events = StepMoveWorld(
        params_, &w, std::span<const sim::Command>(cycle.commands.data(), cycle.num_commands),
        true);
    *after = w;
  }
  int begins_ = 0;

 private:
  const sim::Params& params_;
  rl::Rng noise_;
};

template <typename M, typename P>
void ExpectSameEpisodes(const M& mdp, P* policy) {
  int successes = 0;
  for (int i = 0; i < 30; ++i) {
    const auto start = rl::HeldOutStarts(mdp, 1, i + 1).back();
    const uint64_t seed = rl::HeldOutNoiseSeed(i);
    const MoveEpisode plain = RunMoveEpisode(mdp, policy, start, seed);
    LibsimEngine engine(mdp.params(), seed);
    const MoveEpisode through = RunMoveEpisodeWith(mdp, policy, start, &engine);
    EXPECT_EQ(through.success, plain.success) << "episode " << i;
    EXPECT_EQ(through.cycles, plain.cycles) << "episode " << i;
    EXPECT_EQ(engine.begins_, plain.cycles > 0 ? 1 : 0);
    successes += plain.success;
  }
  EXPECT_GT(successes, 0);
}

TEST(MoveEngine, AnEpisodeThroughAnEngineIsTheEpisodeApplyPlays) {
  const sim::Params params;
  const InterceptMdp intercept(params);
  InterceptBaselinePolicy chase(&intercept);
  ExpectSameEpisodes(intercept, &chase);
  const KickMdp kick(params, KickClassMdpSettings(2, KickEncoding::kK4));
  BaselineKickPolicy kick_baseline(&kick);
  ExpectSameEpisodes(kick, &kick_baseline);
  const HoldBallMdp hold(params, HoldBallMdpSettings());
  BaselineHoldBallPolicy hold_baseline(&hold);
  ExpectSameEpisodes(hold, &hold_baseline);
}

TEST(MoveEngine, LibsimAsAClientSeesItPlaysTheSameEpisodesButJudgesTheKickByItsObservedBall) {
  const sim::Params params;
  const std::vector<InterceptState> starts = rl::HeldOutStarts(InterceptMdp(params), 1, 30);
  const InterceptMdp intercept(params);
  const InterceptBaselinePolicy chase(&intercept);
  LibsimClientEngine client(params);
  // the intercept reads no step events: the client's view is libsim's, episode for episode
  const MoveEvalResult plain = EvaluateMovePolicy(intercept, chase, starts);
  const MoveEvalResult seen = EvaluateMovePolicyWith(intercept, chase, starts, &client);
  ASSERT_EQ(seen.episodes.size(), plain.episodes.size());
  for (size_t i = 0; i < plain.episodes.size(); ++i) {
    EXPECT_EQ(seen.episodes[i].success, plain.episodes[i].success) << i;
    EXPECT_EQ(seen.episodes[i].cycles, plain.episodes[i].cycles) << i;
  }
  // the kick's departure velocity is the observed one: the ball's motion noise is in it
  const KickMdp kick(params, KickClassMdpSettings(2, KickEncoding::kK4));
  const KickState s = rl::HeldOutStarts(kick, 1, 1).front();
  const sim::Command c = sim::Command::Kick(60.0, 0.0);
  const MoveCycle cycle = kick.Cycle(s, c);
  sim::WorldState& w = MoveScratchWorld(*cycle.player, nullptr, cycle.ball, cycle.t, true, 7);
  const sim::StepEvents truth = StepMoveWorld(
      params, &w, std::span<const sim::Command>(cycle.commands.data(), cycle.num_commands), true);
  const sim::StepEvents view = ClientViewEvents(params, cycle, w, true);
  EXPECT_EQ(view.kicks, truth.kicks);
  EXPECT_EQ(view.kicks, 1);
  EXPECT_NEAR((view.ball_vel_after_accel - w.ball.vel / params.ball_decay).R(), 0.0, 1e-15);
  EXPECT_GT((view.ball_vel_after_accel - truth.ball_vel_after_accel).R(), 1e-6);  // the noise
  EXPECT_EQ(ClientViewEvents(params, cycle, w, false).kicks, 0);                  // no kick flagged
}

}  // namespace
}  // namespace stormer::skills
