// Tests of librl/optimizer.cc: the Rprop rule of METHODS.md 2.1 step by step, backprop with
// momentum and weight decay, Adam's update formula, regression fits (sine with Rprop, XOR with
// Rprop and Adam), and state save/load.
#include "librl/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "librl/fit.h"
#include "librl/net.h"
#include "librl/rng.h"

namespace stormer::rl {
namespace {

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(Rprop, FollowsTheRuleWithoutBacktracking) {
  RpropSettings s;  // delta0 0.1, max 50, min 1e-6, 1.2 / 0.5
  Rprop rprop(1, s);
  Eigen::VectorXd w = Vec({1.0});
  // First epoch: no previous sign -> plain step of delta0 against the gradient.
  rprop.Step(Vec({2.0}), w);
  EXPECT_DOUBLE_EQ(w[0], 0.9);
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 0.1);
  EXPECT_EQ(rprop.previous_signs()[0], 1);
  // Same sign: Delta * 1.2, step.
  rprop.Step(Vec({0.5}), w);
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 0.12);
  EXPECT_DOUBLE_EQ(w[0], 0.9 - 0.12);
  // Sign flip: Delta * 0.5, no step, sign forgotten.
  rprop.Step(Vec({-3.0}), w);
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 0.06);
  EXPECT_DOUBLE_EQ(w[0], 0.9 - 0.12);
  EXPECT_EQ(rprop.previous_signs()[0], 0);
  // After a flip: plain step with the current Delta, whatever the sign.
  rprop.Step(Vec({-1.0}), w);
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 0.06);
  EXPECT_DOUBLE_EQ(w[0], 0.9 - 0.12 + 0.06);
  EXPECT_EQ(rprop.previous_signs()[0], -1);
  // Zero gradient: no step, sign 0, Delta kept.
  rprop.Step(Vec({0.0}), w);
  EXPECT_DOUBLE_EQ(w[0], 0.9 - 0.12 + 0.06);
  EXPECT_EQ(rprop.previous_signs()[0], 0);
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 0.06);
}

TEST(Rprop, StepSizeBounds) {
  RpropSettings s;
  s.delta0 = 40.0;
  Rprop rprop(2, s);
  Eigen::VectorXd w = Vec({0.0, 0.0});
  rprop.Step(Vec({1.0, 1.0}), w);
  rprop.Step(Vec({1.0, 1.0}), w);  // 48
  rprop.Step(Vec({1.0, 1.0}), w);  // capped at 50
  EXPECT_DOUBLE_EQ(rprop.step_sizes()[0], 50.0);
  EXPECT_DOUBLE_EQ(w[0], -(40.0 + 48.0 + 50.0));
  RpropSettings small;
  small.delta0 = 1.5e-6;
  Rprop shrink(1, small);
  Eigen::VectorXd v = Vec({0.0});
  shrink.Step(Vec({1.0}), v);
  shrink.Step(Vec({-1.0}), v);  // 0.75e-6 -> floored at 1e-6
  EXPECT_DOUBLE_EQ(shrink.step_sizes()[0], 1e-6);
  // Reset restores the initial state.
  shrink.Reset();
  EXPECT_DOUBLE_EQ(shrink.step_sizes()[0], 1.5e-6);
  EXPECT_EQ(shrink.previous_signs()[0], 0);
}

TEST(Rprop, WeightDecayEntersTheGradient) {
  RpropSettings s;
  s.weight_decay = 1.0;
  Rprop rprop(1, s);
  Eigen::VectorXd w = Vec({2.0});
  // g = -1 + 1 * 2 = +1 > 0: the step goes down although dE/dw < 0.
  rprop.Step(Vec({-1.0}), w);
  EXPECT_DOUBLE_EQ(w[0], 1.9);
}

TEST(Backprop, MomentumAndWeightDecay) {
  BackpropSettings s;
  s.learning_rate = 0.5;
  s.momentum = 0.9;
  s.weight_decay = 0.1;
  Backprop bp(1, s);
  Eigen::VectorXd w = Vec({1.0});
  // delta_w = -lr * g + momentum * delta_w_prev - wd * w, evaluated in that order.
  const double step1 = -0.5 * 2.0 + 0.9 * 0.0 - 0.1 * 1.0;  // -1.1
  bp.Step(Vec({2.0}), w);
  EXPECT_EQ(bp.previous_step()[0], step1);
  EXPECT_EQ(w[0], 1.0 + step1);
  const double w1 = 1.0 + step1;
  const double step2 = -0.5 * -1.0 + 0.9 * step1 - 0.1 * w1;  // 0.5 - 0.99 + 0.01
  bp.Step(Vec({-1.0}), w);
  EXPECT_EQ(bp.previous_step()[0], step2);
  EXPECT_EQ(w[0], w1 + step2);
  EXPECT_NEAR(step2, -0.48, 1e-12);
}

TEST(Adam, FirstStepsMatchTheFormula) {
  AdamSettings s;
  s.learning_rate = 0.01;
  Adam adam(1, s);
  Eigen::VectorXd w = Vec({1.0});
  adam.Step(Vec({4.0}), w);
  // t = 1: m_hat = g, v_hat = g^2 -> step = lr * g / (|g| + eps).
  EXPECT_NEAR(w[0], 1.0 - 0.01 * 4.0 / (4.0 + 1e-8), 1e-15);
  adam.Step(Vec({-2.0}), w);
  const double m = 0.9 * 0.1 * 4.0 + 0.1 * -2.0;
  const double v = 0.999 * 0.001 * 16.0 + 0.001 * 4.0;
  const double m_hat = m / (1.0 - 0.81);
  const double v_hat = v / (1.0 - 0.999 * 0.999);
  EXPECT_NEAR(w[0], 1.0 - 0.01 * 4.0 / (4.0 + 1e-8) - 0.01 * m_hat / (std::sqrt(v_hat) + 1e-8),
              1e-14);
  EXPECT_EQ(adam.steps(), 2);
}

