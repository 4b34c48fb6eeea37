// Tests of librl/net.cc: hand-computed forward passes (input scaling, clipping), batched vs single
// forward identity, allocation-free batched forward, finite-difference gradient checks for every
// activation, and batch gradient accumulation.
#include "librl/net.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

#include "librl/rng.h"
#include "tests/librl/alloc_counter.h"

// Counting global allocator (this test binary only): lets tests assert that hot paths do not
// allocate. Forwards to malloc/free.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace stormer::rl {

// Number of global operator new calls so far in this process (used by other test files too).
long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

namespace {

double Logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

TEST(Activation, ClipsNetInputAsInNpp) {
  // The activations use librl's deterministic exp (det_math.h): libm is only the reference.
  constexpr double kTol = 1e-15;
  EXPECT_NEAR(Activate(Activation::kTanh, 10.0), std::tanh(7.0), kTol);
  EXPECT_EQ(Activate(Activation::kTanh, 10.0), Activate(Activation::kTanh, 7.0));
  EXPECT_NEAR(Activate(Activation::kTanh, -10.0), std::tanh(-7.0), kTol);
  EXPECT_NEAR(Activate(Activation::kTanh, 0.3), std::tanh(0.3), kTol);
  EXPECT_NEAR(Activate(Activation::kLogistic, 20.0), Logistic(16.0), kTol);
  EXPECT_EQ(Activate(Activation::kLogistic, 20.0), Activate(Activation::kLogistic, 16.0));
  EXPECT_NEAR(Activate(Activation::kLogistic, -20.0), Logistic(-16.0), kTol);
  EXPECT_NEAR(Activate(Activation::kLogistic, 0.5), Logistic(0.5), kTol);
  EXPECT_EQ(Activate(Activation::kLinear, 123.0), 123.0);
  // Derivatives from the output.
  EXPECT_EQ(ActivationDerivative(Activation::kTanh, 0.5), 0.75);
  EXPECT_EQ(ActivationDerivative(Activation::kLogistic, 0.25), 0.1875);
  EXPECT_EQ(ActivationDerivative(Activation::kLinear, 3.0), 1.0);
}

TEST(Net, RejectsBadTopology) {
  EXPECT_THROW(Net({3}, {}), std::invalid_argument);
  EXPECT_THROW(Net({3, 2}, {}), std::invalid_argument);
  EXPECT_THROW(Net({3, 0, 1}, {Activation::kTanh, Activation::kLinear}), std::invalid_argument);
  EXPECT_THROW(Net({3, 2}, {static_cast<Activation>(7)}), std::invalid_argument);
  Net net({3, 4, 1}, {Activation::kTanh, Activation::kLogistic});
  EXPECT_EQ(net.num_params(), 4 * 3 + 4 + 1 * 4 + 1);
  EXPECT_EQ(net.num_layers(), 2);
  EXPECT_THROW(net.SetInputScale(3, 1.0), std::out_of_range);
  EXPECT_THROW(net.set_params(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(Net, ForwardMatchesHandComputation) {
  Net net({2, 2, 1}, {Activation::kTanh, Activation::kLogistic});
  net.mutable_weights(0) << 0.5, -1.0, 2.0, 0.25;
  net.mutable_bias(0) << 0.1, -0.2;
  net.mutable_weights(1) << 1.5, -0.5;
  net.mutable_bias(1) << 0.3;
  net.SetInputScale(0, 2.0, 3.0);
  net.SetInputScale(1, 1.0, 0.5);
  NetWorkspace ws;
  // x = (0.4, -0.8) scales to (0.8, -0.4).
  Eigen::VectorXd x(2);
  x << 0.4, -0.8;
  const double h0 = std::tanh(0.1 + 0.5 * 0.8 + (-1.0) * (-0.4));
  const double h1 = std::tanh(-0.2 + 2.0 * 0.8 + 0.25 * (-0.4));
  EXPECT_NEAR(net.Value(x, &ws), Logistic(0.3 + 1.5 * h0 - 0.5 * h1), 1e-15);
  // x = (-0.4, 0.8) scales to (-1.2, 0.8).
  x << -0.4, 0.8;
  const double g0 = std::tanh(0.1 + 0.5 * (-1.2) + (-1.0) * 0.8);
  const double g1 = std::tanh(-0.2 + 2.0 * (-1.2) + 0.25 * 0.8);
  EXPECT_NEAR(net.Value(x, &ws), Logistic(0.3 + 1.5 * g0 - 0.5 * g1), 1e-15);
  // A huge input saturates the hidden units at the clip point (tanh(7)), not at 1.
  x << 100.0, 0.0;
  const double s0 = std::tanh(7.0);
  const double s1 = std::tanh(7.0);
  EXPECT_NEAR(net.Value(x, &ws), Logistic(0.3 + 1.5 * s0 - 0.5 * s1), 1e-15);
}

Net RandomNet(const std::vector<int>& sizes, const std::vector<Activation>& acts, uint64_t seed,
              double range = 0.5) {
  Net net(sizes, acts);
  Rng rng(seed);
  net.InitUniform(range, &rng);
  for (int i = 0; i < net.num_inputs(); ++i) net.SetInputScale(i, 0.5 + 0.1 * i, 0.7 + 0.05 * i);
  return net;
}

Eigen::MatrixXd RandomMatrix(int rows, int cols, uint64_t seed, double lo = -1.0, double hi = 1.0) {
  Rng rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = rng.Uniform(lo, hi);
  }
  return m;
}

TEST(Net, InitUniformIsDeterministicAndInRange) {
  Net a = RandomNet({4, 6, 1}, {Activation::kTanh, Activation::kLogistic}, 3, 0.5);
  Net b = RandomNet({4, 6, 1}, {Activation::kTanh, Activation::kLogistic}, 3, 0.5);
  EXPECT_TRUE(a == b);
  EXPECT_LE(a.params().cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(a.params().cwiseAbs().maxCoeff(), 0.3);
  Net c = RandomNet({4, 6, 1}, {Activation::kTanh, Activation::kLogistic}, 4, 0.5);
  EXPECT_FALSE(a == c);
}

TEST(Net, BatchedForwardEqualsSingleForwardBitwise) {
  Net net = RandomNet({5, 20, 1}, {Activation::kTanh, Activation::kLogistic}, 11);
  const Eigen::MatrixXd x = RandomMatrix(5, 37, 12, -2.0, 2.0);
  NetWorkspace batch_ws;
  Eigen::MatrixXd out(1, 37);
  net.Forward(x, out, &batch_ws);
  NetWorkspace single_ws;
  for (int j = 0; j < 37; ++j) {
    const Eigen::VectorXd col = x.col(j);
    EXPECT_EQ(out(0, j), net.Value(col, &single_ws)) << "column " << j;
  }
  // A sub-batch gives the same bits as the full batch.
  Eigen::MatrixXd part(1, 10);
  net.Forward(x.middleCols(20, 10), part, &batch_ws);
  for (int j = 0; j < 10; ++j) EXPECT_EQ(part(0, j), out(0, 20 + j));
}

// The output bits of seeded nets of several shapes (every activation, one to three outputs,
// batches with full tiles and a remainder) are pinned: the forward pass may be reorganised for
// speed (tiles of columns in SIMD lanes) but must not change one bit.
TEST(Net, ForwardBitsArePinned) {
  struct Shape {
    std::vector<int> sizes;
    std::vector<Activation> activations;
  };
  const std::vector<Shape> shapes = {
      {{5, 20, 1}, {Activation::kTanh, Activation::kLogistic}},
      {{6, 16, 12, 3}, {Activation::kTanh, Activation::kTanh, Activation::kLinear}},
      {{9, 7, 2}, {Activation::kLogistic, Activation::kLogistic}}};
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t t = 0; t < shapes.size(); ++t) {
    Net net(shapes[t].sizes, shapes[t].activations);
    Rng rng(100 + t);
    net.InitUniform(1.5, &rng);
    for (int i = 0; i < net.num_inputs(); ++i) net.SetInputScale(i, 0.5 + i * 0.25, 1.0 + i * 0.1);
    const int n = 69;
    Eigen::MatrixXd x(net.num_inputs(), n);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < net.num_inputs(); ++i) x(i, j) = rng.Uniform(-3.0, 3.0);
    }
    Eigen::MatrixXd out(net.num_outputs(), n);
    NetWorkspace ws;
    net.Forward(x, out, &ws);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < net.num_outputs(); ++i) {
        uint64_t b;
        std::memcpy(&b, &out(i, j), sizeof b);
        h ^= b;
        h *= 0x100000001b3ULL;
      }
    }
  }
  EXPECT_EQ(h, 0x113f9d28e40a4fcdULL);
}

