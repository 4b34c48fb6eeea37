// Tests of librl/mdp_check.h: the toy MDPs conform, and broken MDPs are caught.
#include "librl/mdp_check.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "tests/librl/toy_mdps.h"

namespace stormer::rl {
namespace {

TEST(CheckMdp, ToyMdpsConform) {
  EXPECT_TRUE(CheckMdp(testing::Corridor()).empty());
  testing::Corridor::Options o;
  o.success_prob = 0.7;
  o.num_nets = 3;
  EXPECT_TRUE(CheckMdp(testing::Corridor(o)).empty());
  const std::vector<std::string> problems = CheckMdp(testing::PointNav());
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// Reset depends on a hidden counter; Step ignores the rng and uses a hidden counter instead.
class BrokenMdp : public testing::Corridor {
 public:
  State Reset(uint64_t seed) const { return State{static_cast<int>((seed + calls_++) % 5)}; }
  void Step(const State& s, int a, Rng*, State* out) const {
    out->pos = s.pos + ((calls_++ % 2 == 0) ? a - 1 : 0);
  }

 private:
  mutable std::atomic<int> calls_{0};
};

// Features that are not finite, and a net index out of range.
class BadFeatures : public testing::Corridor {
 public:
  void Features(const State&, double* out) const { out[0] = 0.0 / zero_; }
  int NetIndex(const State&) const { return 5; }

 private:
  double zero_ = 0.0;
};

bool Mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(CheckMdp, DetectsBrokenMdps) {
  const std::vector<std::string> broken = CheckMdp(BrokenMdp());
  EXPECT_TRUE(Mentions(broken, "Reset(seed) is not deterministic"));
  EXPECT_TRUE(Mentions(broken, "not a function of the rng state"));
  const std::vector<std::string> bad = CheckMdp(BadFeatures());
  EXPECT_TRUE(Mentions(bad, "not finite"));
  EXPECT_TRUE(Mentions(bad, "NetIndex 5 out of range"));
}

}  // namespace
}  // namespace stormer::rl
