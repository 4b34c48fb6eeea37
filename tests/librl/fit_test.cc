// Tests of librl/fit.cc: the chunked batch gradient equals the plain per-pattern sum, is
// bit-identical for 1, 2 and 3 OpenMP threads, and Rprop fits reach a small error.
#include "librl/fit.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "librl/net.h"
#include "librl/rng.h"

namespace stormer::rl {
namespace {

Dataset RandomRegression(int n, uint64_t seed, bool weighted) {
  Rng rng(seed);
  Dataset d;
  d.inputs.resize(3, n);
  d.targets.resize(1, n);
  if (weighted) d.weights.resize(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < 3; ++i) d.inputs(i, j) = rng.Uniform(-1.0, 1.0);
    d.targets(0, j) = 0.5 + 0.3 * std::sin(2.0 * d.inputs(0, j)) * d.inputs(1, j);
    if (weighted) d.weights[j] = rng.Uniform(0.5, 2.0);
  }
  return d;
}

Net SmallNet(uint64_t seed) {
  Net net = Net::Mlp(3, {9}, 1, Activation::kTanh, Activation::kLogistic);
  Rng rng(seed);
  net.InitUniform(0.5, &rng);
  return net;
}

TEST(BatchGradient, MatchesThePlainSumOverPatterns) {
  for (bool weighted : {false, true}) {
    const Dataset data = RandomRegression(1000, 1, weighted);  // 4 chunks, the last one partial
    const Net net = SmallNet(2);
    BatchGradient engine;
    Eigen::VectorXd grad(net.num_params());
    const double e = engine.Compute(net, data.inputs, data.targets, data.weights, grad);
    NetWorkspace ws;
    Eigen::VectorXd plain = Eigen::VectorXd::Zero(net.num_params());
    double e_plain = 0.0;
    for (int j = 0; j < data.size(); ++j) {
      if (weighted) {
        e_plain += net.AccumulateGradient(data.inputs.col(j), data.targets.col(j),
                                          data.weights.segment(j, 1), plain, &ws);
      } else {
        e_plain += net.AccumulateGradient(data.inputs.col(j), data.targets.col(j), plain, &ws);
      }
    }
    EXPECT_NEAR(e, e_plain, 1e-12 * e_plain);
    for (int i = 0; i < net.num_params(); ++i) {
      EXPECT_NEAR(grad[i], plain[i], 1e-12 * (std::abs(plain[i]) + 1e-3)) << i;
    }
    EXPECT_EQ(engine.Error(net, data.inputs, data.targets, data.weights), e);
  }
}

TEST(BatchGradient, BitIdenticalForAnyThreadCount) {
  const Dataset data = RandomRegression(2000, 3, true);
  const int saved = omp_get_max_threads();
  std::vector<Net> fitted;
  std::vector<double> errors;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Net net = SmallNet(4);
    Rprop rprop(net.num_params(), RpropSettings{});
    BatchGradient engine;
    errors.push_back(FitRprop(data, 30, &net, &rprop, &engine));
    fitted.push_back(net);
  }
  omp_set_num_threads(saved);
  for (size_t k = 1; k < fitted.size(); ++k) {
    EXPECT_EQ(errors[k], errors[0]);
    for (int i = 0; i < fitted[0].num_params(); ++i) {
      ASSERT_EQ(fitted[k].params()[i], fitted[0].params()[i]) << "threads run " << k << " w" << i;
    }
  }
}

TEST(FitRprop, ReducesTheErrorOfASmoothRegression) {
  const Dataset data = RandomRegression(500, 5, false);
  Net net = SmallNet(6);
  Rprop rprop(net.num_params(), RpropSettings{});
  BatchGradient engine;
  const double before = DatasetError(net, data, &engine);
  const double after = FitRprop(data, 300, &net, &rprop, &engine);
  EXPECT_LT(after, 0.05 * before);
  EXPECT_LT(std::sqrt(2.0 * after / data.size()), 0.02);  // RMS error
}

TEST(BatchGradient, RejectsMismatchedShapes) {
  const Dataset data = RandomRegression(10, 7, false);
  const Net net = Net::Mlp(2, {3}, 1, Activation::kTanh, Activation::kLinear);
  BatchGradient engine;
  Eigen::VectorXd grad(net.num_params());
  EXPECT_THROW(engine.Compute(net, data.inputs, data.targets, data.weights, grad),
               std::invalid_argument);
}

}  // namespace
}  // namespace stormer::rl