TEST(Net, BatchedForwardDoesNotAllocateWithAReservedWorkspace) {
  Net net = RandomNet({5, 20, 1}, {Activation::kTanh, Activation::kLogistic}, 13);
  const Eigen::MatrixXd x = RandomMatrix(5, 536, 14);
  Eigen::MatrixXd out(1, 536);
  NetWorkspace ws;
  ws.Reserve(net, 536);
  const long before = AllocationCount();
  for (int rep = 0; rep < 10; ++rep) {
    net.Forward(x, out, &ws);
    net.Forward(x.leftCols(100), out.leftCols(100), &ws);
  }
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(net.num_params());
  Eigen::MatrixXd t = Eigen::MatrixXd::Constant(1, 536, 0.2);
  net.AccumulateGradient(x, t, grad, &ws);
  EXPECT_EQ(AllocationCount(), before);
}

// E(w) for the finite differences, computed from Forward outputs alone.
double Error(const Net& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
             const Eigen::VectorXd& w) {
  NetWorkspace ws;
  Eigen::MatrixXd out(net.num_outputs(), x.cols());
  net.Forward(x, out, &ws);
  double e = 0.0;
  for (int j = 0; j < x.cols(); ++j) {
    e += w[j] * 0.5 * (out.col(j) - t.col(j)).squaredNorm();
  }
  return e;
}

