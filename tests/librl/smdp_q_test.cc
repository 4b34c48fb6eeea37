// Tests of librl/smdp_q.h: Q-net construction; greedy and epsilon-greedy choice with legal-action
// masks, ties and the coordination rule; SMDP targets; the online (plain and optimistic) update
// against a hand-computed gradient step; independent learners in the cooperative matrix games of
// Claus & Boutilier / Lauer & Riedmiller (climbing and penalty game); NFQ on a small SMDP chain
// with known values (plain and optimistic); bit-identical NFQ for 1 and 3 OpenMP threads; exact
// save / load round trips and refusal of truncated or malformed data.
#include "librl/smdp_q.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/librl/alloc_counter.h"
#include "tests/librl/toy_mdps.h"

namespace stormer::rl {
namespace {

using testing::ScopedThreads;

// ---------------------------------------------------------------------------------------------
// Test feature maps

// Three actions whose nets see the single input 1; obs[a] > 0 makes action a legal, so the
// observation is a legal-action mask and each Q_a is a constant set through its net's bias.
class MaskMap : public QFeatureMap {
 public:
  int NumActions() const override { return 3; }
  int ObservationSize() const override { return 3; }
  int NumInputs(int /*action*/) const override { return 1; }
  std::vector<std::string> FeatureNames(int /*action*/) const override { return {"one"}; }
  bool Legal(const Eigen::VectorXd& obs, int action) const override { return obs[action] > 0.0; }
  void Features(const Eigen::VectorXd& /*obs*/, int /*action*/,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = 1.0;
  }
};

// A one-state matrix game: the observation is one number, every net sees it, 3 actions, all
// legal.
class OneStateMap : public QFeatureMap {
 public:
  int NumActions() const override { return 3; }
  int ObservationSize() const override { return 1; }
  int NumInputs(int /*action*/) const override { return 1; }
  std::vector<std::string> FeatureNames(int /*action*/) const override { return {"x"}; }
  bool Legal(const Eigen::VectorXd& /*obs*/, int /*action*/) const override { return true; }
  void Features(const Eigen::VectorXd& obs, int /*action*/,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = obs[0];
  }
};

// An SMDP chain of cells 0 .. kLength-1 (obs = [cell]): action 0 advances one cell at cost 0.1,
// action 1 jumps two cells at cost 0.25 (illegal in the last cell), action 2 fails at once.
// Reaching kLength or beyond is the goal. Optimal: always advance, V(p) = 0.1 (kLength - p).
class ChainMap : public QFeatureMap {
 public:
  static constexpr int kLength = 5;
  int NumActions() const override { return 3; }
  int ObservationSize() const override { return 1; }
  int NumInputs(int /*action*/) const override { return 1; }
  std::vector<std::string> FeatureNames(int /*action*/) const override { return {"cell"}; }
  bool Legal(const Eigen::VectorXd& obs, int action) const override {
    return action != 1 || obs[0] < kLength - 1;
  }
  void Features(const Eigen::VectorXd& obs, int /*action*/,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = obs[0] / (kLength - 1);
  }

  // Every legal (cell, action) transition once, cell by cell.
  static std::vector<SmdpTransition> AllTransitions() {
    std::vector<SmdpTransition> ts;
    const ChainMap map;
    for (int p = 0; p < kLength; ++p) {
      const Eigen::VectorXd obs = Eigen::VectorXd::Constant(1, p);
      for (int a = 0; a < 3; ++a) {
        if (!map.Legal(obs, a)) continue;
        SmdpTransition t;
        t.obs = obs;
        t.action = a;
        if (a == 2) {
          t.outcome = SmdpOutcome::kFailure;
        } else {
          const int next = p + (a == 0 ? 1 : 2);
          t.cost = a == 0 ? 0.1 : 0.25;
          t.outcome = next >= kLength ? SmdpOutcome::kGoal : SmdpOutcome::kContinue;
          if (next < kLength) t.next_obs = Eigen::VectorXd::Constant(1, next);
        }
        ts.push_back(t);
      }
    }
    return ts;
  }
  // Optimal Q of advancing (a = 0) and jumping (a = 1) from cell p.
  static double OptimalQ(int p, int a) {
    const double v_next = 0.1 * std::max(0, kLength - p - (a == 0 ? 1 : 2));
    return (a == 0 ? 0.1 : 0.25) + v_next;
  }
};

// Random observations of size 6; action a's net has 3 + a inputs (so the nets' topologies
// differ), action 3 is legal only when obs[0] > 0.
class RandomMap : public QFeatureMap {
 public:
  int NumActions() const override { return 4; }
  int ObservationSize() const override { return 6; }
  int NumInputs(int action) const override { return 3 + action; }
  std::vector<std::string> FeatureNames(int action) const override {
    return std::vector<std::string>(static_cast<size_t>(NumInputs(action)), "f");
  }
  bool Legal(const Eigen::VectorXd& obs, int action) const override {
    return action != 3 || obs[0] > 0.0;
  }
  void Features(const Eigen::VectorXd& obs, int action,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    for (int i = 0; i < NumInputs(action); ++i) {
      out[i] = obs[(i + action) % 6] * (1.0 + 0.25 * action) - 0.1 * i;
    }
  }