Dataset SineData(int n) {
  Dataset d;
  d.inputs.resize(1, n);
  d.targets.resize(1, n);
  for (int j = 0; j < n; ++j) {
    const double x = -std::numbers::pi + 2.0 * std::numbers::pi * j / (n - 1);
    d.inputs(0, j) = x;
    d.targets(0, j) = std::sin(x);
  }
  return d;
}

TEST(Rprop, FitsASine) {
  const Dataset data = SineData(60);
  Net net = Net::Mlp(1, {8}, 1, Activation::kTanh, Activation::kLinear);
  net.SetInputScale(0, 1.0 / std::numbers::pi);
  Rng rng(5);
  net.InitUniform(0.5, &rng);
  Rprop rprop(net.num_params(), RpropSettings{});
  BatchGradient engine;
  const double before = DatasetError(net, data, &engine);
  const double after = FitRprop(data, 4000, &net, &rprop, &engine);
  // Mean squared error per pattern (2 E / n) below 1e-4, i.e. RMS error below 0.01.
  EXPECT_LT(2.0 * after / data.size(), 1e-4) << "before " << before;
}

Dataset XorData() {
  Dataset d;
  d.inputs.resize(2, 4);
  d.targets.resize(1, 4);
  d.inputs << 0, 0, 1, 1, 0, 1, 0, 1;
  d.targets << 0.1, 0.9, 0.9, 0.1;
  return d;
}

TEST(Rprop, FitsXor) {
  const Dataset data = XorData();
  Net net = Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic);
  Rng rng(6);
  net.InitUniform(0.5, &rng);
  Rprop rprop(net.num_params(), RpropSettings{});
  BatchGradient engine;
  EXPECT_LT(FitRprop(data, 500, &net, &rprop, &engine), 1e-4);
}

TEST(Adam, FitsXor) {
  const Dataset data = XorData();
  Net net = Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic);
  Rng rng(6);
  net.InitUniform(0.5, &rng);
  AdamSettings s;
  s.learning_rate = 0.05;
  Adam adam(net.num_params(), s);
  BatchGradient engine;
  EXPECT_LT(FitAdam(data, 2000, &net, &adam, &engine), 1e-3);
}

TEST(Optimizers, SaveLoadRestoresTheExactState) {
  const Dataset data = XorData();
  Net net = Net::Mlp(2, {4}, 1, Activation::kTanh, Activation::kLogistic);
  Rng rng(7);
  net.InitUniform(0.5, &rng);
  BatchGradient engine;
  Rprop rprop(net.num_params(), RpropSettings{});
  FitRprop(data, 7, &net, &rprop, &engine);
  ByteWriter w;
  rprop.Save(&w);
  Rprop copy(net.num_params(), RpropSettings{});
  ByteReader r(w.bytes(), "mem");
  copy.Load(&r);
  EXPECT_TRUE((copy.step_sizes().array() == rprop.step_sizes().array()).all());
  EXPECT_EQ(copy.previous_signs(), rprop.previous_signs());
  // Continuing from the copy equals continuing from the original.
  Net a = net;
  Net b = net;
  FitRprop(data, 5, &a, &rprop, &engine);
  FitRprop(data, 5, &b, &copy, &engine);
  EXPECT_TRUE(a == b);
  // Different settings or sizes are refused.
  RpropSettings other;
  other.delta0 = 0.05;
  Rprop wrong(net.num_params(), other);
  ByteReader r2(w.bytes(), "mem");
  EXPECT_THROW(wrong.Load(&r2), FileError);
  Rprop wrong_size(3, RpropSettings{});
  ByteReader r3(w.bytes(), "mem");
  EXPECT_THROW(wrong_size.Load(&r3), FileError);

  BackpropSettings bs;
  bs.momentum = 0.5;
  Backprop bp(3, bs);
  Eigen::VectorXd p = Vec({1.0, 2.0, 3.0});
  bp.Step(Vec({0.1, -0.2, 0.3}), p);
  ByteWriter wb;
  bp.Save(&wb);
  Backprop bp2(3, bs);
  ByteReader rb(wb.bytes(), "mem");
  bp2.Load(&rb);
  EXPECT_TRUE((bp2.previous_step().array() == bp.previous_step().array()).all());
  ByteReader rb2(wb.bytes(), "mem");
  EXPECT_THROW(rprop.Load(&rb2), FileError);  // not an Rprop state

  Adam adam(3, AdamSettings{});
  adam.Step(Vec({0.1, -0.2, 0.3}), p);
  ByteWriter wa;
  adam.Save(&wa);
  Adam adam2(3, AdamSettings{});
  ByteReader ra(wa.bytes(), "mem");
  adam2.Load(&ra);
  Eigen::VectorXd p1 = p;
  Eigen::VectorXd p2 = p;
  adam.Step(Vec({0.3, 0.2, 0.1}), p1);
  adam2.Step(Vec({0.3, 0.2, 0.1}), p2);
  EXPECT_TRUE((p1.array() == p2.array()).all());
}

}  // namespace
}  // namespace stormer::rl
