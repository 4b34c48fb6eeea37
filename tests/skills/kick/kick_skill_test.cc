// Tests of skills/kick/kick_skill.cc: the frame change and the shipped nets driving real kicks in
// arbitrary directions.
#include "skills/kick/kick_skill.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "libsim/step.h"
#include "skills/common/skill_nets.h"
#include "skills/kick/kick_def.h"
#include "skills/kick/kick_policy.h"

// A counting global allocator (every form, so that sanitizers see matching pairs).
namespace {
std::atomic<long> g_allocations{0};
void* Allocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace
void* operator new(std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return Allocate(size); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace stormer::skills {
namespace {

long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

KickSkill& Skill() {
  static KickSkill skill = KickSkill::Load(sim::Params{}, "v19", sim::DataDir() + "/nets");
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
  // The 2.5 class covers 2.3.
  const std::vector<rl::Net> nets =
      LoadSkillNetFile(sim::DataDir() + "/nets/kick-2.5-v19.net", p, "kick-2.5").nets;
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
  KickSkill skill(sim::Params{}, none);
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {0, 0}, 0);
  w.ball.pos = {0.5, 0};
  EXPECT_THROW(skill.Command(w, 0, 0.0, 2.0), std::invalid_argument);
  EXPECT_FALSE(skill.HasClass(1));
}

TEST(KickSkillTest, CommandAndValueAllocateNothingAfterTheFirstCall) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {3, 4}, sim::Deg2Rad(10));
  w.ball.pos = {3.6, 4.2};
  Skill().Command(w, 0, 1.0, 2.5);  // warm up the buffers
  Skill().Value(w, 0, 1.0, 2.5);
  const long before = AllocationCount();
  for (int i = 0; i < 20; ++i) {
    Skill().Command(w, 0, 1.0 + 0.01 * i, 2.1 + 0.02 * i);  // all in the 2.5 class
    Skill().Value(w, 0, 1.0 + 0.01 * i, 2.1 + 0.02 * i);
  }
  EXPECT_EQ(AllocationCount() - before, 0);
}

TEST(KickSkillTest, ValueIsTheNetsCostToGo) {
  const sim::Params p;
  sim::WorldState w = sim::MakeWorld(p, 1);
  w.AddPlayer(p, sim::Side::kLeft, 1, {0, 0}, 0.0);
  w.ball.pos = {0.6, 0.1};
  const double v = Skill().Value(w, 0, 0.5, 2.5);
  EXPECT_GT(v, 0.0);
  EXPECT_LT(v, 1.0);
  // The ball out of reach: S- costs 1.
  w.ball.pos = {5.0, 0.0};
  EXPECT_EQ(Skill().Value(w, 0, 0.5, 2.5), 1.0);
}

}  // namespace
}  // namespace stormer::skills