void CheckGradient(const std::vector<int>& sizes, const std::vector<Activation>& acts,
                   uint64_t seed) {
  Net net = RandomNet(sizes, acts, seed);
  const int n = 6;
  const Eigen::MatrixXd x = RandomMatrix(sizes.front(), n, seed + 1);
  const Eigen::MatrixXd t = RandomMatrix(sizes.back(), n, seed + 2, 0.1, 0.9);
  Eigen::VectorXd w(n);
  w << 1.0, 0.5, 2.0, 1.0, 0.25, 3.0;
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(net.num_params());
  NetWorkspace ws;
  const double e = net.AccumulateGradient(x, t, w, grad, &ws);
  EXPECT_NEAR(e, Error(net, x, t, w), 1e-12);
  const double h = 1e-6;
  for (int i = 0; i < net.num_params(); ++i) {
    Net plus = net;
    Net minus = net;
    plus.mutable_params()[i] += h;
    minus.mutable_params()[i] -= h;
    const double fd = (Error(plus, x, t, w) - Error(minus, x, t, w)) / (2.0 * h);
    const double tolerance = 1e-6 * (std::abs(fd) + std::abs(grad[i])) + 1e-9;
    EXPECT_NEAR(grad[i], fd, tolerance) << "parameter " << i;
  }
}

TEST(NetGradient, FiniteDifferencesTanhLogistic) {
  CheckGradient({3, 5, 1}, {Activation::kTanh, Activation::kLogistic}, 21);
}
TEST(NetGradient, FiniteDifferencesLogisticLinear) {
  CheckGradient({3, 5, 2}, {Activation::kLogistic, Activation::kLinear}, 22);
}
TEST(NetGradient, FiniteDifferencesLinearTanh) {
  CheckGradient({4, 3, 2}, {Activation::kLinear, Activation::kTanh}, 23);
}
TEST(NetGradient, FiniteDifferencesTwoHiddenLayers) {
  CheckGradient({3, 6, 4, 1}, {Activation::kTanh, Activation::kLogistic, Activation::kLogistic},
                24);
}

TEST(NetGradient, BatchEqualsSumOfSinglePatternsBitwise) {
  Net net = RandomNet({3, 7, 2}, {Activation::kTanh, Activation::kLinear}, 31);
  const Eigen::MatrixXd x = RandomMatrix(3, 9, 32);
  const Eigen::MatrixXd t = RandomMatrix(2, 9, 33);
  NetWorkspace ws;
  Eigen::VectorXd batch = Eigen::VectorXd::Zero(net.num_params());
  const double e_batch = net.AccumulateGradient(x, t, batch, &ws);
  Eigen::VectorXd single = Eigen::VectorXd::Zero(net.num_params());
  double e_single = 0.0;
  for (int j = 0; j < 9; ++j) {
    e_single += net.AccumulateGradient(x.col(j), t.col(j), single, &ws);
  }
  EXPECT_EQ(e_batch, e_single);
  for (int i = 0; i < net.num_params(); ++i) EXPECT_EQ(batch[i], single[i]) << i;
  // Accumulation adds to what is already there.
  Eigen::VectorXd twice = batch;
  net.AccumulateGradient(x, t, twice, &ws);
  for (int i = 0; i < net.num_params(); ++i) {
    EXPECT_NEAR(twice[i], 2.0 * batch[i], 1e-12 * std::abs(batch[i]) + 1e-300);
  }
}

TEST(NetGradient, ClippedUnitKeepsOutputDerivative) {
  // n++ semantics: a saturated logistic output unit still passes o (1 - o) (not zero).
  Net net({1, 1}, {Activation::kLogistic});
  net.mutable_weights(0)(0, 0) = 1.0;
  net.mutable_bias(0)[0] = 0.0;
  Eigen::MatrixXd x(1, 1);
  x(0, 0) = 30.0;  // net input clipped to 16
  Eigen::MatrixXd t(1, 1);
  t(0, 0) = 0.0;
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(2);
  NetWorkspace ws;
  net.AccumulateGradient(x, t, grad, &ws);
  const double o = Logistic(16.0);
  EXPECT_NEAR(grad[1], o * o * (1.0 - o), 1e-20);  // bias gradient: (o - t) o (1 - o)
  EXPECT_NEAR(grad[0], 30.0 * o * o * (1.0 - o), 1e-18);
}

}  // namespace
}  // namespace stormer::rl
