// Tests of skills/kick/kick_skill.cc: the frame change and the shipped nets driving real kicks in
// arbitrary directions.
#include "skills/kick/kick_skill.h"

#include <gtest/gtest.h>

#include <cmath>

#include "libsim/step.h"
#include "skills/kick/kick_bench.h"
#include "skills/kick/kick_policy.h"

namespace stormer::skills {
namespace {

const KickSkill& Skill() {
  static const KickSkill skill = KickSkill::Load(sim::Params{}, "v19", sim::DataDir() + "/nets");
  return skill;
}

TEST(KickSkillTest, TargetFrameIsARotationAboutThePlayer) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {10, 5}, sim::Deg2Rad(30));
  w.ball.pos = {10.5, 5.2};
  w.ball.vel = {0.1, -0.2};
  const double dir = sim::Deg2Rad(120);
  const KickState s = Skill().ToTargetFrame(w, 0, dir);
  EXPECT_NEAR(s.player.body, sim::Deg2Rad(-90), 1e-12);
  const sim::Vec2 rel = w.ball.pos - w.players[0].pos;
  EXPECT_NEAR(s.ball.pos.R(), rel.R(), 1e-12);
  EXPECT_NEAR(sim::NormalizeAngle(s.ball.pos.Th() + dir - rel.Th()), 0.0, 1e-12);
  EXPECT_NEAR(s.ball.vel.R(), w.ball.vel.R(), 1e-12);
}

TEST(KickSkillTest, CommandEqualsTheLearnedPolicyInTheTargetFrame) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {-20, 3}, sim::Deg2Rad(-60));
  w.ball.pos = {-19.4, 3.3};
  const sim::Command c = Skill().Command(w, 0, sim::Deg2Rad(45), 2.3);
  KickMdpSettings settings;
  settings.target_speed = 2.3;
  const KickMdp mdp(p, settings);
  KickMdpSettings class_settings;
  class_settings.target_speed = 2.5;  // the 2.5 class covers 2.3
  const std::vector<rl::Net> nets =
      LoadKickNets(sim::DataDir() + "/nets/kick-2.5-v19.net", p, 2, &class_settings.encoding);
  LearnedKickPolicy policy(&mdp, nets);
  const sim::Command expected = policy.Act(Skill().ToTargetFrame(w, 0, sim::Deg2Rad(45)));
  EXPECT_EQ(FormatCommand(c), FormatCommand(expected));
}

TEST(KickSkillTest, ShippedNetsKickInAnyDirectionNoiseOff) {
  sim::Params p;
  int successes = 0, trials = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    rl::Rng rng(seed, 5);
    sim::WorldState w = sim::MakeWorld(p, seed);
    const double body = rng.Uniform(-sim::kPi, sim::kPi);
    w.AddPlayer(p, sim::Side::kLeft, 1, {rng.Uniform(-30, 30), rng.Uniform(-20, 20)}, body);
    w.ball.pos = w.players[0].pos + sim::Vec2::Polar(rng.Uniform(0.45, 0.9), rng.Uniform(-3, 3));
    const double dir = rng.Uniform(-sim::kPi, sim::kPi);
    const double speed = seed % 2 ? 1.0 : 2.0;
    ++trials;
    for (int t = 0; t < 20; ++t) {
      const sim::Command c = Skill().Command(w, 0, dir, speed);
      const sim::StepEvents ev = sim::Step(p, &w, std::span<const sim::Command>(&c, 1),
                                           {.noise = false, .referee = false});
      const sim::Vec2 u = ev.ball_vel_after_accel;
      if (ev.kicks > 0 && std::fabs(u.R() - speed) <= 0.1 &&
          std::fabs(sim::NormalizeAngle(u.Th() - dir)) <= sim::Deg2Rad(5)) {
        ++successes;
        break;
      }
      if (!sim::Kickable(p, w, 0)) break;
    }
  }
  EXPECT_GE(successes, trials - 1) << successes << " of " << trials;
}

TEST(KickSkillTest, MissingClassIsAnError) {
  std::array<std::vector<rl::Net>, kNumKickSpeedClasses> none;
  const KickSkill skill(sim::Params{}, none);
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {0, 0}, 0);
  w.ball.pos = {0.5, 0};
  EXPECT_THROW(skill.Command(w, 0, 0.0, 2.0), std::invalid_argument);
  EXPECT_FALSE(skill.HasClass(1));
}

}  // namespace
}  // namespace stormer::skills
