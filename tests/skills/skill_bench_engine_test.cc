// skills::BenchmarkMove with a second engine (EngineBench, as the server benchmark uses it): each
// policy's libsim row is followed by its engine row on the same starts; agree counts the episodes
// that end alike, and falls when the engine differs; a stop leaves a partial engine row; progress
// sees every episode. The engines here are libsim itself, noise-free, one of them broken.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "librl/eval.h"
#include "libsim/params.h"
#include "skills/common/move_engine.h"
#include "skills/common/skill_bench.h"
#include "skills/intercept/intercept_baseline.h"
#include "skills/intercept/intercept_mdp.h"

namespace stormer::skills {
namespace {

// libsim without noise as an engine; with `drop_every` > 0 the player's command of every
// drop_every-th cycle is lost (a broken engine).
class NoiseFreeEngine : public MoveEngine {
 public:
  NoiseFreeEngine(const sim::Params& params, int drop_every)
      : params_(params), drop_every_(drop_every) {}
  void Begin(const MoveCycle&) override {}
  void Step(const MoveCycle& cycle, sim::WorldState* after, sim::StepEvents* events) override {
    sim::WorldState& w =
        MoveScratchWorld(*cycle.player, cycle.second, cycle.ball, cycle.t, false, 0);
    std::array<sim::Command, 2> commands = cycle.commands;
    if (drop_every_ > 0 && ++steps_ % drop_every_ == 0) commands[0] = sim::Command();
    *events = StepMoveWorld(
        params_, &w, std::span<const sim::Command>(commands.data(), cycle.num_commands), false);
    *after = w;
  }

 private:
  const sim::Params& params_;
  int drop_every_;
  int steps_ = 0;
};

sim::Params NoiseFree() {
  sim::Params p = sim::LoadPreset("v19");
  p.ball_rand = 0.0;
  p.player_rand = 0.0;
  p.kick_rand = 0.0;
  return p;
}

TEST(SkillBenchEngine, EachLibsimRowIsFollowedByItsEngineRowAndAgreeCountsEqualEnds) {
  const sim::Params params = NoiseFree();
  const InterceptMdp mdp(params);
  const InterceptBaselinePolicy chase(&mdp);
  const std::vector<InterceptMdp::State> starts = rl::HeldOutStarts(mdp, 1, 40);
  NoiseFreeEngine engine(params, 0);
  EngineBench bench;
  bench.engine = &engine;
  bench.agree = true;
  int calls = 0, last_done = 0;
  bench.progress = [&](const std::string& row, int done, int total) {
    EXPECT_EQ(row, "intercept learned");
    EXPECT_EQ(total, 40);
    EXPECT_EQ(done, last_done + 1);
    last_done = done;
    ++calls;
  };
  // the baseline stands in for both policies, so the McNemar p of the pairs is 1
  const std::vector<SkillBenchRow> rows =
      BenchmarkMove<InterceptMdp>(mdp, "intercept", "v19", &chase, nullptr, starts, {}, "", &bench);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].engine, "libsim");
  EXPECT_FALSE(rows[0].agree.has_value());
  EXPECT_EQ(rows[1].engine, "rcssserver");
  EXPECT_EQ(rows[1].summary.n, 40);
  ASSERT_TRUE(rows[1].agree.has_value());
  EXPECT_EQ(*rows[1].agree, 40);
  EXPECT_EQ(rows[1].summary.successes, rows[0].summary.successes);
  EXPECT_EQ(rows[1].summary.mean_steps, rows[0].summary.mean_steps);
  EXPECT_TRUE(rows[1].episodes_per_s.has_value());
  EXPECT_EQ(calls, 40);
  const nlohmann::ordered_json j = report::RowJson(ResultRow(rows[1]));
  EXPECT_EQ(j["engine"], "rcssserver");
  EXPECT_EQ(j["agree"], 40);
  EXPECT_TRUE(j["agree"].is_number_integer());
  EXPECT_FALSE(report::RowJson(ResultRow(rows[0])).contains("agree"));

  // a broken engine: fewer agree, and rows without an engine have no engine columns
  NoiseFreeEngine broken(params, 3);
  bench.engine = &broken;
  bench.progress = {};
  const std::vector<SkillBenchRow> bad =
      BenchmarkMove<InterceptMdp>(mdp, "intercept", "v19", nullptr, &chase, starts, {}, "", &bench);
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[1].policy, "baseline");
  EXPECT_LT(*bad[1].agree, 40);
  const std::vector<SkillBenchRow> plain =
      BenchmarkMove<InterceptMdp>(mdp, "intercept", "v19", &chase, &chase, starts);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_TRUE(plain[0].engine.empty());
  EXPECT_FALSE(report::RowJson(ResultRow(plain[0])).contains("engine"));
}

TEST(SkillBenchEngine, AStopLeavesAPartialEngineRowAndNoLaterOne) {
  const sim::Params params = NoiseFree();
  const InterceptMdp mdp(params);
  const InterceptBaselinePolicy chase(&mdp);
  const std::vector<InterceptMdp::State> starts = rl::HeldOutStarts(mdp, 1, 30);
  NoiseFreeEngine engine(params, 0);
  std::atomic<bool> stop{false};
  EngineBench bench;
  bench.engine = &engine;
  bench.stop = &stop;
  bench.progress = [&](const std::string&, int done, int) {
    if (done == 7) stop = true;
  };
  const std::vector<SkillBenchRow> rows =
      BenchmarkMove<InterceptMdp>(mdp, "intercept", "v19", &chase, &chase, starts, {}, "", &bench);
  // learned: libsim (30) and the engine's partial row (7); baseline: libsim only
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].summary.n, 30);
  EXPECT_EQ(rows[1].engine, "rcssserver");
  EXPECT_EQ(rows[1].summary.n, 7);
  EXPECT_FALSE(rows[1].p_mcnemar.has_value());
  EXPECT_FALSE(rows[1].agree.has_value());
  EXPECT_EQ(rows[2].engine, "libsim");
  EXPECT_EQ(rows[2].policy, "baseline");
  EXPECT_EQ(rows[2].summary.n, 30);
}

}  // namespace
}  // namespace stormer::skills