  // n random transitions: 60 % continue, 20 % goal, 20 % failure.
  static std::vector<SmdpTransition> Transitions(int n, uint64_t seed) {
    Rng rng(seed);
    const RandomMap map;
    std::vector<SmdpTransition> ts(static_cast<size_t>(n));
    for (SmdpTransition& t : ts) {
      t.obs.resize(6);
      for (int i = 0; i < 6; ++i) t.obs[i] = rng.Uniform(-1.0, 1.0);
      do {
        t.action = rng.UniformInt(4);
      } while (!map.Legal(t.obs, t.action));
      t.cost = rng.Uniform(0.0, 0.2);
      const double u = rng.Uniform();
      t.outcome =
          u < 0.6 ? SmdpOutcome::kContinue : (u < 0.8 ? SmdpOutcome::kGoal : SmdpOutcome::kFailure);
      if (t.outcome == SmdpOutcome::kContinue) {
        t.next_obs.resize(6);
        for (int i = 0; i < 6; ++i) t.next_obs[i] = rng.Uniform(-1.0, 1.0);
      }
    }
    return ts;
  }
};

// Nets of `map` (one input each) with zero weights and the biases that make Q_a = q[a] (up to
// the logistic's rounding; equal q give bit-equal Q).
QNets ConstantQ(const QFeatureMap* map, const std::vector<double>& q) {
  std::vector<Net> nets;
  for (double v : q) {
    Net net = Net::Mlp(1, {}, 1, Activation::kTanh, Activation::kLogistic);
    net.mutable_bias(0)[0] = std::log(v / (1.0 - v));
    nets.push_back(net);
  }
  return QNets(map, nets);
}

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

bool SameTransition(const SmdpTransition& a, const SmdpTransition& b) {
  return a.obs.size() == b.obs.size() && a.obs == b.obs && a.action == b.action &&
         a.cost == b.cost && a.outcome == b.outcome && a.next_obs.size() == b.next_obs.size() &&
         a.next_obs == b.next_obs;
}

bool SameNets(const QNets& a, const QNets& b) {
  if (a.num_actions() != b.num_actions()) return false;
  for (int k = 0; k < a.num_actions(); ++k) {
    if (!(a.nets()[k] == b.nets()[k])) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// QNets

TEST(QNets, MakeBuildsOneLogisticNetPerActionInDrawOrder) {
  const RandomMap map;
  Rng rng(7);
  const QNets nets = QNets::Make(&map, {5, 4}, 0.3, &rng);
  ASSERT_EQ(nets.num_actions(), 4);
  EXPECT_EQ(nets.map(), &map);
  Rng expected_rng(7);
  for (int a = 0; a < 4; ++a) {
    const Net& net = nets.nets()[a];
    EXPECT_EQ(net.sizes(), (std::vector<int>{3 + a, 5, 4, 1}));
    EXPECT_EQ(net.activations(), (std::vector<Activation>{Activation::kTanh, Activation::kTanh,
                                                          Activation::kLogistic}));
    EXPECT_LE(net.params().cwiseAbs().maxCoeff(), 0.3);
    EXPECT_TRUE((net.input_scale_pos().array() == 1.0).all());
    EXPECT_TRUE((net.input_scale_neg().array() == 1.0).all());
    // Action by action, in flat order, from the same generator.
    Net manual = Net::Mlp(3 + a, {5, 4}, 1, Activation::kTanh, Activation::kLogistic);
    manual.InitUniform(0.3, &expected_rng);
    EXPECT_TRUE(net == manual) << "action " << a;
  }
  // No hidden layer: {inputs, 1}.
  const OneStateMap one;
  EXPECT_EQ(QNets::Make(&one, {}, 0.5, &rng).nets()[0].sizes(), (std::vector<int>{1, 1}));
}

TEST(QNets, ConstructorChecksNetsAgainstTheMap) {
  const RandomMap map;
  Rng rng(1);
  std::vector<Net> good = QNets::Make(&map, {2}, 0.5, &rng).nets();
  EXPECT_NO_THROW(QNets(&map, good));
  std::vector<Net> too_few(good.begin(), good.end() - 1);
  EXPECT_THROW(QNets(&map, too_few), std::invalid_argument);
  std::vector<Net> too_many = good;
  too_many.push_back(good[0]);
  EXPECT_THROW(QNets(&map, too_many), std::invalid_argument);
  std::vector<Net> wrong_inputs = good;
  wrong_inputs[2] = Net::Mlp(3, {2}, 1, Activation::kTanh, Activation::kLogistic);  // needs 5
  EXPECT_THROW(QNets(&map, wrong_inputs), std::invalid_argument);
  std::vector<Net> two_outputs = good;
  two_outputs[0] = Net::Mlp(3, {2}, 2, Activation::kTanh, Activation::kLogistic);
  EXPECT_THROW(QNets(&map, two_outputs), std::invalid_argument);
  EXPECT_THROW(QNets(nullptr, good), std::invalid_argument);
  EXPECT_THROW(QEvaluator(static_cast<const QNets*>(nullptr)), std::invalid_argument);
  const QNets empty;
  EXPECT_THROW(QEvaluator{&empty}, std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// QEvaluator

TEST(QEvaluator, GreedyMasksIllegalActionsAndBreaksTiesByLowestId) {
  const MaskMap map;
  const QNets nets = ConstantQ(&map, {0.3, 0.2, 0.4});
  QEvaluator ev(&nets);
  const Eigen::VectorXd all = Vec({1, 1, 1});
  double value = -1.0;
  EXPECT_EQ(ev.Greedy(all, &value), 1);
  EXPECT_EQ(value, ev.Q(all, 1));
  EXPECT_NEAR(value, 0.2, 1e-12);
  EXPECT_EQ(ev.MinQ(all), ev.Q(all, 1));
  // Action 1 illegal: the least legal one.
  const Eigen::VectorXd no1 = Vec({1, 0, 1});
  EXPECT_EQ(ev.Greedy(no1, &value), 0);
  EXPECT_EQ(value, ev.Q(no1, 0));
  EXPECT_EQ(ev.MinQ(no1), ev.Q(no1, 0));
  EXPECT_EQ(ev.Greedy(Vec({0, 0, 1})), 2);
  // Q of an illegal action can still be read.
  EXPECT_NEAR(ev.Q(no1, 1), 0.2, 1e-12);
  // Ties: the lowest id.
  const QNets tied = ConstantQ(&map, {0.3, 0.2, 0.2});
  QEvaluator ev_tied(&tied);
  EXPECT_EQ(ev_tied.Q(all, 1), ev_tied.Q(all, 2));
  EXPECT_EQ(ev_tied.Greedy(all), 1);
  EXPECT_EQ(ev_tied.Greedy(Vec({1, 0, 1})), 2);
  const QNets all_tied = ConstantQ(&map, {0.5, 0.5, 0.5});
  QEvaluator ev_all(&all_tied);
  EXPECT_EQ(ev_all.Greedy(all), 0);
  EXPECT_EQ(ev_all.Greedy(Vec({0, 1, 1})), 1);
  // Errors.
  EXPECT_THROW(ev.Greedy(Vec({0, 0, 0})), std::logic_error);
  EXPECT_THROW(ev.MinQ(Vec({0, 0, 0})), std::logic_error);
  EXPECT_THROW(ev.Q(all, 3), std::out_of_range);
  EXPECT_THROW(ev.Q(all, -1), std::out_of_range);
  EXPECT_THROW(ev.Q(Vec({1, 1}), 0), std::invalid_argument);
  EXPECT_THROW(ev.Greedy(Vec({1, 1, 1, 1})), std::invalid_argument);
}

TEST(QEvaluator, PreferredActionWithinToleranceIsKept) {
  const MaskMap map;
  const QNets nets = ConstantQ(&map, {0.3, 0.2, 0.204});
  QEvaluator ev(&nets);
  const Eigen::VectorXd all = Vec({1, 1, 1});
  double value = -1.0;
  EXPECT_EQ(ev.Greedy(all, &value, 2, 0.005), 2);  // 0.004 above the least
  EXPECT_EQ(value, ev.Q(all, 2));                  // the returned action's Q
  EXPECT_EQ(ev.Greedy(all, &value, 2, 0.003), 1);  // not within 0.003
  EXPECT_EQ(value, ev.Q(all, 1));
  EXPECT_EQ(ev.Greedy(all, nullptr, 2, 0.0), 1);
  EXPECT_EQ(ev.Greedy(all, nullptr, 0, 0.005), 1);           // 0.1 away
  EXPECT_EQ(ev.Greedy(all, nullptr, 0, 0.2), 0);             // within a wide tolerance
  EXPECT_EQ(ev.Greedy(all, nullptr, 1, 0.005), 1);           // preferred is the least anyway
  EXPECT_EQ(ev.Greedy(Vec({1, 1, 0}), nullptr, 2, 1.0), 1);  // illegal preferred: ignored
  EXPECT_EQ(ev.Greedy(all, nullptr, -1, 1.0), 1);            // none
  EXPECT_EQ(ev.Greedy(all, nullptr, 3, 1.0), 1);             // out of range: ignored
  // A tie with the least keeps the preferred action even at tolerance 0.
  const QNets tied = ConstantQ(&map, {0.3, 0.2, 0.2});
  QEvaluator ev_tied(&tied);
  EXPECT_EQ(ev_tied.Greedy(all, nullptr, 2, 0.0), 2);
  // MinQ ignores preferences: always the least.
  EXPECT_EQ(ev.MinQ(all), ev.Q(all, 1));
}

TEST(QEvaluator, EpsilonGreedyDrawsAsDocumented) {
  const MaskMap map;
  const QNets nets = ConstantQ(&map, {0.3, 0.2, 0.204});
  QEvaluator ev(&nets);
  const Eigen::VectorXd all = Vec({1, 1, 1});
  const Eigen::VectorXd no1 = Vec({1, 0, 1});
  Rng rng(42);
  // epsilon 0: greedy (with the preference rule), exactly one uniform draw.
  for (int i = 0; i < 100; ++i) {
    Rng expected = rng;
    expected.Uniform();
    EXPECT_EQ(ev.EpsilonGreedy(all, 0.0, &rng), 1);
    EXPECT_EQ(rng.state(), expected.state());
    expected.Uniform();
    EXPECT_EQ(ev.EpsilonGreedy(all, 0.0, &rng, 2, 0.005), 2);
    EXPECT_EQ(rng.state(), expected.state());
    expected.Uniform();
    EXPECT_EQ(ev.EpsilonGreedy(no1, 0.0, &rng), 2);
    EXPECT_EQ(rng.state(), expected.state());
  }
  // epsilon 1: a uniform, then UniformInt(number of legal actions) picks among the legal ones.
  std::vector<int> seen(3, 0);
  for (int i = 0; i < 600; ++i) {
    const Eigen::VectorXd& obs = i % 2 == 0 ? all : no1;
    Rng expected = rng;
    expected.Uniform();
    const int k = expected.UniformInt(i % 2 == 0 ? 3 : 2);
    const int a = ev.EpsilonGreedy(obs, 1.0, &rng, 1, 1.0);
    EXPECT_EQ(rng.state(), expected.state());
    EXPECT_EQ(a, i % 2 == 0 ? k : (k == 0 ? 0 : 2));
    EXPECT_TRUE(map.Legal(obs, a));
    ++seen[static_cast<size_t>(a)];
  }
  EXPECT_GT(seen[0], 100);
  EXPECT_GT(seen[1], 50);
  EXPECT_GT(seen[2], 100);
  // In between: explores in roughly epsilon of the calls.
  int explored = 0;
  for (int i = 0; i < 2000; ++i) explored += ev.EpsilonGreedy(all, 0.3, &rng) != 1 ? 1 : 0;
  EXPECT_NEAR(explored / 2000.0, 0.3 * 2.0 / 3.0, 0.04);
  EXPECT_THROW(ev.EpsilonGreedy(Vec({0, 0, 0}), 1.0, &rng), std::logic_error);
}

TEST(QEvaluator, AllocatesNothingAfterWarmUp) {
  const RandomMap map;
  Rng rng(3);
  const QNets nets = QNets::Make(&map, {8}, 0.5, &rng);
  QEvaluator ev(&nets);
  const std::vector<SmdpTransition> ts = RandomMap::Transitions(50, 9);
  double sum = 0.0;
  for (const SmdpTransition& t : ts) sum += ev.Target(t) + ev.Gradient(t.obs, t.action, 0.5)[0];
  const long before = AllocationCount();
  for (const SmdpTransition& t : ts) {
    sum += ev.Q(t.obs, t.action) + ev.MinQ(t.obs) + ev.Greedy(t.obs, nullptr, 3, 0.01);
    sum += ev.EpsilonGreedy(t.obs, 0.5, &rng) + ev.Target(t);
    sum += ev.Gradient(t.obs, t.action, 0.5)[0];
  }
  EXPECT_EQ(AllocationCount(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---------------------------------------------------------------------------------------------
// Targets

TEST(SmdpTarget, EachOutcomeAndClipping) {
  const MaskMap map;
  const QNets nets = ConstantQ(&map, {0.3, 0.05, 0.4});
  QEvaluator ev(&nets);
  SmdpTransition t;
  t.obs = Vec({1, 1, 1});
  t.outcome = SmdpOutcome::kGoal;
  t.cost = 0.3;
  EXPECT_EQ(ev.Target(t), 0.3);
  t.cost = 1.7;
  EXPECT_EQ(ev.Target(t), 1.0);  // clipped
  t.cost = -0.5;
  EXPECT_EQ(ev.Target(t), 0.0);  // clipped
  t.outcome = SmdpOutcome::kFailure;
  t.cost = 0.0;
  EXPECT_EQ(ev.Target(t), 1.0);
  t.cost = 0.2;
  EXPECT_EQ(ev.Target(t), 1.0);
  t.outcome = SmdpOutcome::kContinue;
  t.cost = 0.1;
  t.next_obs = Vec({1, 1, 1});
  EXPECT_EQ(ev.Target(t), std::clamp(0.1 + ev.Q(t.next_obs, 1), 0.0, 1.0));
  t.next_obs = Vec({1, 0, 1});  // the least Q is illegal there
  EXPECT_EQ(ev.Target(t), 0.1 + ev.Q(t.next_obs, 0));
  t.cost = 0.9;  // 0.9 + 0.3 clipped
  EXPECT_EQ(ev.Target(t), 1.0);
  t.next_obs.resize(0);
  EXPECT_THROW(ev.Target(t), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Online update

TEST(OnlineQUpdate, MovesQTowardsTheTarget) {
  const OneStateMap map;
  Rng rng(5);
  QNets nets = QNets::Make(&map, {4}, 0.5, &rng);
  QEvaluator ev(&nets);
  const Eigen::VectorXd obs = Vec({0.7});
  SmdpTransition t{obs, 1, 0.0, SmdpOutcome::kGoal, Eigen::VectorXd()};
  const OnlineQSettings plain{0.5, 0.5};
  for (double y : {0.05, 0.95}) {
    t.cost = y;
    double before = ev.Q(obs, 1);
    for (int i = 0; i < 1000; ++i) {
      EXPECT_EQ(OnlineQUpdate(plain, t, &nets, &ev), y);
      const double after = ev.Q(obs, 1);
      EXPECT_LT(std::abs(after - y), std::abs(before - y));
      before = after;
    }
    EXPECT_NEAR(before, y, 0.02);
  }
  // The other actions' nets are untouched.
  Rng rng2(5);
  const QNets fresh = QNets::Make(&map, {4}, 0.5, &rng2);
  EXPECT_TRUE(nets.nets()[0] == fresh.nets()[0]);
  EXPECT_TRUE(nets.nets()[2] == fresh.nets()[2]);
  // The evaluator must read the updated nets.
  QNets other = fresh;
  EXPECT_THROW(OnlineQUpdate(plain, t, &other, &ev), std::invalid_argument);
}

TEST(OnlineQUpdate, OptimisticRatesNeverRaiseQWithZeroUpRate) {
  const OneStateMap map;
  Rng rng(6);
  QNets nets = QNets::Make(&map, {4}, 0.5, &rng);
  QEvaluator ev(&nets);
  const Eigen::VectorXd obs = Vec({0.7});
  const OnlineQSettings optimistic{0.1, 0.0};
  const double q = ev.Q(obs, 0);
  // A higher target: nothing changes.
  const QNets before = nets;
  SmdpTransition up{obs, 0, q + 0.2, SmdpOutcome::kGoal, Eigen::VectorXd()};
  EXPECT_EQ(OnlineQUpdate(optimistic, up, &nets, &ev), q + 0.2);
  EXPECT_TRUE(SameNets(nets, before));
  // A failure (target 1) neither.
  const SmdpTransition fail{obs, 0, 0.0, SmdpOutcome::kFailure, Eigen::VectorXd()};
  EXPECT_EQ(OnlineQUpdate(optimistic, fail, &nets, &ev), 1.0);
  EXPECT_TRUE(SameNets(nets, before));
  // A lower one: Q decreases.
  SmdpTransition down{obs, 0, q - 0.2, SmdpOutcome::kGoal, Eigen::VectorXd()};
  OnlineQUpdate(optimistic, down, &nets, &ev);
  EXPECT_LT(ev.Q(obs, 0), q);
  // A kContinue target uses the nets before the step: cost + min_b Q_b(next).
  QEvaluator probe(&nets);
  SmdpTransition cont{obs, 2, 0.01, SmdpOutcome::kContinue, obs};
  const double expected = std::clamp(0.01 + probe.MinQ(obs), 0.0, 1.0);
  EXPECT_EQ(OnlineQUpdate(OnlineQSettings{}, cont, &nets, &ev), expected);
}

TEST(OnlineQUpdate, StepEqualsHandComputedGradientStep) {
  // Q = logistic(w x + b) with no hidden layer: dE/dw = (Q - y) Q (1 - Q) x, dE/db = (Q - y)
  // Q (1 - Q) for E = (Q - y)^2 / 2.
  const OneStateMap map;
  std::vector<Net> raw(3, Net::Mlp(1, {}, 1, Activation::kTanh, Activation::kLogistic));
  raw[1].mutable_weights(0)(0, 0) = 0.8;
  raw[1].mutable_bias(0)[0] = -0.3;
  QNets nets(&map, raw);
  QEvaluator ev(&nets);
  const double x = 0.7;
  const Eigen::VectorXd obs = Vec({x});
  const OnlineQSettings settings{0.25, 0.05};
  for (double y : {0.1, 0.9}) {
    const double w = nets.nets()[1].weights(0)(0, 0);
    const double b = nets.nets()[1].bias(0)[0];
    const double q = ev.Q(obs, 1);
    EXPECT_NEAR(q, 1.0 / (1.0 + std::exp(-(w * x + b))), 1e-14);
    const double delta = (q - y) * q * (1.0 - q);
    const double lr = y < q ? settings.lr_down : settings.lr_up;
    const SmdpTransition t{obs, 1, y, SmdpOutcome::kGoal, Eigen::VectorXd()};
    OnlineQUpdate(settings, t, &nets, &ev);
    EXPECT_NEAR(nets.nets()[1].weights(0)(0, 0), w - lr * delta * x, 1e-15);
    EXPECT_NEAR(nets.nets()[1].bias(0)[0], b - lr * delta, 1e-15);
    // The evaluator's gradient is the same dE/dw.
    const Eigen::VectorXd& g = ev.Gradient(obs, 1, y);
    const double q2 = ev.Q(obs, 1);
    EXPECT_NEAR(g[0], (q2 - y) * q2 * (1.0 - q2) * x, 1e-15);
    EXPECT_NEAR(g[1], (q2 - y) * q2 * (1.0 - q2), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Cooperative matrix games with independent learners (METHODS.md §4; Claus & Boutilier 1998,
// Lauer & Riedmiller 2000). Each play is a one-step episode ending in kGoal whose cost both
// agents receive; neither sees the other's action. The nets have no hidden layer (one input 1,
// so Q_a = logistic(w_a + b_a)); the large step size 4 makes up for the logistic's derivative
// Q (1 - Q) <= 1/4 (the logit moves by 2 lr (y - Q) Q (1 - Q) per update).

// Climbing game payoffs (row: agent 0's action, column: agent 1's); optimum (0, 0) = 11.
constexpr double kClimbing[3][3] = {{11, -30, 0}, {-30, 7, 6}, {0, 0, 5}};
// Penalty game with k = 100: optima (0, 0) and (2, 2) = 10, miscoordination -100.
constexpr double kPenalty[3][3] = {{10, 0, -100}, {0, 2, 0}, {-100, 0, 10}};

struct GameProtocol {
  int plays = 3000;         // learning plays, epsilon-greedy
  double epsilon = 0.2;     // exploration while learning
  OnlineQSettings rates;    // both agents
  double tolerance = -1.0;  // >= 0: coordination rule (keep the last greedy move within this)
};

struct JointAction {
  int a0 = -1;
  int a1 = -1;
};

// Plays a game of the given per-joint-action costs with two independent learners, then returns
// their greedy joint action (with the coordination rule if enabled). The preferred move of an
// agent is its last greedy choice, re-evaluated after each of its updates (the policy pi_i(s)
// of METHODS.md §4); exploratory moves do not change it.
JointAction PlayGame(const double (&cost)[3][3], const GameProtocol& protocol, uint64_t seed) {
  const OneStateMap map;
  Rng init(seed, 1);
  QNets nets0 = QNets::Make(&map, {}, 0.5, &init);
  QNets nets1 = QNets::Make(&map, {}, 0.5, &init);
  QNets* nets[2] = {&nets0, &nets1};
  QEvaluator ev0(&nets0);
  QEvaluator ev1(&nets1);
  QEvaluator* ev[2] = {&ev0, &ev1};
  Rng rng0(seed, 2);
  Rng rng1(seed, 3);
  Rng* rng[2] = {&rng0, &rng1};
  const bool coordinate = protocol.tolerance >= 0.0;
  const double tol = coordinate ? protocol.tolerance : 0.0;
  int preferred[2] = {-1, -1};
  const Eigen::VectorXd obs = Vec({1.0});
  for (int play = 0; play < protocol.plays; ++play) {
    int a[2];
    for (int i = 0; i < 2; ++i) {
      a[i] = ev[i]->EpsilonGreedy(obs, protocol.epsilon, rng[i], preferred[i], tol);
    }
    const double c = cost[a[0]][a[1]];
    for (int i = 0; i < 2; ++i) {
      const SmdpTransition t{obs, a[i], c, SmdpOutcome::kGoal, Eigen::VectorXd()};
      OnlineQUpdate(protocol.rates, t, nets[i], ev[i]);
      if (coordinate) preferred[i] = ev[i]->Greedy(obs, nullptr, preferred[i], tol);
    }
  }
  return {ev0.Greedy(obs, nullptr, preferred[0], tol), ev1.Greedy(obs, nullptr, preferred[1], tol)};
}

// Costs in [0, 1] from payoffs: c = offset + scale (best - payoff) / (best - worst).
void PayoffsToCosts(const double (&payoff)[3][3], double offset, double scale,
                    double (&cost)[3][3]) {
  double best = payoff[0][0];
  double worst = payoff[0][0];
  for (const auto& row : payoff) {
    for (double p : row) {
      best = std::max(best, p);
      worst = std::min(worst, p);
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      cost[i][j] = offset + scale * (best - payoff[i][j]) / (best - worst);
  }
}

TEST(SmdpMatrixGames, OptimisticLearnersClimbToTheOptimumPlainOnesDoNot) {
  double cost[3][3];
  PayoffsToCosts(kClimbing, 0.0, 1.0, cost);  // c = (11 - payoff) / 41
  EXPECT_EQ(cost[0][0], 0.0);
  EXPECT_EQ(cost[0][1], 1.0);
  GameProtocol optimistic;
  optimistic.rates = OnlineQSettings{4.0, 0.0};  // never increase (Lauer & Riedmiller)
  GameProtocol plain = optimistic;
  plain.rates = OnlineQSettings{4.0, 4.0};  // plain independent Q-learning
  int plain_on_22 = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const JointAction o = PlayGame(cost, optimistic, seed);
    EXPECT_EQ(o.a0, 0) << "seed " << seed;
    EXPECT_EQ(o.a1, 0) << "seed " << seed;
    // Plain learners average over the partner's exploration: the optimum's neighbours (cost 1)
    // make action 0 look bad, and they settle on a suboptimal joint action, mostly (2, 2).
    const JointAction p = PlayGame(cost, plain, seed);
    EXPECT_FALSE(p.a0 == 0 && p.a1 == 0) << "seed " << seed;
    plain_on_22 += (p.a0 == 2 && p.a1 == 2) ? 1 : 0;
  }
  EXPECT_GE(plain_on_22, 7);  // 8 of these 10 seeds (the other 2: (1, 2))
}

TEST(SmdpMatrixGames, CoordinationRuleLocksBothAgentsOntoOneOptimumInThePenaltyGame) {
  // The optimum costs 0.2 (e.g. a step cost), so Q_0 and Q_2 of each agent converge quickly to
  // the same value and their order becomes arbitrary: the case the rule is for. Without it the
  // agents' greedy moves often pick different optima (cost 1, which the never-increase rule never
  // unlearns); with it each agent keeps its move while the other optimum's Q is within the
  // tolerance of it.
  double cost[3][3];
  PayoffsToCosts(kPenalty, 0.2, 0.8, cost);
  EXPECT_EQ(cost[0][0], 0.2);
  EXPECT_EQ(cost[0][2], 1.0);
  GameProtocol rule;
  rule.plays = 10000;
  rule.epsilon = 0.5;
  rule.rates = OnlineQSettings{4.0, 0.0};
  rule.tolerance = 0.005;  // METHODS.md §4
  GameProtocol no_rule = rule;
  no_rule.tolerance = -1.0;
  int miscoordinated = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const JointAction r = PlayGame(cost, rule, seed);
    EXPECT_TRUE((r.a0 == 0 && r.a1 == 0) || (r.a0 == 2 && r.a1 == 2))
        << "seed " << seed << ": (" << r.a0 << ", " << r.a1 << ")";
    const JointAction n = PlayGame(cost, no_rule, seed);
    miscoordinated += n.a0 != n.a1 ? 1 : 0;
  }
  EXPECT_GE(miscoordinated, 5);  // 7 of these 10 seeds
}

// ---------------------------------------------------------------------------------------------
// NFQ

NfqSettings ChainSettings() {
  NfqSettings s;
  s.epochs = 300;
  s.hidden = {8};
  return s;
}

// Largest |Q_a(p) - optimal| over the chain's cells for a in {0, 1} (where legal).
double ChainError(const QNets& nets) {
  QEvaluator ev(&nets);
  const ChainMap map;
  double worst = 0.0;
  for (int p = 0; p < ChainMap::kLength; ++p) {
    const Eigen::VectorXd obs = Eigen::VectorXd::Constant(1, p);
    for (int a = 0; a < 2; ++a) {
      if (map.Legal(obs, a)) {
        worst = std::max(worst, std::abs(ev.Q(obs, a) - ChainMap::OptimalQ(p, a)));
      }
    }
  }
  return worst;
}

TEST(Nfq, SolvesTheSmdpChain) {
  const ScopedThreads threads(1);
  const ChainMap map;
  Rng init(11);
  QNets nets = QNets::Make(&map, {8}, 0.5, &init);
  NfqLearner nfq(&map, ChainSettings(), 12);
  nfq.Add(ChainMap::AllTransitions());
  EXPECT_EQ(nfq.size(), 14);
  const double mse = nfq.Iterate(8, &nets);
  EXPECT_LT(mse, 1e-4);
  EXPECT_LT(ChainError(nets), 0.02);
  QEvaluator ev(&nets);
  for (int p = 0; p < ChainMap::kLength; ++p) {
    const Eigen::VectorXd obs = Eigen::VectorXd::Constant(1, p);
    EXPECT_EQ(ev.Greedy(obs), 0) << "cell " << p;
    EXPECT_GT(ev.Q(obs, 2), 0.95);
  }
  EXPECT_NEAR(ev.MinQ(Eigen::VectorXd::Constant(1, 0)), 0.5, 0.02);
  // The last targets are those of the final iteration: the optimal backups.
  for (size_t i = 0; i < nfq.transitions().size(); ++i) {
    const SmdpTransition& t = nfq.transitions()[i];
    const double optimal =
        t.action == 2 ? 1.0 : ChainMap::OptimalQ(static_cast<int>(t.obs[0]), t.action);
    EXPECT_NEAR(nfq.last_targets()[i], optimal, 0.02);
  }
}

TEST(Nfq, OptimisticTargetsNeverRise) {
  const ScopedThreads threads(1);
  const ChainMap map;
  NfqSettings s = ChainSettings();
  s.optimistic = true;
  // Pessimistic start (Q ~ 1 everywhere, the upper bound of METHODS.md §4): the targets then fall
  // towards the optimal values and the min keeps them from bouncing back.
  std::vector<Net> raw;
  for (int a = 0; a < 3; ++a) {
    raw.push_back(Net::Mlp(1, {8}, 1, Activation::kTanh, Activation::kLogistic));
    raw.back().mutable_bias(1)[0] = 7.0;
  }
  QNets nets(&map, raw);
  NfqLearner nfq(&map, s, 13);
  nfq.Add(ChainMap::AllTransitions());
  EXPECT_TRUE(std::isnan(nfq.last_targets()[0]));
  std::vector<double> previous;
  for (int it = 0; it < 8; ++it) {
    nfq.Iterate(1, &nets);
    if (!previous.empty()) {
      for (size_t i = 0; i < previous.size(); ++i) {
        EXPECT_LE(nfq.last_targets()[i], previous[i]) << "iteration " << it << " pattern " << i;
      }
    }
    previous = nfq.last_targets();
  }
  EXPECT_LT(ChainError(nets), 0.03);
  // From random nets the first fresh targets may undershoot; they still never rise.
  Rng init(14);
  QNets random_nets = QNets::Make(&map, {8}, 0.5, &init);
  NfqLearner random_start(&map, s, 15);
  random_start.Add(ChainMap::AllTransitions());
  previous.clear();
  for (int it = 0; it < 5; ++it) {
    random_start.Iterate(1, &random_nets);
    for (size_t i = 0; i < previous.size(); ++i)
      EXPECT_LE(random_start.last_targets()[i], previous[i]);
    previous = random_start.last_targets();
  }
}

TEST(Nfq, TargetsEqualTheEvaluatorsAndWarmStartKeepsTheNets) {
  const RandomMap map;
  Rng init(21);
  QNets nets = QNets::Make(&map, {5}, 0.5, &init);
  NfqSettings s;
  s.epochs = 3;
  s.hidden = {5};
  s.reinit = false;
  NfqLearner nfq(&map, s, 22);
  const std::vector<SmdpTransition> ts = RandomMap::Transitions(700, 23);
  nfq.Add(ts);
  const QNets before = nets;
  nfq.Iterate(1, &nets);
  QEvaluator ev(&before);
  for (size_t i = 0; i < ts.size(); ++i) {
    ASSERT_EQ(nfq.last_targets()[i], ev.Target(ts[i])) << "transition " << i;
  }
  // Warm start: the fit starts from the given nets (same topology, moved weights). With 0 epochs
  // the nets stay exactly as they were.
  for (int a = 0; a < 4; ++a) EXPECT_TRUE(nets.nets()[a].SameTopology(before.nets()[a]));
  s.epochs = 0;
  NfqLearner still(&map, s, 22);
  still.Add(ts);
  QNets unchanged = before;
  EXPECT_EQ(still.Iterate(2, &unchanged), still.Iterate(1, &unchanged));
  EXPECT_TRUE(SameNets(unchanged, before));
  // Reinit replaces the nets by fresh ones of settings.hidden.
  s.reinit = true;
  s.hidden = {3, 2};
  NfqLearner fresh(&map, s, 22);
  fresh.Add(ts);
  QNets refit = before;
  fresh.Iterate(1, &refit);
  EXPECT_EQ(refit.nets()[1].sizes(), (std::vector<int>{4, 3, 2, 1}));
}

TEST(Nfq, ChecksArguments) {
  const ChainMap chain;
  const RandomMap other;
  EXPECT_THROW(NfqLearner(nullptr, NfqSettings{}, 1), std::invalid_argument);
  NfqSettings bad;
  bad.epochs = -1;
  EXPECT_THROW(NfqLearner(&chain, bad, 1), std::invalid_argument);
  bad = NfqSettings{};
  bad.hidden = {4, 0};
  EXPECT_THROW(NfqLearner(&chain, bad, 1), std::invalid_argument);
  NfqLearner nfq(&chain, NfqSettings{}, 1);
  std::vector<SmdpTransition> ts = ChainMap::AllTransitions();
  std::vector<SmdpTransition> broken = ts;
  broken[3].obs = Vec({1, 2});
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  broken = ts;
  broken[3].action = 3;
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  broken = ts;
  broken[3].cost = -0.1;
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  broken = ts;
  broken[3].cost = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  broken = ts;
  broken[0].next_obs.resize(0);  // kContinue (cell 0, advance) without a next observation
  ASSERT_EQ(broken[0].outcome, SmdpOutcome::kContinue);
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  broken = ts;
  broken[3].outcome = static_cast<SmdpOutcome>(7);
  EXPECT_THROW(nfq.Add(broken), std::invalid_argument);
  EXPECT_EQ(nfq.size(), 0);  // nothing of a refused batch is added
  Rng rng(1);
  QNets wrong_map = QNets::Make(&other, {2}, 0.5, &rng);
  nfq.Add(ts);
  EXPECT_THROW(nfq.Iterate(1, &wrong_map), std::invalid_argument);
  QNets nets = QNets::Make(&chain, {2}, 0.5, &rng);
  EXPECT_THROW(nfq.Iterate(-1, &nets), std::invalid_argument);
  const QNets copy = nets;
  EXPECT_EQ(nfq.Iterate(0, &nets), 0.0);
  EXPECT_TRUE(SameNets(nets, copy));
  NfqLearner empty(&chain, NfqSettings{}, 1);
  EXPECT_EQ(empty.Iterate(3, &nets), 0.0);
  EXPECT_TRUE(SameNets(nets, copy));
}

// Runs `iterations` NFQ iterations with `threads` threads on RandomMap transitions (enough that
// the targets and the fits run in parallel chunks) and returns the nets, targets and error.
struct NfqRun {
  QNets nets;
  std::vector<double> targets;
  double error = 0.0;
};

NfqRun RunRandomNfq(int threads, bool optimistic) {
  const ScopedThreads scoped(threads);
  static const RandomMap map;
  Rng init(31);
  NfqRun run{QNets::Make(&map, {6}, 0.5, &init), {}, 0.0};
  NfqSettings s;
  s.epochs = 15;
  s.hidden = {6};
  s.optimistic = optimistic;
  NfqLearner nfq(&map, s, 32);
  nfq.Add(RandomMap::Transitions(5000, 33));
  nfq.Iterate(1, &run.nets);
  nfq.Add(RandomMap::Transitions(1500, 34));  // growing batch: the cache is extended
  run.error = nfq.Iterate(2, &run.nets);
  run.targets = nfq.last_targets();
  return run;
}

TEST(Nfq, BitIdenticalForAnyThreadCount) {
  for (bool optimistic : {false, true}) {
    const NfqRun one = RunRandomNfq(1, optimistic);
    const NfqRun three = RunRandomNfq(3, optimistic);
    EXPECT_TRUE(SameNets(one.nets, three.nets));
    EXPECT_EQ(one.error, three.error);
    ASSERT_EQ(one.targets.size(), three.targets.size());
    EXPECT_TRUE(one.targets == three.targets);
  }
}

// ---------------------------------------------------------------------------------------------
// Serialisation

TEST(SmdpTransitions, RoundTripIsExactAndGarbageIsRefused) {
  std::vector<SmdpTransition> ts = RandomMap::Transitions(40, 41);
  ts[5].next_obs = ts[5].obs;  // a terminal transition may carry a next observation
  ts[5].outcome = SmdpOutcome::kGoal;
  ts[6].cost = 0.0;
  ByteWriter out;
  WriteTransitions(ts, &out);
  ByteReader in(out.bytes(), "transitions");
  const std::vector<SmdpTransition> back = ReadTransitions(&in);
  in.ExpectEnd();
  ASSERT_EQ(back.size(), ts.size());
  for (size_t i = 0; i < ts.size(); ++i) EXPECT_TRUE(SameTransition(back[i], ts[i])) << i;
  // Empty lists too.
  ByteWriter none;
  WriteTransitions({}, &none);
  ByteReader none_in(none.bytes(), "none");
  EXPECT_TRUE(ReadTransitions(&none_in).empty());
  // Every truncation is refused.
  const std::string& bytes = out.bytes();
  for (size_t n = 0; n < bytes.size(); ++n) {
    ByteReader cut(std::string_view(bytes).substr(0, n), "cut");
    EXPECT_THROW(ReadTransitions(&cut), FileError) << n << " bytes";
  }
  // A single transition without next observation: locate its fields from the end.
  const std::vector<SmdpTransition> one = {ts[1]};
  ASSERT_NE(one[0].outcome, SmdpOutcome::kContinue);
  ByteWriter single;
  WriteTransitions(one, &single);
  const size_t header = single.bytes().size() - (4 + 8 + 1 + 1 + 8 * 6);
  auto refused = [&](size_t offset, char value) {
    std::string b = single.bytes();
    b[offset] = value;
    ByteReader r(b, "bad");
    EXPECT_THROW(ReadTransitions(&r), FileError) << "offset " << offset;
  };
  refused(header + 12, 3);                                          // outcome code
  refused(header + 12, static_cast<char>(SmdpOutcome::kContinue));  // continue without next
  refused(header + 13, 2);                                          // next-observation flag
  refused(header + 13, 1);                                          // next obs missing
  refused(header + 3, static_cast<char>(0x80));                     // action id > INT_MAX
  refused(header + 11, static_cast<char>(0xFF));                    // cost: a negative double / NaN
  refused(0, 'x');                                                  // tag length
  // Mixed sizes cannot be written.
  std::vector<SmdpTransition> mixed = ts;
  mixed[2].obs = Vec({1.0});
  ByteWriter sink;
  EXPECT_THROW(WriteTransitions(mixed, &sink), std::invalid_argument);
}

TEST(Nfq, SaveLoadRoundTripContinuesIdentically) {
  const RandomMap map;
  NfqSettings s;
  s.epochs = 10;
  s.hidden = {4};
  s.optimistic = true;
  Rng init(51);
  QNets nets_a = QNets::Make(&map, {4}, 0.5, &init);
  NfqLearner a(&map, s, 52);
  a.Add(RandomMap::Transitions(300, 53));
  a.Iterate(2, &nets_a);
  a.Add(RandomMap::Transitions(100, 54));  // targets NaN for these; a's cache is now stale
  ByteWriter out;
  a.Save(&out);
  NfqLearner b(&map, s, 999);  // another seed: the saved generator state replaces it
  ByteReader in(out.bytes(), "nfq");
  b.Load(&in);
  in.ExpectEnd();
  ASSERT_EQ(b.size(), a.size());
  for (int64_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(SameTransition(a.transitions()[i], b.transitions()[i]));
  }
  ASSERT_EQ(a.last_targets().size(), b.last_targets().size());
  for (size_t i = 0; i < a.last_targets().size(); ++i) {
    const double ta = a.last_targets()[i];
    const double tb = b.last_targets()[i];
    EXPECT_TRUE(ta == tb || (std::isnan(ta) && std::isnan(tb))) << i;
  }
  QNets nets_b = nets_a;
  const double error_a = a.Iterate(2, &nets_a);
  const double error_b = b.Iterate(2, &nets_b);
  EXPECT_EQ(error_a, error_b);
  EXPECT_TRUE(SameNets(nets_a, nets_b));
  EXPECT_TRUE(a.last_targets() == b.last_targets());
  // A saved-again state is byte-identical.
  ByteWriter again_a;
  ByteWriter again_b;
  a.Save(&again_a);
  b.Save(&again_b);
  EXPECT_EQ(again_a.bytes(), again_b.bytes());

  // Truncations are refused and leave the learner as it was.
  const std::string& bytes = again_a.bytes();
  NfqLearner c(&map, s, 1);
  for (size_t n = 0; n < bytes.size(); n += 7) {
    ByteReader cut(std::string_view(bytes).substr(0, n), "cut");
    EXPECT_THROW(c.Load(&cut), FileError) << n << " bytes";
    EXPECT_EQ(c.size(), 0);
  }
  // Other settings or another map are refused.
  NfqSettings other_settings = s;
  other_settings.epochs = 11;
  NfqLearner d(&map, other_settings, 1);
  ByteReader in_d(bytes, "settings");
  EXPECT_THROW(d.Load(&in_d), FileError);
  const ChainMap chain;
  NfqLearner e(&chain, s, 1);
  ByteReader in_e(bytes, "map");
  EXPECT_THROW(e.Load(&in_e), FileError);
  // Well-formed data whose transitions do not fit the map: an empty learner's state is the
  // header followed by an empty transition list and a zero target count; splice other lists in.
  NfqLearner empty(&map, s, 1);
  ByteWriter empty_out;
  empty.Save(&empty_out);
  ByteWriter no_transitions;
  WriteTransitions({}, &no_transitions);
  const std::string prefix =
      empty_out.bytes().substr(0, empty_out.bytes().size() - no_transitions.bytes().size() - 4);
  auto state_with = [&](const std::vector<SmdpTransition>& ts) {
    ByteWriter w;
    w.Raw(prefix);
    WriteTransitions(ts, &w);
    w.U32(static_cast<uint32_t>(ts.size()));
    for (size_t i = 0; i < ts.size(); ++i) w.F64(std::numeric_limits<double>::quiet_NaN());
    return w.Take();
  };
  const std::vector<SmdpTransition> fine = RandomMap::Transitions(3, 55);
  {
    const std::string ok = state_with(fine);
    ByteReader r(ok, "ok");
    NfqLearner g(&map, s, 1);
    g.Load(&r);
    EXPECT_EQ(g.size(), 3);
  }
  std::vector<SmdpTransition> bad_action = fine;
  bad_action[1].action = 4;
  std::vector<SmdpTransition> bad_size = fine;
  for (SmdpTransition& t : bad_size) {
    t.obs.conservativeResize(5);
    if (t.next_obs.size() != 0) t.next_obs.conservativeResize(5);
  }
  for (const std::vector<SmdpTransition>& ts : {bad_action, bad_size}) {
    const std::string b = state_with(ts);
    ByteReader r(b, "bad");
    EXPECT_THROW(a.Load(&r), FileError);
    EXPECT_EQ(a.size(), 400);  // unchanged
  }
  // Non-finite observations (a valid file otherwise) are refused: they would change the nets.
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<SmdpTransition> bad_obs = fine;
    bad_obs[2].obs[1] = bad;
    std::vector<SmdpTransition> bad_next = fine;
    for (SmdpTransition& t : bad_next) {
      if (t.next_obs.size() != 0) t.next_obs[0] = bad;
    }
    for (const std::vector<SmdpTransition>& ts : {bad_obs, bad_next}) {
      const std::string b = state_with(ts);
      ByteReader r(b, "nan");
      try {
        a.Load(&r);
        ADD_FAILURE() << "a transition with " << bad << " was loaded";
      } catch (const FileError& e) {
        EXPECT_NE(std::string(e.what()).find("value is not finite"), std::string::npos) << e.what();
      }
      EXPECT_EQ(a.size(), 400);  // unchanged
    }
  }
  // Target count differing from the transitions' is refused.
  std::string wrong_count = state_with(fine);
  wrong_count.resize(wrong_count.size() - 8 * 3 - 4);
  ByteWriter tail;
  tail.U32(2);
  tail.F64(0.5);
  tail.F64(0.5);
  wrong_count += tail.bytes();
  ByteReader r(wrong_count, "count");
  EXPECT_THROW(a.Load(&r), FileError);
}

}  // namespace
}  // namespace stormer::rl
